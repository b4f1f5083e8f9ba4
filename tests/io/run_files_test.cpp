// The entry points: RunFileWriter fed while the run goes writes the same files as
// write_run_files after it; an unfinished writer (a run that threw) leaves no stones.pvd, no
// results.h5 and no temporaries; a new run clears what an earlier run left in the folder.
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "io/run_files.hpp"
#include "io_test_run.hpp"

namespace fs = std::filesystem;
using namespace riprap;

namespace {

std::string bytes_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// h5dump of the whole file without its first line (which names the file).
std::string h5dump_text(const fs::path& p) {
  FILE* pipe = popen(("h5dump '" + p.string() + "' 2>/dev/null").c_str(), "r");
  std::string text;
  char buf[4096];
  while (std::size_t k = fread(buf, 1, sizeof buf, pipe)) text.append(buf, k);
  pclose(pipe);
  return text.substr(text.find('\n') + 1);
}

std::size_t count_tmp(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) n += e.path().extension() == ".tmp";
  return n;
}

TEST(RunFiles, StreamingWritesTheSameFilesAsAfterTheRun) {
  io_test::Run after = io_test::make_run("after");  // write_run_files after the run
  const fs::path dir = after.dir.string() + "_streamed";
  fs::remove_all(dir);
  coupling::Simulation sim(scene::make_one_way_model(after.scene), scene::make_stones(after.scene),
                           scene::make_run_controls(after.scene));
  {
    io::RunFileWriter w(dir, after.scene, sim.view());
    while (!sim.finished()) {
      sim.advance_frame();
      w.write_new_frames();
    }
    const auto paths = w.finish();
    ASSERT_EQ(paths.size(), 3u);
    EXPECT_EQ(paths[0], dir / "vtk" / "stones.pvd");
    EXPECT_EQ(paths[2], dir / "results.h5");
  }
  ASSERT_EQ(sim.frames().size(), after.sim->frames().size());
  for (std::size_t k = 0; k < sim.frames().size(); ++k) {
    const std::string name = io::stones_frame_name(k);
    EXPECT_EQ(bytes_of(dir / "vtk" / name), bytes_of(after.dir / "vtk" / name)) << name;
  }
  EXPECT_EQ(bytes_of(dir / "vtk/stones.pvd"), bytes_of(after.dir / "vtk/stones.pvd"));
  EXPECT_EQ(bytes_of(dir / "vtk/bed.vtp"), bytes_of(after.dir / "vtk/bed.vtp"));
  if (std::system("command -v h5dump >/dev/null 2>&1") == 0) {
    const std::string a = h5dump_text(dir / "results.h5"),
                      b = h5dump_text(after.dir / "results.h5");
    EXPECT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == b) << "h5dump of the streamed and the one-shot results.h5 differ";
  } else {
    std::cerr << "*** h5dump not found: results.h5 contents not compared ***\n";
  }
  EXPECT_EQ(count_tmp(dir), 0u);
  fs::remove_all(dir);
  fs::remove_all(after.dir);
}

TEST(RunFiles, AnUnfinishedWriterLeavesNothingPassingAsComplete) {
  const scene::Scene sc = scene::load_scene_text(io_test::kSceneText);
  coupling::Simulation sim(scene::make_one_way_model(sc), scene::make_stones(sc),
                           scene::make_run_controls(sc));
  const fs::path dir =
      fs::temp_directory_path() / ("riprap_io_unfinished_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    io::RunFileWriter w(dir, sc, sim.view());
    for (int k = 0; k < 3; ++k) {
      sim.advance_frame();
      w.write_new_frames();
    }
    EXPECT_TRUE(fs::exists(dir / "results.h5.tmp"));  // growing while the run goes
  }                                                   // destroyed without finish(): the run "threw"
  EXPECT_TRUE(fs::exists(dir / "vtk" / io::stones_frame_name(3)));
  EXPECT_FALSE(fs::exists(dir / "vtk/stones.pvd"));
  EXPECT_FALSE(fs::exists(dir / "results.h5"));
  EXPECT_EQ(count_tmp(dir), 0u);
  fs::remove_all(dir);
}

TEST(RunFiles, ANewRunClearsTheOutputsOfAnEarlierOne) {
  io_test::Run r = io_test::make_run("rerun");
  const fs::path stale = r.dir / "vtk" / io::stones_frame_name(99999);
  std::ofstream(stale) << "old";
  std::ofstream(r.dir / "vtk" / "notes.txt") << "the user's";
  io::write_run_files(r.dir, r.scene, r.sim->view());
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(r.dir / "vtk" / "notes.txt"));  // only riprap's own names go
  EXPECT_TRUE(fs::exists(r.dir / "results.h5"));
  r.scene.output.hdf5 = false;
  io::write_run_files(r.dir, r.scene, r.sim->view());
  EXPECT_FALSE(fs::exists(r.dir / "results.h5")) << "a results.h5 of an earlier run was kept";
  fs::remove_all(r.dir);
}

}  // namespace
