// riprap command line: argument parsing and exit codes only (no physics here).
//   0 ok, 2 bad input (the message names the key, the value and what is allowed), 1 internal
//   failure.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "app/montecarlo.hpp"
#include "app/plan.hpp"
#include "common/archive.hpp"
#include "common/error.hpp"

int main(int argc, char** argv) {
  CLI::App cli{"riprap: predicts where dumped rock lands under water (CFD-DEM)"};
  cli.set_version_flag("--version", std::string("riprap ") + RIPRAP_VERSION);
  cli.require_subcommand(1);

  riprap::app::RunOptions run;
  auto* run_cmd =
      cli.add_subcommand("run", "Run a scene: writes summary.json and report.html to DIR");
  run_cmd->add_option("scene", run.scene, "Scene file (JSON, // comments allowed)")
      ->required()
      ->check(CLI::ExistingFile);
  run_cmd->add_option("--out,-o", run.out, "Output folder (created)")->required();
  run_cmd->add_option("--set", run.overrides, "Override one key: key.path=value (repeatable)");
  run_cmd->add_flag("--quiet,-q", run.quiet, "No progress and no result table");
  run_cmd->add_option("--checkpoint-every", run.checkpoint_every,
                      "Write a checkpoint to DIR/checkpoint at this wall-clock interval "
                      "(5s, 2min, 1h) or every N frames (20frames), for riprap resume DIR");

  riprap::app::ResumeOptions resume;
  auto* resume_cmd = cli.add_subcommand(
      "resume", "Continue an interrupted run of DIR from its last checkpoint to the end");
  resume_cmd->add_option("dir", resume.dir, "Output folder of the interrupted run")->required();
  resume_cmd->add_flag("--quiet,-q", resume.quiet, "No progress and no result table");
  resume_cmd->add_option("--checkpoint-every", resume.checkpoint_every,
                         "Checkpoint cadence from here on (default: that of the run)");

  std::string check_scene;
  std::vector<std::string> check_overrides;
  auto* check_cmd = cli.add_subcommand("check", "Validate a scene without running it");
  check_cmd->add_option("scene", check_scene, "Scene file")->required()->check(CLI::ExistingFile);
  check_cmd->add_option("--set", check_overrides, "Override one key: key.path=value (repeatable)");

  std::vector<std::filesystem::path> report_dirs;
  std::filesystem::path report_out;
  auto* report_cmd = cli.add_subcommand(
      "report",
      "Rebuild DIR/report.html from DIR/summary.json and DIR/results.h5, without re-running; "
      "with several DIRs (one scene at different currents) also a comparison.html");
  report_cmd->add_option("dir", report_dirs, "Output folder(s) of runs")
      ->required()
      ->check(CLI::ExistingDirectory);
  report_cmd->add_option("--out", report_out,
                         "Folder for comparison.html when several DIRs are given (default: the "
                         "first DIR)");

  bool report_pdf = false;
  report_cmd->add_flag("--pdf", report_pdf,
                       "Also print each DIR/report.html to DIR/report.pdf (A4, headless Chromium)");

  auto* schema_cmd = cli.add_subcommand(
      "schema", "Print the JSON Schema (draft 2020-12) of a scene file, for editors");
  std::string init_preset;
  auto* init_cmd = cli.add_subcommand(
      "init",
      "Print a commented starting scene that runs as written: riprap init --preset "
      "barge > scene.json");
  init_cmd->add_option("--preset", init_preset, "Throw preset")
      ->required()
      ->check(CLI::IsMember(riprap::app::init_presets()));

  riprap::app::PlanOptions plan;
  auto* plan_cmd = cli.add_subcommand(
      "plan",
      "Find where to release so that the load's resting mass centroid lands on a target; writes "
      "DIR/planned-scene.json (ready to run) and DIR/plan.json");
  plan_cmd->add_option("scene", plan.scene, "Scene file")->required()->check(CLI::ExistingFile);
  plan_cmd
      ->add_option("--target", plan.target, "X,Y [m], or \"design\" (the design area's centroid)")
      ->required();
  plan_cmd->add_option("--out,-o", plan.out, "Output folder (created)")->required();
  plan_cmd->add_option("--set", plan.overrides, "Override one key: key.path=value (repeatable)");
  plan_cmd->add_option("--tolerance", plan.tolerance,
                       "Accepted distance of the centroid from the target [m] (default 0.05)");
  plan_cmd
      ->add_option("--objective", plan.objective,
                   "centroid (default: the resting mass centroid on the target) or share (the "
                   "largest share of the mass resting inside the design area)")
      ->check(CLI::IsMember({"centroid", "share"}));
  plan_cmd
      ->add_option("--ensemble", plan.ensemble,
                   "With current.turbulence: members of the turbulent ensemble that confirms the "
                   "plan found on the mean flow (default 8, 0: none)")
      ->check(CLI::Range(0, 256));
  plan_cmd->add_flag("--quiet,-q", plan.quiet, "No progress");

  // Many runs of one scene (app/ensemble.hpp): Monte Carlo and sweeps, here or through Slurm.
  riprap::app::MonteCarloOptions mc;
  auto* mc_cmd = cli.add_subcommand(
      "montecarlo",
      "Run the scene's Monte Carlo ensemble (perturbations from its \"uncertainty\" section) in "
      "parallel: DIR/members/NNNN plus montecarlo.json/.html and landing_probability.csv");
  riprap::app::SweepOptions sweep;
  auto* sweep_cmd = cli.add_subcommand(
      "sweep",
      "Run the Cartesian product of --vary key=v1,v2,... in parallel: DIR/runs/NNNN "
      "plus sweep.json/.html (settling time and drift against the first key)");
  for (auto [cmd, e] : {std::pair{mc_cmd, &mc.ensemble}, std::pair{sweep_cmd, &sweep.ensemble}}) {
    cmd->add_option("scene", e->scene, "Scene file")->required()->check(CLI::ExistingFile);
    cmd->add_option("--out,-o", e->out, "Output folder (created)")->required();
    cmd->add_option("--set", e->overrides, "Override one key for every run (repeatable)");
    cmd->add_option("--jobs,-j", e->jobs, "Runs at a time (default: the hardware threads)");
    cmd->add_option("--emit", e->emit, "slurm: write a job-array script and its gather step")
        ->check(CLI::IsMember({"slurm"}));
    cmd->add_flag("--gather", e->gather, "Only build the aggregate from finished run folders");
    cmd->add_flag("--quiet,-q", e->quiet, "No progress");
  }
  mc_cmd->add_option("--members,-n", mc.members, "Members (default: uncertainty.members, 16)");
  mc_cmd->add_option("--cell", mc.cell,
                     "Landing-map cell [m] (default: design.map_cell_size, "
                     "else twice the median diameter)");
  sweep_cmd->add_option("--vary", sweep.vary, "key.path=v1,v2,... (repeatable; product)")
      ->required();

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (*run_cmd) return riprap::app::run_command(run);
    if (*resume_cmd) return riprap::app::resume_command(resume);
    if (*check_cmd) return riprap::app::check_command(check_scene, check_overrides);
    if (*report_cmd) return riprap::app::report_command(report_dirs, report_out, report_pdf);
    if (*plan_cmd) return riprap::app::plan_command(plan);
    if (*schema_cmd) return riprap::app::schema_command();
    if (*init_cmd) return riprap::app::init_command(init_preset);
    if (*mc_cmd) return riprap::app::montecarlo_command(mc);
    if (*sweep_cmd) return riprap::app::sweep_command(sweep);
  } catch (const riprap::InputError& e) {
    std::fprintf(stderr, "riprap: error: %s\n", e.what());
    return 2;
  } catch (const riprap::CheckpointError& e) {
    std::fprintf(stderr, "riprap: error: cannot resume: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "riprap: internal failure: %s\n", e.what());
    return 1;
  }
  return 1;
}
