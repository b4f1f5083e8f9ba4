#pragma once
// A two-way-shaped run for the flow-file tests: the io test scene's stones (io_test_run.hpp)
// with one synthetic grid-flow snapshot per frame, on a grid over the scene's water box
// (x -2..6, y -2..2, z 0..4) with cells of different size per direction. The field is analytic,
// so the tests can check values at known places, not only that bytes survive:
//   u = (u*/kappa) ln(30 z / k_s) (1 + t/10)  (rough-wall log law, Nikuradse),
//   v = 0.05 y,  w = -0.01 x                   [m/s]
//   p = 20 (6 - x)                             [Pa]: a uniform gradient of -20 Pa/m
//   alpha_f = 1 - 0.3 exp(-|x - c(t)|^2 / 0.5), c(t) = (1 + t, 0.5, 3 - t): a blob of solids
//   solid velocity (0.3, 0, -0.5) where alpha_f < 0.999, else 0.
#include <cmath>
#include <filesystem>
#include <vector>

#include "fluid/flow_snapshot.hpp"
#include "io/flow_files.hpp"
#include "io/run_files.hpp"
#include "io_test_run.hpp"

namespace riprap::io_test {

inline constexpr double kUStar = 0.1, kKappa = 0.41, kKs = 0.1;

inline fluid::Grid flow_grid() {
  fluid::Grid g;
  g.origin = Vec3(-2.0, -2.0, 0.0);
  g.n = {16, 5, 8};
  g.h = {0.5, 0.8, 0.5};
  return g;
}

inline Vec3 flow_velocity(const Vec3& x, double t) {
  return Vec3(kUStar / kKappa * std::log(30.0 * x.z() / kKs) * (1.0 + 0.1 * t), 0.05 * x.y(),
              -0.01 * x.x());
}
inline double flow_pressure(const Vec3& x) {
  return 20.0 * (6.0 - x.x());
}
inline double flow_fraction(const Vec3& x, double t) {
  return 1.0 - 0.3 * std::exp(-(x - Vec3(1.0 + t, 0.5, 3.0 - t)).squaredNorm() / 0.5);
}

inline fluid::FlowSnapshot flow_snapshot_at(double t) {
  fluid::FlowSnapshot s;
  s.time = t;
  s.grid = flow_grid();
  const fluid::Grid& g = s.grid;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Vec3 x = g.cell_centre(i, j, k);
        const double a = flow_fraction(x, t);
        s.velocity.push_back(flow_velocity(x, t));
        s.pressure.push_back(flow_pressure(x));
        s.fluid_fraction.push_back(a);
        s.solid_velocity.push_back(a < 0.999 ? Vec3(0.3, 0.0, -0.5) : Vec3::Zero());
      }
  return s;
}

struct FlowRun {
  Run run;
  std::vector<fluid::FlowSnapshot> flows;
};

/// Runs the io test scene and writes its files with a snapshot per frame into a new folder.
inline FlowRun make_flow_run(const std::string& tag,
                             const std::vector<std::string>& overrides = {}) {
  FlowRun r;
  r.run.scene = scene::load_scene_text(kSceneText, overrides);
  r.run.sim = std::make_unique<coupling::Simulation>(scene::make_one_way_model(r.run.scene),
                                                     scene::make_stones(r.run.scene),
                                                     scene::make_run_controls(r.run.scene));
  // Stream as the run command does: the writer reads frames and snapshots as they are recorded.
  r.run.dir = std::filesystem::temp_directory_path() /
              ("riprap_io_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(r.run.dir);
  // Streamed as a two-way run does it: the source gives only the snapshots not yet released
  // (the frames since the last write, and the latest), so a writer that read a snapshot twice
  // would throw.
  std::size_t released = 0;
  const io::FlowFrameSource source = [&](std::size_t k) -> const fluid::FlowSnapshot* {
    if (k >= r.flows.size() || (k < released && k + 1 != r.flows.size())) return nullptr;
    return &r.flows[k];
  };
  io::RunFileWriter w(r.run.dir, r.run.scene, r.run.sim->view(), io::RunFileWriter::Start::fresh,
                      source);
  while (!r.run.sim->finished()) {
    r.run.sim->advance_frame();
    while (r.flows.size() < r.run.sim->frames().size())
      r.flows.push_back(flow_snapshot_at(r.run.sim->frames()[r.flows.size()].time));
    w.write_new_frames();
    released = r.flows.size();
  }
  w.finish();
  return r;
}

}  // namespace riprap::io_test
