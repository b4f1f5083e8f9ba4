#pragma once
// A two-way run's one-way companion (issue 12): the same scene and stones with
// fluid.coupling = one_way, run to its end, for the per-class landing shift of summary.json
// ("landing_shift"). It runs on its own thread beside the coupled run, from the coupled run's
// start: the coupled run's DEM is serial and the grid's thread team drops to one thread when a
// second one does not pay (fluid/thread_team.hpp), so on two cores the companion's cost overlaps
// the coupled run's instead of adding to it. The two simulations share nothing mutable, so the
// result is the same as one after the other, bit for bit.
#include <atomic>
#include <exception>
#include <memory>
#include <string>
#include <thread>

#include "coupling/simulation.hpp"
#include "io/summary.hpp"

namespace riprap::app {

class OneWayCompanion {
 public:
  /// Starts running `sim` to its end on a thread of its own.
  explicit OneWayCompanion(std::unique_ptr<coupling::Simulation> sim);
  /// A companion still running (the coupled run failed) stops at its next frame; waits for it.
  ~OneWayCompanion();
  OneWayCompanion(const OneWayCompanion&) = delete;
  OneWayCompanion& operator=(const OneWayCompanion&) = delete;
  /// Waits for its end and returns it; rethrows what stopped it.
  const coupling::Simulation& finish();
  /// Its wall seconds (from its start to its end, overlapping the coupled run's).
  double wall_seconds() const { return wall_; }

 private:
  std::unique_ptr<coupling::Simulation> sim_;
  std::atomic<bool> stop_{false};
  std::exception_ptr error_;
  double wall_ = 0.0;
  std::thread thread_;  // last: started once the members above exist
};

/// Per class, the shift of the mean landing point and of the mean settling time, two-way minus
/// one-way (summary.json "landing_shift"); `sentence` gets the range for the fidelity line.
io::OrderedJson landing_shift(const coupling::RunView& two, const coupling::RunView& one,
                              std::string& sentence);

}  // namespace riprap::app
