// Benchmark: the one-way run of a sample (default: the 277-stone paper case), timed over
// repeated runs, against two baselines:
//  (1) the same physics at the study's fixed 0.5 ms step (what a fixed-step code would do),
//      which also measures the error of the adaptive per-stone step (run time against error);
//  (2) the budget of issue 2: "well under a second" of simulation wall time.
// Usage: bench_one_way [scene.json] [repetitions]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "common/timer.hpp"
#include "coupling/simulation.hpp"
#include "scene/scene.hpp"

using namespace riprap;

namespace {

struct Timing {
  double median_s, min_s;
  std::int64_t steps;
  std::vector<coupling::StoneTrack> tracks;
};

Timing time_runs(const scene::Scene& sc, int reps) {
  const auto stones = scene::make_stones(sc);
  std::vector<double> t;
  Timing out{};
  for (int r = 0; r < reps; ++r) {
    const double t0 = wall_seconds();
    coupling::Simulation sim(scene::make_one_way_model(sc), stones, scene::make_run_controls(sc));
    while (!sim.finished()) sim.advance_frame();
    t.push_back(wall_seconds() - t0);
    out.steps = sim.steps();
    out.tracks = sim.tracks();
  }
  std::sort(t.begin(), t.end());
  out.median_s = t[t.size() / 2];
  out.min_s = t.front();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : RIPRAP_SOURCE_DIR "/samples/paper-2.00.json";
  const int reps = argc > 2 ? std::max(1, std::atoi(argv[2])) : 15;
  const scene::Scene adaptive = scene::load_scene_file(path);
  const scene::Scene fixed =
      scene::load_scene_file(path, {"time.max_step=0.0005", "time.relaxation_fraction=0.5"});
  std::printf("bench_one_way: %s (%s), %d repetitions, one-way coupling, OMP threads as set\n",
              adaptive.name.c_str(), path.c_str(), reps);
  const Timing a = time_runs(adaptive, reps);
  const Timing f = time_runs(fixed, std::max(1, reps / 5));
  double max_dx = 0.0, max_dt = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.tracks.size(); ++i) {
    if (a.tracks[i].status != coupling::StoneStatus::landed) continue;
    max_dx = std::max(max_dx, (a.tracks[i].landing_point - f.tracks[i].landing_point).norm());
    max_dt = std::max(max_dt, std::abs(a.tracks[i].landing_time - f.tracks[i].landing_time));
    ++n;
  }
  std::printf("%-34s %12s %12s %14s\n", "run", "median [s]", "min [s]", "steps");
  std::printf("%-34s %12.4f %12.4f %14lld\n", "adaptive (drag relaxation, RK4)", a.median_s,
              a.min_s, static_cast<long long>(a.steps));
  std::printf("%-34s %12.4f %12.4f %14lld\n", "baseline: fixed 0.5 ms step", f.median_s, f.min_s,
              static_cast<long long>(f.steps));
  std::printf("speed-up vs fixed 0.5 ms step: %.1fx wall, %.1fx fewer steps\n",
              f.median_s / a.median_s, static_cast<double>(f.steps) / static_cast<double>(a.steps));
  std::printf(
      "error of the adaptive step vs the 0.5 ms step over %zu landed stones: landing point "
      "max %.2e m, landing time max %.2e s\n",
      n, max_dx, max_dt);
  std::printf("budget 'well under a second': %.3f s = %.1f%% of 1 s\n", a.median_s,
              100.0 * a.median_s);
  return 0;
}
