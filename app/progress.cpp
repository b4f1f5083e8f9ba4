#include "app/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "common/timer.hpp"

namespace riprap::app {

ProgressPrinter::ProgressPrinter(bool quiet)
    : tty_(isatty(STDERR_FILENO) != 0), quiet_(quiet), start_(wall_seconds()) {}

void ProgressPrinter::update(const coupling::Progress& p, bool final) {
  if (quiet_) return;
  const double now = wall_seconds(), wall = now - start_;
  if (!final && now - last_print_ < (tty_ ? 0.1 : 5.0)) return;
  last_print_ = now;
  const double frac = p.expected_end > 0.0 ? std::clamp(p.time / p.expected_end, 0.0, 1.0) : 0.0;
  const std::string eta = final        ? "done"
                          : frac > 0.0 ? fmt::format("ETA {:.0f} s", wall * (1.0 - frac) / frac)
                                       : "ETA ?";
  const std::string text = fmt::format("t = {:7.2f} s  landed {}/{}  exited {}  wall {:.1f} s  {}",
                                       p.time, p.landed, p.total, p.exited, wall, eta);
  if (tty_) {
    const int width = 24, filled = static_cast<int>(frac * width + 0.5);
    const std::string bar = std::string(static_cast<std::size_t>(filled), '#') +
                            std::string(static_cast<std::size_t>(width - filled), '.');
    std::fprintf(stderr, "\r[%s] %s\x1b[K%s", bar.c_str(), text.c_str(), final ? "\n" : "");
  } else {
    std::fprintf(stderr, "progress: %s\n", text.c_str());
  }
  std::fflush(stderr);
}

}  // namespace riprap::app
