#include "fluid/thread_team.hpp"

#include <algorithm>
#include <limits>

namespace riprap::fluid {
namespace {
// Smoothed wall time: half the last step, half the history (steps change slowly in a run,
// a descheduled thread shows at once).
double smooth(double old_s, double new_s) {
  return old_s < 0.0 ? new_s : 0.5 * (old_s + new_s);
}
}  // namespace

ThreadTeam::ThreadTeam(int max_threads) : max_(std::max(1, max_threads)) {}

int ThreadTeam::next() const {
  if (fixed_ > 0) return std::min(fixed_, max_);
  return on_team_ ? max_ : 1;
}

double ThreadTeam::allowance() const {
  if (next() <= 1 || one_s_ <= 0.0) return std::numeric_limits<double>::infinity();
  return kCut * one_s_;
}

void ThreadTeam::record(double wall_s, bool cut) {
  if (fixed_ > 0 || max_ == 1) return;
  if (!on_team_) {
    one_s_ = smooth(one_s_, wall_s);
    if (--until_probe_ <= 0) {
      on_team_ = true;
      // the first probe also starts libgomp's threads: that step is not timed
      warmup_ = probes_ == 0 ? 1 : 0;
      probing_ = 1;
      team_s_ = -1.0;
      ++probes_;
    }
    return;
  }
  ++team_steps_;
  if (warmup_ > 0 && !cut) {
    --warmup_;
    return;
  }
  team_s_ = smooth(team_s_, wall_s);
  if (probing_ > 0) --probing_;
  if (!cut && team_s_ < kGain * one_s_) {
    if (probing_ == 0) interval_ = kFirstProbe;  // a good probe resets the back-off
    return;
  }
  // the team is not faster (loaded machine, or a grid too small to gain): back to one thread
  on_team_ = false;
  interval_ = std::min(2 * interval_, kMaxInterval);
  until_probe_ = interval_;
}

}  // namespace riprap::fluid
