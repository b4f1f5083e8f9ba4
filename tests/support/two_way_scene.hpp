#pragma once
// The small two-way test scene shared by tests/regression/two_way_run_test.cpp and
// tests/turbulence/two_way_test.cpp: three 16 kg stones thrown as a bag into a 1 m/s current on
// a coarse grid (0.5 m cells, 4 m of water), 1.3 s of it: every stone is in the water, two of
// them are in contact, the grid flow is disturbed by the stones. Header-only, like shell.hpp.
#include <memory>
#include <string>

#include "coupling/simulation.hpp"
#include "scene/scene.hpp"

namespace riprap::test {

/// The scene at `fps` frames per second (no files written).
inline scene::Scene three_stone_scene(double fps) {
  return scene::load_scene_file(
      std::string(RIPRAP_SOURCE_DIR) + "/samples/single-stone.json",
      {"output.frames_per_second=" + std::to_string(fps), "output.vtk=false", "output.hdf5=false",
       "output.report=false", "fluid.coupling=two_way", "fluid.cell_size=0.5", "water.depth=4",
       "release.position=[0.5, 0.0, 3.0]", "domain.x=[-1.0, 4.0]", "domain.y=[-1.0, 1.0]",
       "stones.gradation.table=[{\"mass\": 16, \"density\": 2650, \"count\": 3}]",
       "release.preset=bag", "release.solid_fraction=0.3", "time.end=1.3"});
}

/// A run of a scene as `riprap run` builds it (two-way when the scene asks for it).
inline std::unique_ptr<coupling::Simulation> make_run(const scene::Scene& sc) {
  const auto stones = scene::make_stones(sc);
  return std::make_unique<coupling::Simulation>(
      scene::make_one_way_model(sc), stones, scene::make_run_controls(sc),
      scene::make_contact_setup(sc, stones.size()), scene::make_two_way_setup(sc, stones));
}

}  // namespace riprap::test
