// Benchmark: the cost of the output files (issue 5 acceptance: "writing frames adds < 10 % to the
// paper sample's run time at 20 frames per second"). Times the one-way run of a sample (default:
// the 277-stone paper case at its own 20 frames/s) and, separately, io::write_run_files of that
// run: the VTK series alone, results.h5 alone, and both, each the median of repeated writes into
// a scratch folder. The baseline is the run itself; the ratio is write time / run time.
// Both wall time and process CPU time (all threads) are printed: on a shared machine the wall
// figures swing with the load, the CPU figures much less. The run uses OpenMP over stones, the
// writers one thread, so the CPU ratio is the fair one for "work added"; the wall ratio is what
// a user waits on an idle machine with as many cores as OMP threads.
// Usage: bench_io [scene.json] [repetitions] [keep_dir] [key=value ...]
//   keep_dir: also leave the files there; key=value: scene overrides as with riprap run --set
//   (e.g. contact.model=hertz_mindlin for the run with contacts).
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/timer.hpp"
#include "coupling/simulation.hpp"
#include "io/checkpoint.hpp"
#include "io/run_files.hpp"
#include "scene/scene.hpp"

using namespace riprap;
namespace fs = std::filesystem;

namespace {

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

std::uintmax_t folder_bytes(const fs::path& dir) {
  std::uintmax_t b = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) b += e.file_size();
  return b;
}

struct WriteTiming {
  double wall_s, cpu_s;  ///< medians
  std::uintmax_t bytes;
};

WriteTiming time_writes(const fs::path& dir, scene::Scene sc, const coupling::Simulation& sim,
                        bool vtk, bool hdf5, int reps) {
  sc.output.vtk = vtk;
  sc.output.hdf5 = hdf5;
  std::vector<double> t, c;
  std::uintmax_t bytes = 0;
  for (int r = 0; r < reps; ++r) {
    fs::remove_all(dir);
    const double t0 = wall_seconds(), c0 = cpu_seconds();
    io::write_run_files(dir, sc, sim.view());
    c.push_back(cpu_seconds() - c0);
    t.push_back(wall_seconds() - t0);
    bytes = folder_bytes(dir);
  }
  fs::remove_all(dir);
  return {median(t), median(c), bytes};
}

/// Checkpoints of the finished run's state and frames, as `--checkpoint-every 1frame` would write
/// them at its end (the cost grows with the stones and contacts, the log part with the frames).
struct CheckpointTiming {
  double per_checkpoint_s;     ///< median wall time of one state file (fsync'ed)
  std::uintmax_t state_bytes;  ///< size of one state file
  double log_s;                ///< appending every frame to the frame log (fdatasync'ed)
  std::uintmax_t log_bytes;
};

CheckpointTiming time_checkpoints(const fs::path& dir, const scene::Scene& sc,
                                  const coupling::Simulation& sim, int reps) {
  std::vector<double> t;
  CheckpointTiming r{};
  fs::remove_all(dir);
  {
    io::Checkpointer ck(dir, io::parse_checkpoint_every("1frame"));
    const double t0 = wall_seconds();
    ck.write(sc, sim.view(), {}, 0.0);  // first write: the whole frame log, then one state file
    const double first = wall_seconds() - t0;
    for (int k = 0; k < std::max(reps, 3); ++k) {
      const double t1 = wall_seconds();
      ck.write(sc, sim.view(), {}, 0.0);  // later writes: no new frames, one state file
      t.push_back(wall_seconds() - t1);
    }
    r.per_checkpoint_s = median(t);
    r.log_s = std::max(0.0, first - r.per_checkpoint_s);
    for (const auto& e : fs::directory_iterator(dir / "checkpoint")) {
      if (e.path().extension() == ".rrck") r.state_bytes = e.file_size();
      if (e.path().extension() == ".rrfl") r.log_bytes = e.file_size();
    }
  }
  fs::remove_all(dir);
  return r;
}

/// As the run command does it: RunFileWriter fed after every frame of a fresh run; only the
/// writer's calls are timed (the run between them is not).
WriteTiming time_streamed(const fs::path& dir, const scene::Scene& sc,
                          const std::vector<coupling::StoneInit>& stones, int reps) {
  std::vector<double> t, c;
  std::uintmax_t bytes = 0;
  for (int r = 0; r < reps; ++r) {
    fs::remove_all(dir);
    coupling::Simulation sim(scene::make_one_way_model(sc), stones, scene::make_run_controls(sc),
                             scene::make_contact_setup(sc, stones.size()));
    double wall = 0.0, cpu = 0.0;
    auto timed = [&](auto&& f) {
      const double t0 = wall_seconds(), c0 = cpu_seconds();
      f();
      cpu += cpu_seconds() - c0;
      wall += wall_seconds() - t0;
    };
    std::unique_ptr<io::RunFileWriter> w;
    timed([&] { w = std::make_unique<io::RunFileWriter>(dir, sc, sim.view()); });
    while (!sim.finished()) {
      sim.advance_frame();
      timed([&] { w->write_new_frames(); });
    }
    timed([&] { w->finish(); });
    t.push_back(wall);
    c.push_back(cpu);
    bytes = folder_bytes(dir);
  }
  fs::remove_all(dir);
  return {median(t), median(c), bytes};
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> pos, overrides;
  for (int i = 1; i < argc; ++i)
    (std::string(argv[i]).find('=') != std::string::npos ? overrides : pos).push_back(argv[i]);
  const std::string path = pos.size() > 0 ? pos[0] : RIPRAP_SOURCE_DIR "/samples/paper-2.00.json";
  const int reps = pos.size() > 1 ? std::max(1, std::atoi(pos[1].c_str())) : 7;
  const scene::Scene sc = scene::load_scene_file(path, overrides);
  const auto stones = scene::make_stones(sc);
  // The simulation is built as `riprap run` builds it: contacts as the scene's contact.model says
  // (auto: on for two stones or more).
  const bool contacts = scene::make_contact_setup(sc, stones.size()).enabled;
  std::printf("bench_io: %s (%s), %zu stones, %g frames/s, %d repetitions, contacts %s\n",
              sc.name.c_str(), path.c_str(), stones.size(), sc.output.frames_per_second, reps,
              contacts ? "on (hertz_mindlin)" : "off (point particles)");

  std::vector<double> run_t, run_c;
  std::unique_ptr<coupling::Simulation> sim;
  for (int r = 0; r < reps; ++r) {
    const double t0 = wall_seconds(), c0 = cpu_seconds();
    sim = std::make_unique<coupling::Simulation>(scene::make_one_way_model(sc), stones,
                                                 scene::make_run_controls(sc),
                                                 scene::make_contact_setup(sc, stones.size()));
    while (!sim->finished()) sim->advance_frame();
    run_c.push_back(cpu_seconds() - c0);
    run_t.push_back(wall_seconds() - t0);
  }
  const double run_s = median(run_t), run_cpu = median(run_c);
  const std::size_t nf = sim->frames().size();

  const fs::path dir =
      fs::temp_directory_path() / ("riprap_bench_io_" + std::to_string(::getpid()));
  const WriteTiming vtk = time_writes(dir, sc, *sim, true, false, reps);
  const WriteTiming h5 = time_writes(dir, sc, *sim, false, true, reps);
  const WriteTiming both = time_writes(dir, sc, *sim, true, true, reps);
  const WriteTiming streamed = time_streamed(dir, sc, stones, reps);

  std::printf("%-36s %9s %9s %8s %9s %9s\n", "what", "wall [s]", "cpu [s]", "MiB", "wall/run",
              "cpu/run");
  std::printf("%-36s %9.4f %9.4f %8s %9s %9s\n", "baseline: run (no files)", run_s, run_cpu, "-",
              "-", "-");
  auto row = [&](const char* name, const WriteTiming& w) {
    std::printf("%-36s %9.4f %9.4f %8.2f %8.1f%% %8.1f%%\n", name, w.wall_s, w.cpu_s,
                static_cast<double>(w.bytes) / (1 << 20), 100.0 * w.wall_s / run_s,
                100.0 * w.cpu_s / run_cpu);
  };
  row("VTK series (pvd + vtp frames + bed)", vtk);
  row("results.h5", h5);
  row("both (write_run_files)", both);
  row("both, streamed (RunFileWriter)", streamed);
  std::printf("%zu frames of %zu stones: %.3f ms (cpu) per frame for both files\n", nf,
              stones.size(), 1e3 * both.cpu_s / static_cast<double>(nf));
  const CheckpointTiming ck = time_checkpoints(dir, sc, *sim, reps);
  std::printf(
      "checkpoint: %.2f ms per state file (%.1f KiB, fsync'ed); frame log of all %zu frames "
      "%.2f ms (%.2f MiB)\n",
      1e3 * ck.per_checkpoint_s, static_cast<double>(ck.state_bytes) / 1024.0, nf, 1e3 * ck.log_s,
      static_cast<double>(ck.log_bytes) / (1 << 20));
  if (pos.size() > 2) {
    io::write_run_files(pos[2], sc, sim->view());
    std::printf("files left in %s\n", pos[2].c_str());
  }
  std::printf(
      "the 10 %% target holds for runs of at least %.2f s cpu (%.2f s wall) with this output\n",
      10.0 * both.cpu_s, 10.0 * both.wall_s);
  std::printf("target: writing adds < 10 %% to the run: cpu %s, wall %s\n",
              both.cpu_s < 0.1 * run_cpu ? "met" : "NOT met",
              both.wall_s < 0.1 * run_s ? "met" : "NOT met");
  return 0;
}
