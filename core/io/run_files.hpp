#pragma once
// The one entry point the run command calls after a run: writes the files scene.output asks for
// into the run folder DIR (layout in docs/outputs.md):
//   output.vtk:  DIR/vtk/stones.pvd, DIR/vtk/stones_NNNNNN.vtp (one per frame), DIR/vtk/bed.vtp
//   output.hdf5: DIR/results.h5
// Each file is written under a temporary name and renamed; the .pvd last, so a collection never
// lists a frame that is not on disk. Reads the simulation, never changes it.
#include <filesystem>
#include <vector>

#include "coupling/simulation.hpp"
#include "scene/scene.hpp"

namespace riprap::io {

/// Writes the VTK series and/or results.h5 of a run. Returns the paths written (the .pvd, the
/// bed, results.h5; not every frame). Throws std::runtime_error naming the file on failure.
std::vector<std::filesystem::path> write_run_files(const std::filesystem::path& dir,
                                                   const scene::Scene& scene,
                                                   const coupling::OneWaySimulation& sim);

/// The VTK part alone, into folder vtk_dir (created if missing). Returns the .pvd path.
std::filesystem::path write_vtk_series(const std::filesystem::path& vtk_dir,
                                       const coupling::OneWaySimulation& sim);

}  // namespace riprap::io
