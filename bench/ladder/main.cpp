// bench_ladder: run time against error for one scene (issue 15 item 1; docs/dem.md "Run time
// against error"). Each rung of the ladder (bench/ladder/ladder.hpp) is one `riprap run` of the
// scene with a few `--set` overrides; its summary.json and its wall and CPU time are cached in
// DIR/rungs/NAME/, so the ladder is run rung by rung (one invocation each, or --all) and
// resumes where it stopped. Every invocation rewrites DIR/ladder.html and DIR/ladder.json from
// what is cached.
//   bench_ladder SCENE --out DIR              run the next rung not yet cached, write the page
//   bench_ladder SCENE --out DIR --all        run every rung not yet cached
//   bench_ladder SCENE --out DIR --rung NAME  run (or re-run) that rung
//   bench_ladder SCENE --out DIR --list       list the rungs and what is cached
//   bench_ladder SCENE --out DIR --page       only write the page
// Options: --set KEY=VALUE (on every rung, e.g. a design area), --two-way (the two-way ladder
// instead: bench/ladder/ladder.hpp two_way_ladder; its time is CPU time, so run it with
// OMP_NUM_THREADS=1),
// --max-seconds S (a rung whose run takes longer is stopped and recorded as failed),
// --budget S (run rungs not yet cached for about S seconds in all: for a time-limited slot),
// --riprap PATH (default: the riprap of this build).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "bench/ladder/ladder.hpp"
#include "bench/ladder/page.hpp"
#include "common/error.hpp"
#include "common/text_file.hpp"
#include "dem/contact_law.hpp"
#include "scene/scene.hpp"

extern char** environ;

using namespace riprap;
using ladder::Json;

namespace {

namespace fs = std::filesystem;

ladder::SceneFacts scene_facts(const fs::path& scene, const std::vector<std::string>& sets,
                               bool two_way) {
  const scene::Scene s = scene::load_scene_file(scene, sets);
  const auto stones = scene::make_stones(s);
  ladder::SceneFacts f;
  f.name = s.name;
  f.stones = stones.size();
  f.contacts = scene::make_contact_setup(s, stones.size()).enabled;
  f.youngs_modulus = s.contact.dem.stone.youngs_modulus;
  const auto law =
      dem::make_hertz_mindlin(s.contact.dem.stone, s.contact.dem.stone, s.contact.dem.stone_stone);
  f.rayleigh_min = std::numeric_limits<double>::infinity();
  for (const auto& st : stones) {
    f.rayleigh_min = std::min(
        f.rayleigh_min,
        dem::critical_dt(law, s.contact.dem.stone, 0.5 * st.diameter, st.density, 0.0).rayleigh);
  }
  if (two_way) {
    auto tw_sets = sets;
    tw_sets.push_back("fluid.coupling=two_way");
    const scene::Scene t = scene::load_scene_file(scene, tw_sets);
    f.cell_size_auto = scene::make_two_way_setup(t, scene::make_stones(t)).fluid.grid.cell_size;
    f.dt_max = t.fluid.dt_max;
    f.two_way = true;
  }
  return f;
}

// Runs argv with stdout and stderr into `log`; returns the exit code (or 128 + signal), the
// wall time and the CPU time (user + system) of the child.
int spawn(const std::vector<std::string>& args, const fs::path& log, double max_seconds,
          double& wall, double& cpu, bool& timed_out) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start {}: error {}", args[0], rc));
  int status = 0;
  rusage ru{};
  timed_out = false;
  for (;;) {
    const pid_t w = wait4(pid, &status, max_seconds > 0.0 ? WNOHANG : 0, &ru);
    if (w < 0) throw std::runtime_error("wait4 failed");
    if (w == pid) break;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!timed_out && t > max_seconds) {
      kill(pid, SIGKILL);
      timed_out = true;
    }
    usleep(20000);
  }
  wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  cpu = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
        1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

Json read_json(const fs::path& f) {
  std::ifstream in(f);
  if (!in) throw std::runtime_error("cannot read " + f.string());
  return Json::parse(in);
}

std::string tail(const fs::path& f, std::size_t n) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
  const auto nl = t.rfind('\n');
  t = nl == std::string::npos ? t : t.substr(nl + 1);
  return t.size() > n ? t.substr(t.size() - n) : t;
}

struct Options {
  fs::path scene, out, riprap;
  std::vector<std::string> sets;
  double max_seconds = 0.0;  ///< stop a rung's run after this long (0: no limit)
  double budget = 0.0;       ///< run rungs for about this long in all (0: one rung, or --all)
};

std::vector<std::string> full_sets(const Options& o, const ladder::Rung& r) {
  std::vector<std::string> s = o.sets;
  s.insert(s.end(), r.sets.begin(), r.sets.end());
  return s;
}

std::size_t file_hash(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return std::hash<std::string>{}(text.str());
}

// What a cached rung must match to be reused: the scene file's text, the overrides and the
// riprap program's bytes (a rebuilt riprap with other defaults or other numerics runs again).
Json cache_key(const Options& o, const ladder::Rung& r) {
  static const std::size_t riprap_hash = file_hash(o.riprap);
  return {{"scene", fs::absolute(o.scene).string()},
          {"scene_hash", file_hash(o.scene)},
          {"riprap_hash", riprap_hash},
          {"sets", full_sets(o, r)}};
}

fs::path rung_dir(const Options& o, const std::string& name) {
  return o.out / "rungs" / name;
}

bool cached(const Options& o, const ladder::Rung& r) {
  const auto f = rung_dir(o, r.name) / "bench.json";
  if (!fs::exists(f)) return false;
  const Json b = read_json(f);
  return b.value("key", Json()) == cache_key(o, r);
}

// Runs one rung and caches its result; with `discard_on_timeout` a run stopped by `limit` is
// not cached (it was cut by the invocation's --budget, not by --max-seconds) and false is
// returned.
bool run_rung(const Options& o, const ladder::Rung& r, double limit, bool discard_on_timeout) {
  const auto dir = rung_dir(o, r.name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<std::string> args{
      o.riprap.string(),      "run", o.scene.string(), "--out",
      (dir / "run").string(), "-q",  "--set",          "output.report=false"};
  for (const auto& s : full_sets(o, r)) {
    args.push_back("--set");
    args.push_back(s);
  }
  std::string cmd;
  for (const auto& a : args) {
    if (!cmd.empty()) cmd += ' ';
    cmd += a;
  }
  std::cout << "bench_ladder: " << r.name << ": " << cmd << std::endl;
  double wall = 0.0, cpu = 0.0;
  bool timed_out = false;
  const int rc = spawn(args, dir / "run.log", limit, wall, cpu, timed_out);
  if (timed_out && discard_on_timeout) {
    fs::remove_all(dir);
    std::cout << fmt::format("bench_ladder: {}: cut by --budget after {:.1f} s, not cached\n",
                             r.name, wall);
    return false;
  }
  Json b{{"key", cache_key(o, r)},
         {"command", cmd},
         {"exit_code", rc},
         {"wall_s", wall},
         {"cpu_s", cpu}};
  if (rc == 0) {
    // Keep what the comparison reads; the history and VTK frames of every rung would fill disks.
    fs::copy_file(dir / "run" / "summary.json", dir / "summary.json",
                  fs::copy_options::overwrite_existing);
    fs::remove_all(dir / "run");
  } else {
    b["failure"] = timed_out ? fmt::format("stopped after --max-seconds {} s", limit)
                             : fmt::format("exit {}: {}", rc, tail(dir / "run.log", 300));
  }
  write_text_atomic(dir / "bench.json", b.dump(1) + "\n");
  std::cout << fmt::format("bench_ladder: {}: exit {}, wall {:.2f} s, cpu {:.2f} s", r.name, rc,
                           wall, cpu)
            << std::endl;
  return true;
}

std::vector<ladder::Result> collect(const Options& o, const std::vector<ladder::Rung>& rungs,
                                    ladder::TimeMeasure measure) {
  std::vector<ladder::Result> rs;
  for (const auto& r : rungs) {
    ladder::Result res;
    res.rung = r;
    const ladder::Rung* source = &r;
    for (const auto& q : rungs)
      if (!r.same_run_as.empty() && q.name == r.same_run_as) source = &q;
    if (cached(o, *source)) {
      const Json b = read_json(rung_dir(o, source->name) / "bench.json");
      res.ran = true;
      res.wall_s = b["wall_s"].get<double>();
      res.cpu_s = b["cpu_s"].get<double>();
      if (b["exit_code"].get<int>() != 0) {
        res.failed = true;
        res.failure = b.value("failure", std::string("non-zero exit"));
      } else {
        res.summary = read_json(rung_dir(o, source->name) / "summary.json");
      }
    }
    rs.push_back(std::move(res));
  }
  for (auto& res : rs) {
    if (!res.ran || res.failed) continue;
    const std::string ref = res.rung.reference.empty() ? res.rung.name : res.rung.reference;
    for (const auto& q : rs)
      if (q.rung.name == ref && q.ran && !q.failed)
        res.error = ladder::compare(res.summary, q.summary);
  }
  ladder::resolve_times(rs, measure);
  return rs;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Run time against error: a ladder of settings of one scene against its reference"};
  Options o;
  o.riprap = RIPRAP_BINARY;
  std::vector<std::string> only;
  bool all = false, list = false, page_only = false, two_way = false;
  app.add_option("scene", o.scene, "scene file")->required()->check(CLI::ExistingFile);
  app.add_option("--out,-o", o.out, "folder of the cache and the page")->required();
  app.add_option("--set", o.sets, "KEY=VALUE override on every rung");
  app.add_option("--rung", only, "run (again) this rung");
  app.add_flag("--all", all, "run every rung not yet cached");
  app.add_flag("--list", list, "list the rungs and their cache state");
  app.add_flag("--page", page_only, "only write the page from the cache");
  app.add_flag("--two-way", two_way,
               "the two-way ladder (fluid cell size, step bound, mapping, slip correction, "
               "one-way) instead of the one-way one");
  app.add_option("--riprap", o.riprap, "the riprap program");
  app.add_option("--budget", o.budget,
                 "run rungs not yet cached for at most about this many seconds in all");
  app.add_option("--max-seconds", o.max_seconds,
                 "stop a rung's run after this many seconds and record it as failed");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto facts = scene_facts(o.scene, o.sets, two_way);
    const auto rungs = ladder::default_ladder(facts);
    fs::create_directories(o.out);
    if (list) {
      for (const auto& r : rungs) {
        std::cout << fmt::format("{:<22} {:<9} {:<7} {}\n", r.name, r.tier,
                                 !r.same_run_as.empty() ? "reuses"
                                 : cached(o, r)         ? "cached"
                                                        : "-",
                                 r.value);
      }
      return 0;
    }
    if (!page_only) {
      std::vector<const ladder::Rung*> todo;
      for (const auto& r : rungs) {
        if (!r.same_run_as.empty()) continue;
        const bool named = std::find(only.begin(), only.end(), r.name) != only.end();
        if (!only.empty() ? named : !cached(o, r)) todo.push_back(&r);
      }
      if (!only.empty() && todo.size() != only.size()) {
        std::cerr << "bench_ladder: --rung: no such rung (see --list)\n";
        return 2;
      }
      if (only.empty() && !all && o.budget <= 0.0 && todo.size() > 1) todo.resize(1);
      // --budget: more rungs while at least 30 s are left; the first rung gets --max-seconds,
      // later ones at most the time left (a rung cut by the budget is not cached: the next
      // invocation starts with it).
      const auto t0 = std::chrono::steady_clock::now();
      for (std::size_t k = 0; k < todo.size(); ++k) {
        const double used =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double left = o.budget - used;
        if (o.budget > 0.0 && k > 0 && left < 30.0) break;
        double limit = o.max_seconds;
        if (o.budget > 0.0 && k > 0) limit = limit > 0.0 ? std::min(limit, left) : left;
        if (!run_rung(o, *todo[k], limit, o.budget > 0.0 && k > 0)) break;
      }
      if (todo.empty()) std::cout << "bench_ladder: every rung is cached\n";
    }
    const auto results = collect(o, rungs, ladder::time_measure(facts));
    ladder::write_page(facts, results, o.out);
    std::size_t left = 0;
    for (const auto& r : results) left += r.ran ? 0 : 1;
    std::cout << fmt::format("bench_ladder: {} written ({} rungs not run yet)\n",
                             (o.out / "ladder.html").string(), left);
    for (const auto& r : results) {
      if (!r.error) continue;
      std::cout << fmt::format(
          "  {:<22} {:7.2f} s  drift {:6.2f} %  settling {:6.2f} %  W1 {:6.2f} %{}\n", r.rung.name,
          r.time_s, 100.0 * r.error->drift_err, 100.0 * r.error->settling_err,
          100.0 * r.error->wasserstein_rel, r.rung.is_auto ? "  <- auto" : "");
    }
    return 0;
  } catch (const InputError& e) {
    std::cerr << "bench_ladder: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bench_ladder: " << e.what() << "\n";
    return 1;
  }
}
