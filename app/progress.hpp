#pragma once
// Progress of a run on stderr: a bar redrawn in place on a terminal (simulated time, stones
// landed, wall time, ETA), plain lines at most every few seconds otherwise (logs, CI).
#include "coupling/simulation.hpp"

namespace riprap::app {

class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool quiet);
  void update(const coupling::Progress& p, bool final = false);

 private:
  bool tty_, quiet_;
  double start_, last_print_ = -1e30;
};

}  // namespace riprap::app
