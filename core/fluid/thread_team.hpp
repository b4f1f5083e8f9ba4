#pragma once
// How many threads the grid solver's loops use, chosen per fluid step from the wall time of the
// steps before it. Internal to riprap_fluid (FluidSolver::step).
//
// Why: the loops are fork-join regions of a few tens of microseconds (a few hundred per step on
// the 39,930-cell paper grid). A region ends when its slowest thread does, so when another
// process holds a core the team waits for a descheduled thread at every region: on this 2-core
// machine 185 two-way fluid steps took 168 s on two threads instead of 4.1 s on one. One
// thread never waits for another; a spin or passive wait policy (OMP_WAIT_POLICY, read by
// libgomp when it loads, so not settable from main) changes only who burns the wait.
//
// The rule: start on one thread; after a few steps try the full team for a probe; keep it
// while its steps are at least kGain times faster than one thread's, otherwise go back to one
// thread and try again after twice as many steps (up to kMaxInterval). A team step has a
// deadline of kCut times a one-thread step: past it the rest of the step runs on one thread
// (parallel.hpp, ScopedTeam) and counts as a failed probe, so a probe on a loaded machine costs
// about two one-thread steps, not the 1-10 s a stalled team step took. The choice never changes
// a result (parallel.hpp: the arithmetic of a loop depends on its size only).
namespace riprap::fluid {

class ThreadTeam {
 public:
  static constexpr int kFirstProbe = 4;     ///< one-thread steps before the first probe
  static constexpr int kMaxInterval = 256;  ///< most one-thread steps between probes
  static constexpr double kGain = 0.9;      ///< the team must take below this share of the time
  static constexpr double kCut = 2.0;       ///< team step deadline, in one-thread steps

  /// max_threads: the full team (omp_get_max_threads()).
  explicit ThreadTeam(int max_threads);

  /// n > 0: always n threads (capped at the full team); 0: chosen from the wall times.
  void fix(int n) { fixed_ = n; }
  /// Threads for the next step.
  int next() const;
  /// Wall seconds a step on next() threads may take before it goes on on one thread (infinite
  /// on one thread or with no one-thread time yet).
  double allowance() const;
  /// The wall seconds of the step just run with next() threads; cut: it hit its allowance.
  void record(double wall_s, bool cut = false);

  int max_threads() const { return max_; }
  int probes() const { return probes_; }          ///< probes of the full team so far
  int team_steps() const { return team_steps_; }  ///< steps run on the full team

 private:
  int max_ = 1, fixed_ = 0;
  bool on_team_ = false;          // the next step runs on the full team
  int warmup_ = 0, probing_ = 0;  // steps of the current probe left: not timed, timed
  int until_probe_ = kFirstProbe, interval_ = kFirstProbe;
  double one_s_ = -1.0, team_s_ = -1.0;  // smoothed wall seconds per step (< 0: none yet)
  int probes_ = 0, team_steps_ = 0;
};

}  // namespace riprap::fluid
