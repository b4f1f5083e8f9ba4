#include "io/run_files.hpp"

#include "io/hdf5_files.hpp"
#include "io/vtk_files.hpp"

namespace riprap::io {

namespace fs = std::filesystem;

fs::path write_vtk_series(const fs::path& vtk_dir, const coupling::OneWaySimulation& sim) {
  fs::create_directories(vtk_dir);
  const auto& frames = sim.frames();
  std::vector<PvdEntry> entries;
  entries.reserve(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const std::string name = stones_frame_name(k);
    write_stones_vtp(vtk_dir / name, sim.particles(), frames[k]);
    entries.push_back({frames[k].time, name});
  }
  write_bed_vtp(vtk_dir / "bed.vtp", sim.model().domain, sim.model().bed_z);
  const fs::path pvd = vtk_dir / "stones.pvd";
  write_pvd(pvd, entries);
  return pvd;
}

std::vector<fs::path> write_run_files(const fs::path& dir, const scene::Scene& scene,
                                      const coupling::OneWaySimulation& sim) {
  std::vector<fs::path> written;
  fs::create_directories(dir);
  if (scene.output.vtk) {
    written.push_back(write_vtk_series(dir / "vtk", sim));
    written.push_back(dir / "vtk" / "bed.vtp");
  }
  if (scene.output.hdf5) {
    written.push_back(dir / "results.h5");
    write_results_h5(written.back(), scene, sim);
  }
  return written;
}

}  // namespace riprap::io
