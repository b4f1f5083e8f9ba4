#pragma once
// Running the riprap binary under test (or any command line) from a test, and reading a file
// whole. Header-only; riprap_add_test puts this folder on every test's include path and defines
// RIPRAP_BINARY.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace riprap::test {

struct CommandResult {
  int code = -1;       ///< exit status; -1 when the command did not exit normally
  std::string output;  ///< stdout and stderr, interleaved
};

/// Runs `command` through /bin/sh with stderr folded into stdout.
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), static_cast<int>(buf.size()), p)) r.output += buf.data();
  const int status = p ? pclose(p) : -1;
  r.code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  return r;
}

/// `riprap ARGS`: the binary under test with the given arguments.
inline CommandResult sh(const std::string& args) {
  return run_command(std::string(RIPRAP_BINARY) + " " + args);
}

/// The bytes of a file ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace riprap::test
