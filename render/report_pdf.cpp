#include "render/report_pdf.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace riprap::render {

namespace fs = std::filesystem;

namespace {

std::string find_chromium() {
  if (const char* env = std::getenv("RIPRAP_CHROMIUM"); env && *env) return env;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string d; std::getline(dirs, d, ':');) {
    for (const char* name : {"chromium", "chromium-browser"}) {
      const fs::path p = fs::path(d.empty() ? "." : d) / name;
      if (::access(p.c_str(), X_OK) == 0) return p.string();
    }
  }
  throw std::runtime_error(
      "report --pdf needs headless Chromium: install the Debian package chromium "
      "(scripts/setup does), or set RIPRAP_CHROMIUM to the browser");
}

std::string tail_of(const fs::path& log) {
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  return t.size() > 800 ? t.substr(t.size() - 800) : t;
}

}  // namespace

fs::path write_report_pdf(const fs::path& dir) {
  const fs::path html = fs::absolute(dir / "report.html");
  if (!fs::exists(html)) throw std::runtime_error("no " + html.string() + " to print");
  const fs::path pdf = fs::absolute(dir / "report.pdf");
  const fs::path tmp = fs::absolute(dir / "report.pdf.tmp");
  // A profile of its own: a browser the user has open, or another print, is left alone.
  std::string profile_t = (fs::temp_directory_path() / "riprap-chromium-XXXXXX").string();
  if (!::mkdtemp(profile_t.data())) throw std::runtime_error("cannot create a temporary folder");
  const fs::path profile = profile_t;
  const fs::path log = profile / "chromium.log";
  const std::string chromium = find_chromium();
  std::vector<std::string> args = {chromium,
                                   "--headless",
                                   "--no-sandbox",
                                   "--disable-gpu",
                                   "--no-first-run",
                                   "--user-data-dir=" + profile.string(),
                                   "--no-pdf-header-footer",
                                   "--virtual-time-budget=10000",
                                   "--print-to-pdf=" + tmp.string(),
                                   "file://" + html.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&io, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT, 0644);
  posix_spawn_file_actions_adddup2(&io, STDOUT_FILENO, STDERR_FILENO);
  fs::remove(tmp);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, chromium.c_str(), &io, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&io);
  int status = 0;
  if (err == 0) ::waitpid(pid, &status, 0);
  const std::string said = tail_of(log);
  std::error_code ec;
  fs::remove_all(profile, ec);
  const bool ok = err == 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(tmp) &&
                  fs::file_size(tmp) > 0;
  if (!ok) {
    fs::remove(tmp, ec);
    throw std::runtime_error("Chromium (" + chromium + ") did not print " + html.string() +
                             (err != 0 ? ": cannot start it" : ": " + said));
  }
  fs::rename(tmp, pdf);
  return pdf;
}

}  // namespace riprap::render
