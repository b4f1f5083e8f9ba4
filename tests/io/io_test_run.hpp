#pragma once
// A small run shared by the io tests: three stones chosen so that every status and event occurs
// (one falls through air and enters the water, one is released late so it is pending in the first
// frames, a fine one near the downstream edge leaves the domain), written once per test process
// into a fresh folder.
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>

#include "coupling/simulation.hpp"
#include "io/run_files.hpp"
#include "scene/scene.hpp"

namespace riprap::io_test {

inline const char* kSceneText = R"({
  "name": "io-test",
  "seed": 3,
  "water": {"depth": 4.0},
  "current": {"profile": "uniform", "mean_speed": 1.5},
  "domain": {"x": [-2.0, 6.0], "y": [-2.0, 2.0]},
  "release": {"preset": "explicit", "stones": [
    {"position": [0.0, 0.0, 5.0], "diameter": 0.2},
    {"position": [1.0, 0.5, 3.0], "diameter": 0.3, "release_time": 0.35, "class": 1},
    {"position": [5.5, 0.0, 3.5], "diameter": 0.05, "angular_velocity": [0.0, 0.0, 1.0]}
  ]},
  "output": {"frames_per_second": 10}
})";

struct Run {
  scene::Scene scene;
  std::unique_ptr<coupling::Simulation> sim;
  std::filesystem::path dir;
};

/// Runs the scene (overrides applied) to the end and writes its files into a new folder.
inline Run make_run(const std::string& tag, const std::vector<std::string>& overrides = {}) {
  Run r;
  r.scene = scene::load_scene_text(kSceneText, overrides);
  r.sim = std::make_unique<coupling::Simulation>(scene::make_one_way_model(r.scene),
                                                 scene::make_stones(r.scene),
                                                 scene::make_run_controls(r.scene));
  while (!r.sim->finished()) r.sim->advance_frame();
  r.dir = std::filesystem::temp_directory_path() /
          ("riprap_io_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(r.dir);
  io::write_run_files(r.dir, r.scene, r.sim->view());
  return r;
}

}  // namespace riprap::io_test
