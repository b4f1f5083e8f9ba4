#pragma once
// The CLI's commands; main.cpp only parses arguments and maps exceptions to exit codes.
#include <filesystem>
#include <string>
#include <vector>

namespace riprap::app {

struct RunOptions {
  std::filesystem::path scene, out;
  std::vector<std::string> overrides;
  bool quiet = false;
  std::string checkpoint_every;  ///< empty: no checkpoints (io::parse_checkpoint_every)
};

struct ResumeOptions {
  std::filesystem::path dir;
  bool quiet = false;
  std::string checkpoint_every;  ///< empty: the cadence of the interrupted run
};

/// Validates, runs, writes summary.json (and report.html). Returns the exit code.
int run_command(const RunOptions& o);
/// Continues an interrupted run of DIR from its newest usable checkpoint to the end; the files
/// are those an uninterrupted run writes. Returns the exit code.
int resume_command(const ResumeOptions& o);
/// Validates only; prints what would run.
int check_command(const std::filesystem::path& scene, const std::vector<std::string>& overrides);
/// Rebuilds DIR/report.html (and its figures) from DIR/summary.json and DIR/results.h5 for
/// every DIR; with several, also writes comparison.html into `out` (default: the first DIR).
/// With pdf, also prints each DIR/report.html to DIR/report.pdf (headless Chromium).
int report_command(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out,
                   bool pdf = false);
/// Prints the JSON Schema of a scene (draft 2020-12), learnt from the validator.
int schema_command();
/// Prints the commented starting scene of a throw preset.
int init_command(const std::string& preset);
/// The presets init knows.
std::vector<std::string> init_presets();

}  // namespace riprap::app
