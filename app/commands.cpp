#include "app/commands.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "app/companion.hpp"
#include "app/progress.hpp"
#include "common/archive.hpp"
#include "common/error.hpp"
#include "common/timer.hpp"
#include "coupling/fidelity.hpp"
#include "coupling/simulation.hpp"
#include "io/checkpoint.hpp"
#include "io/run_files.hpp"
#include "io/summary.hpp"
#include "io/tables.hpp"
#include "render/paraview_script.hpp"
#include "render/report_files.hpp"
#include "render/report_pdf.hpp"
#include "scene/scene.hpp"

namespace riprap::app {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> run_warnings(const coupling::RunView& run,
                                      const coupling::FidelityChoice& fid) {
  std::vector<std::string> w;
  const auto pr = run.progress();
  if (pr.exited > 0) {
    std::size_t rolled = 0;
    for (const auto& tr : run.tracks()) {
      rolled += tr.status == coupling::StoneStatus::exited && tr.reached_bed;
    }
    w.push_back(fmt::format(
        "{} of {} stones left the domain ({} of them after landing, moved along the bed by the "
        "current); each is listed with exit point and time; drift statistics count the stones "
        "that reached the bed inside the domain",
        pr.exited, pr.total, rolled));
  }
  if (pr.total - pr.landed - pr.exited > 0) {
    w.push_back(fmt::format("{} stones were still in the water at the end time",
                            pr.total - pr.landed - pr.exited));
  }
  if (fid.cloud_effects_ignored)
    w.push_back("collective (cloud) settling not modelled: " + fid.reason);
  if (!run.contacts()) {
    w.push_back(
        "contact model \"none\": stones do not collide and the bed stops each stone at "
        "first contact, so rest time equals settling time and the deposit has no thickness");
  }
  return w;
}

void print_table(const io::OrderedJson& summary) {
  std::printf("%-6s %8s %6s %7s %10s %10s %10s\n", "class", "d [m]", "count", "landed",
              "drift_x[m]", "std [m]", "settle[s]");
  for (const auto& c : summary["classes"]) {
    const auto& dx = c["drift_x"];
    const auto& st = c["settling_time"];
    std::printf("%-6d %8.3f %6ld %7ld %10s %10s %10s\n", c["class"].get<int>(),
                c["diameter"].get<double>(), c["count"].get<long>(), c["landed"].get<long>(),
                dx.is_object() ? fmt::format("{:.2f}", dx["mean"].get<double>()).c_str() : "-",
                dx.is_object() ? fmt::format("{:.2f}", dx["std"].get<double>()).c_str() : "-",
                st.is_object() ? fmt::format("{:.2f}", st["mean"].get<double>()).c_str() : "-");
  }
}

void write_status(const fs::path& dir, const std::string& state, const std::string& detail,
                  io::OrderedJson extra = io::OrderedJson::object()) {
  io::OrderedJson j{{"state", state}, {"detail", detail}};
  for (auto& [k, v] : extra.items()) j[k] = v;
  io::write_text_atomic(dir / "status.json", j.dump(2) + "\n");
}

std::unique_ptr<coupling::Simulation> make_simulation(
    const scene::Scene& sc, const std::vector<coupling::StoneInit>& stones) {
  auto sim = std::make_unique<coupling::Simulation>(
      scene::make_one_way_model(sc), stones, scene::make_run_controls(sc),
      scene::make_contact_setup(sc, stones.size()), scene::make_two_way_setup(sc, stones));
  // Turbulent dispersion (/current/turbulence): one-way, the walk on the current; two-way, its
  // sub-grid part on the grid flow (coupling/turbulence/subgrid.hpp).
  if (auto p = scene::make_flow_perturbation(sc, stones)) sim->add_flow_perturbation(std::move(p));
  return sim;
}

coupling::FidelityChoice fidelity_of(const scene::Scene& sc,
                                     const std::vector<coupling::StoneInit>& stones,
                                     const coupling::RunView& run) {
  coupling::FidelityInput in;
  in.request = sc.fluid.coupling;
  in.depth = sc.water.depth;
  in.water = sc.water.present;
  in.water_density = sc.water.density;
  in.gravity = sc.gravity.norm();
  const scene::CouplingDecision decision = scene::decide_coupling(sc, stones);
  in.auto_fallback = decision.fallback;
  auto fid = coupling::choose_fidelity(in, stones, run.terminal_speeds());
  if (const coupling::TwoWayCoupler* tw = run.two_way()) {
    const auto& g = tw->solver().grid();
    fid.coupling = "two_way";
    fid.reason = fmt::format(
        "two_way ({}): volume-averaged Navier-Stokes (PISO) on a {} x {} x {} grid of {:.3g} m "
        "cells, stones mapped with a {} and the drag exchanged both ways; {} stones released "
        "together, fall-out height Z_f = {:.1f} m (Bush et al. 2003)",
        decision.reason, g.n[0], g.n[1], g.n[2], g.h[0],
        sc.fluid.mapping == coupling::MapMode::kernel ? "stone-sized Gaussian kernel"
                                                      : "centre-cell mapping",
        fid.group_size, fid.fallout_height);
    fid.cloud_effects_ignored = false;
  }
  if (run.contacts()) {
    const auto& dem = sc.contact.dem;
    fid.contacts = fmt::format(
        "hertz_mindlin between stones and with the bed (E = {:.3g} Pa, e = {:g}, mu = {:g}, "
        "rolling friction {:g}){}; contact-sized steps only while stones are in or near contact"
        "{}{}",
        sc.material.youngs_modulus, sc.material.restitution, sc.material.friction,
        sc.material.rolling_friction,
        sc.contact.automatic ? " (auto: the scene's stones can meet)" : "",
        dem.sleep.enabled ? ", stones at rest sleep until hit" : "",
        run.model().bed_layer ? ", every stone feels the uniform current above a rough-bed "
                                "log-law wall layer (same depth mean)"
                              : "");
  } else if (sc.contact.automatic) {
    fid.contacts += " (auto: a single stone cannot meet another)";
  }
  return fid;
}

/// One run segment: from the start, or from a restored checkpoint, to the end.
struct Segment {
  const scene::Scene& sc;
  coupling::Simulation& sim;
  coupling::FidelityChoice fid;
  fs::path out;
  bool quiet = false;
  std::optional<io::CheckpointCadence> cadence;
  const io::LoadedCheckpoint* from = nullptr;  ///< resumed from this checkpoint
  double t_start = 0.0;                        ///< wall clock at the segment's start
};

/// report.html and summary.json of a finished segment (the run's totals over all segments).
template <class TotalNow>
void write_summary(const Segment& g, io::RunFacts& facts, double checkpoint_s,
                   const TotalNow& total_now, OneWayCompanion* companion) {
  facts.warnings = run_warnings(g.sim.view(), g.fid);
  io::OrderedJson shift;  // two-way: the landing shift per class against one-way
  if (companion) {
    std::string sentence;
    shift = landing_shift(g.sim.view(), companion->finish().view(), sentence);
    facts.one_way_companion_s = companion->wall_seconds();
    facts.fidelity.reason += sentence;
  }
  // The report shows only the simulation's wall time, known here; summary.json is written
  // once, last, with the output time that includes the report.
  const double t_out = wall_seconds();
  io::OrderedJson summary = io::make_summary(g.sc, g.sim.view(), facts);
  if (!shift.is_null()) summary["landing_shift"] = std::move(shift);
  // A report that cannot be drawn must not cost the run: summary.json is still written, and
  // the run ends as failed with the reason (rebuild it later with `riprap report DIR`).
  std::string report_error;
  if (g.sc.output.report) {
    try {
      render::write_report(render::load_run(g.out, summary));
    } catch (const std::exception& e) {
      report_error = e.what();
    }
  }
  facts.wall.output += wall_seconds() - t_out;
  facts.wall.total = total_now();
  facts.checkpoint_s = checkpoint_s;
  summary["wall_time"] = io::wall_time_json(g.sim.view(), facts);
  io::write_tables(g.out, summary);  // stones.csv, classes.csv: the summary for spreadsheets
  io::write_text_atomic(g.out / "summary.json", summary.dump(2) + "\n");
  if (!report_error.empty()) {
    throw std::runtime_error("report.html not written (summary.json is): " + report_error);
  }
  if (!g.quiet) {
    print_table(summary);
    std::printf("fidelity: %s\nwrote %s\n", facts.fidelity.reason.c_str(),
                (g.out / "summary.json").string().c_str());
  }
}

int execute(const Segment& g) {
  const scene::Scene& sc = g.sc;
  coupling::Simulation& sim = g.sim;
  io::RunFacts facts;
  facts.fidelity = g.fid;
  io::WallTimes before;  // wall time of earlier segments (up to their last checkpoint)
  double checkpoint_s = 0.0;
  if (g.from) {
    before = g.from->wall;
    checkpoint_s = g.from->checkpoint_wall;
    facts.wall = before;
  }
  const auto total_now = [&] { return before.total + wall_seconds() - g.t_start; };
  io::OrderedJson started{{"pid", static_cast<long>(::getpid())}};
  if (g.from) started["resumed_from"] = g.from->file.filename().string();
  write_status(g.out, "running", sc.name, started);
  try {
    // A two-way run's one-way companion runs beside it from the start (companion.hpp).
    std::optional<OneWayCompanion> companion;
    if (sim.two_way()) {
      scene::Scene one_sc = sc;
      one_sc.fluid.coupling = coupling::CouplingRequest::one_way;
      companion.emplace(make_simulation(one_sc, scene::make_stones(one_sc)));
    }
    ProgressPrinter progress(g.quiet);
    // VTK series and results.h5, as output asks (continued after a resume)
    // A two-way run also writes its grid flow at every stone frame (flow.pvd, results.h5 /flow),
    // streamed: each snapshot is dropped once its files and the frame log have it.
    io::FlowFrameSource flows;
    if (sim.two_way()) flows = [&sim](std::size_t k) { return sim.flow_frame(k); };
    io::RunFileWriter files(
        g.out, sc, sim.view(),
        g.from ? io::RunFileWriter::Start::resume : io::RunFileWriter::Start::fresh, flows,
        g.from ? &g.from->flow : nullptr);
    for (const auto& f : files.missing_flow_files())
      std::fprintf(stderr,
                   "riprap: vtk/%s was not on disk and cannot be rebuilt (the checkpoint "
                   "keeps only its planes); flow.pvd leaves it out\n",
                   f.c_str());
    std::optional<io::Checkpointer> checkpoints;
    if (g.cadence && g.from) checkpoints.emplace(g.out, *g.cadence, *g.from);
    if (g.cadence && !g.from) checkpoints.emplace(g.out, *g.cadence);
    while (!sim.finished()) {
      {
        ScopedTimer timer(facts.wall.simulation);
        sim.advance_frame();
      }
      {
        ScopedTimer timer(facts.wall.output);
        files.write_new_frames();
      }
      if (checkpoints) {
        ScopedTimer timer(checkpoint_s);
        checkpoints->log_frames(sim.view(), flows);
      }
      // Only between frames, after the frame files: the state saved does not depend on when
      // the clock asked for it, and every frame it lists is on disk.
      if (checkpoints && !sim.finished() && checkpoints->due(sim.frames().size())) {
        ScopedTimer timer(checkpoint_s);
        files.sync_flow_files();
        io::WallTimes w = facts.wall;
        w.total = total_now();
        const fs::path p = checkpoints->write(sc, sim.view(), w, checkpoint_s, flows);
        io::OrderedJson info = started;
        info["checkpoint"] = (fs::path("checkpoint") / p.filename()).string();
        info["checkpoint_time"] = sim.time();
        write_status(g.out, "running", sc.name, info);
      }
      sim.release_flow_frames(sim.frames().size());  // written and logged: drop (not the latest)
      progress.update(sim.progress());
    }
    {
      ScopedTimer timer(facts.wall.output);
      files.finish();
      if (sc.output.vtk) render::write_paraview_script(g.out);  // paraview --script=DIR/...
    }
    progress.update(sim.progress(), true);
    write_summary(g, facts, checkpoint_s, total_now, companion ? &*companion : nullptr);
    write_status(g.out, "done", "");
    // A finished run has nothing to resume: its checkpoints go (status "done" says why).
    if (checkpoints) checkpoints->remove();
  } catch (const std::exception& e) {
    io::OrderedJson info = started;
    if (io::has_checkpoint(g.out)) info["resume"] = "riprap resume " + g.out.string();
    write_status(g.out, "failed", e.what(), info);
    throw;
  }
  return 0;
}

/// An output folder named by `option`: refused (usage error, exit 2) when it or one of its
/// parents exists as something other than a folder. Touches nothing.
void check_out_dir(const fs::path& dir, const std::string& option) {
  std::error_code ec;
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    const auto st = fs::status(p, ec);
    if (fs::exists(st) && !fs::is_directory(st)) {
      throw InputError(option, dir.string(),
                       p == dir
                           ? "a folder (created when missing), not an existing file"
                           : "a folder path; its part " + p.string() + " is a file, not a folder");
    }
    if (p == p.parent_path()) break;
  }
}

/// Creates the checked output folder; a failure (permissions, read-only disk) is a usage error.
void make_out_dir(const fs::path& dir, const std::string& option) {
  try {
    fs::create_directories(dir);
  } catch (const fs::filesystem_error& e) {
    throw InputError(option, dir.string(),
                     "a folder riprap can create (" + e.code().message() + ")");
  }
}

/// state of DIR/status.json, or "" if there is none.
std::string status_state(const fs::path& dir) {
  std::ifstream in(dir / "status.json");
  if (!in) return "";
  try {
    return io::OrderedJson::parse(in).value("state", "");
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace

int check_command(const fs::path& scene_path, const std::vector<std::string>& overrides) {
  const scene::Scene sc = scene::load_scene_file(scene_path, overrides);
  const auto stones = scene::make_stones(sc);
  // Everything run refuses before it starts, check refuses too (e.g. a /time/dem_step above the
  // stability limit, known only once the stones are made).
  make_simulation(sc, stones);
  std::printf("%s: ok (%zu stones, preset and keys valid)\n", scene_path.string().c_str(),
              stones.size());
  return 0;
}

int run_command(const RunOptions& o) {
  const double t_start = wall_seconds();
  // Everything that can reject the input happens before the output folder is touched.
  check_out_dir(o.out, "--out");
  std::optional<io::CheckpointCadence> cadence;
  if (!o.checkpoint_every.empty()) cadence = io::parse_checkpoint_every(o.checkpoint_every);
  const scene::Scene sc = scene::load_scene_file(o.scene, o.overrides);
  const auto stones = scene::make_stones(sc);
  const auto sim = make_simulation(sc, stones);
  make_out_dir(o.out, "--out");
  const io::FolderLock lock(o.out);
  // An earlier run's checkpoints must not be resumed into this run's files.
  fs::remove_all(o.out / "checkpoint");
  return execute(
      {sc, *sim, fidelity_of(sc, stones, sim->view()), o.out, o.quiet, cadence, nullptr, t_start});
}

int resume_command(const ResumeOptions& o) {
  const double t_start = wall_seconds();
  const fs::path& dir = o.dir;
  if (!fs::is_directory(dir))
    throw InputError("DIR", dir.string(), "the output folder of a riprap run");
  const std::string state = status_state(dir);
  if (state == "done")
    throw InputError("DIR", dir.string(),
                     "an unfinished run: this one finished (status.json: done), nothing to "
                     "resume");
  if (!io::has_checkpoint(dir))
    throw InputError(
        "DIR", dir.string(),
        "a run folder with a checkpoint (DIR/checkpoint/checkpoint_*.rrck, written "
        "by riprap run --checkpoint-every); " +
            std::string(state.empty() ? "this is not a riprap run folder"
                                      : "this run (status.json: " + state + ") wrote none"));
  const io::FolderLock lock(dir);
  io::LoadedCheckpoint ck = io::load_checkpoint(dir);
  if (ck.version != RIPRAP_VERSION)
    throw CheckpointError(ck.file.string() + " was written by riprap " + ck.version +
                          "; this is riprap " + RIPRAP_VERSION +
                          " (a resume must use the same version to end bit-identical)");
  const auto cadence =
      io::parse_checkpoint_every(o.checkpoint_every.empty() ? ck.cadence : o.checkpoint_every);
  const scene::Scene sc = scene::load_scene_text(ck.scene_json);
  const auto stones = scene::make_stones(sc);
  const auto sim = make_simulation(sc, stones);
  ArchiveReader ar(ck.state);
  // A copy: the checkpointer of the resumed segment continues the frame log from ck.frames (a
  // moved-from, empty list made it log every frame again, after the cut-back log).
  sim->restore_state(ar, ck.frames);  // ck.flow (two-way): the planes for results.h5
  if (!ar.at_end()) throw CheckpointError(ck.file.string() + ": state longer than expected");
  for (const auto& r : ck.rejected) std::fprintf(stderr, "riprap: skipped %s\n", r.c_str());
  if (!o.quiet)
    std::fprintf(stderr, "riprap: resuming %s from %s at t = %.6g s (%zu frames)\n",
                 dir.string().c_str(), ck.file.filename().string().c_str(), sim->time(),
                 sim->frames().size());
  return execute(
      {sc, *sim, fidelity_of(sc, stones, sim->view()), dir, o.quiet, cadence, &ck, t_start});
}

int report_command(const std::vector<fs::path>& dirs, const fs::path& out, bool pdf) {
  if (!out.empty()) check_out_dir(out, "--out");
  std::vector<render::RunData> runs;
  for (const auto& dir : dirs) {
    if (!fs::exists(dir / "summary.json")) {
      throw InputError("DIR", dir.string(), "a run folder with a summary.json");
    }
    try {
      runs.push_back(render::load_run(dir));
    } catch (const std::runtime_error& e) {
      throw InputError("DIR", dir.string(), std::string("a readable run folder: ") + e.what());
    }
  }
  for (const auto& r : runs) {
    const auto res = render::write_report(r);
    std::printf("wrote %s (%zu figures, %.2f s)\n", (r.dir / "report.html").string().c_str(),
                res.figures.size(), res.seconds);
    if (fs::exists(r.dir / "vtk" / "stones.pvd")) render::write_paraview_script(r.dir);
    if (pdf) std::printf("wrote %s\n", render::write_report_pdf(r.dir).string().c_str());
  }
  if (runs.size() >= 2) {
    const fs::path folder = out.empty() ? dirs.front() : out;
    make_out_dir(folder, "--out");
    const auto res = render::write_comparison(runs, folder);
    std::printf("wrote %s (%.2f s)\n", (folder / "comparison.html").string().c_str(), res.seconds);
  }
  return 0;
}

}  // namespace riprap::app
