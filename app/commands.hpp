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
};

/// Validates, runs, writes summary.json (and report.html). Returns the exit code.
int run_command(const RunOptions& o);
/// Validates only; prints what would run.
int check_command(const std::filesystem::path& scene, const std::vector<std::string>& overrides);
/// Rebuilds DIR/report.html from DIR/summary.json.
int report_command(const std::filesystem::path& dir);

}  // namespace riprap::app
