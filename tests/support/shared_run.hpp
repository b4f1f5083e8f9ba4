#pragma once
// One run of the binary under test shared by every test that asks for the same run. ctest runs
// each test in its own process, several at once; a full sample run costs seconds to tens of
// seconds, and tests that only read its files need not each pay for it. The first test to ask
// runs it under an exclusive lock on DIR.lock; the others wait for the lock and reuse the folder.
// A marker file DIR.done records the command, the modification times of the binary and the scene
// and the exit code: a different command, a rebuilt binary or an edited scene runs it again. Tests
// that change files of the run copy it first (copy_run). Header-only, like shell.hpp.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "shell.hpp"

namespace riprap::test {

struct SharedRun {
  std::filesystem::path dir;  ///< the run's output folder (read only for the caller)
  CommandResult result;       ///< of the run that made it (its output when it ran here)
};

/// `riprap run SCENE --out DIR -q ARGS` once per build, with DISPLAY unset (figures render off
/// screen, as a server's run would): DIR = root / name.
inline SharedRun shared_run(const std::filesystem::path& root, const std::string& name,
                            const std::string& scene, const std::string& args = "") {
  namespace fs = std::filesystem;
  fs::create_directories(root);
  SharedRun s;
  s.dir = root / name;
  const fs::path lock = root / (name + ".lock"), done = root / (name + ".done");
  const int fd = ::open(lock.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  if (fd < 0 || ::flock(fd, LOCK_EX) != 0) {
    throw std::runtime_error("shared_run: cannot lock " + lock.string() + ": " +
                             std::strerror(errno));
  }
  const std::string command = "env -u DISPLAY " + std::string(RIPRAP_BINARY) + " run " + scene +
                              " --out " + s.dir.string() + " -q " + args;
  const std::string stamp =
      command + "\n" +
      std::to_string(fs::last_write_time(RIPRAP_BINARY).time_since_epoch().count()) + " " +
      std::to_string(fs::last_write_time(scene).time_since_epoch().count()) + "\n";
  const std::string marker = slurp(done);
  if (marker.rfind(stamp, 0) == 0) {
    s.result.code = std::stoi(marker.substr(stamp.size()));
    s.result.output = "(shared run reused: " + s.dir.string() + ")";
  } else {
    fs::remove(done);
    fs::remove_all(s.dir);
    s.result = run_command(command);
    std::ofstream(done) << stamp << s.result.code << "\n";
  }
  ::close(fd);  // releases the lock
  return s;
}

/// A private copy of a shared run's folder for a test that changes files in it.
inline std::filesystem::path copy_run(const SharedRun& s, const std::filesystem::path& to) {
  namespace fs = std::filesystem;
  fs::remove_all(to);
  fs::copy(s.dir, to, fs::copy_options::recursive);
  return to;
}

}  // namespace riprap::test
