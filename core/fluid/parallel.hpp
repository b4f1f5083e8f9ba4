#pragma once
// Row loops over an index box that enter OpenMP only when it pays. Internal to riprap_fluid.
//
// An `#pragma omp parallel for ... if (false)` still calls into libgomp, and on this
// paravirtualised machine each region costs a futex system call (several microseconds) even on
// one thread: with a few hundred regions per step (the coarse multigrid levels, the CG vector
// updates) that was 10 % of a step on the 0.5 m benchmark grid. These helpers run a plain loop
// unless the loop is large (kParallelMinNodes) and the team has more than one thread.
//
// The thread count never changes a result: what a loop computes depends on its size only.
// Above kParallelMinNodes Gauss-Seidel is red-black (stencil.cpp) and a sum adds one partial sum
// per plane in plane order, on one thread or on several; below it both are the plain serial
// loops. The team size is chosen per fluid step (thread_team.hpp) and set with ScopedTeam.
#include <cstddef>
#include <limits>
#include <vector>

#include <omp.h>

#include "common/timer.hpp"
#include "fluid/grid.hpp"

namespace riprap::fluid {

namespace detail {
/// Team size of the fluid loops started on this thread; 0 = omp_get_max_threads().
inline thread_local int team = 0;
/// Wall-clock time (wall_seconds()) after which the loops of this thread run on one thread.
inline thread_local double deadline = std::numeric_limits<double>::infinity();
/// Set when a loop found the deadline passed.
inline thread_local bool cut = false;
}  // namespace detail

/// Threads a large fluid loop started on this thread uses.
inline int team_size() {
  return detail::team > 0 ? detail::team : omp_get_max_threads();
}

/// Sets the team size of the fluid loops on this thread for its lifetime (n > 0). Past
/// `deadline` (wall_seconds()) the loops go on on one thread: a team that waits for a
/// descheduled thread costs at most the time to the deadline and one region.
class ScopedTeam {
 public:
  explicit ScopedTeam(int n, double deadline = std::numeric_limits<double>::infinity())
      : team_(detail::team), deadline_(detail::deadline), cut_(detail::cut) {
    detail::team = n, detail::deadline = deadline, detail::cut = false;
  }
  ~ScopedTeam() { detail::team = team_, detail::deadline = deadline_, detail::cut = cut_; }
  ScopedTeam(const ScopedTeam&) = delete;
  ScopedTeam& operator=(const ScopedTeam&) = delete;
  /// True when a loop found the deadline passed and the rest ran on one thread.
  bool cut() const { return detail::cut; }

 private:
  int team_;
  double deadline_;
  bool cut_;
};

/// True when a loop over `nodes` nodes takes the large-loop arithmetic (red-black, plane sums).
inline bool large_loop(std::size_t nodes) {
  return nodes > kParallelMinNodes;
}

/// True when a loop over `nodes` nodes should run under OpenMP.
inline bool run_parallel(std::size_t nodes) {
  if (!large_loop(nodes) || team_size() <= 1) return false;
  if (detail::deadline < std::numeric_limits<double>::infinity() &&
      wall_seconds() > detail::deadline) {
    detail::team = 1, detail::cut = true;
    return false;
  }
  return true;
}

/// body(k, j) for k in [0, nk), j in [0, nj) (rows of a box), static schedule when parallel.
template <class Body>
void for_rows(int nk, int nj, std::size_t nodes, Body&& body) {
  if (run_parallel(nodes)) {
#pragma omp parallel for collapse(2) schedule(static) num_threads(team_size())
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < nj; ++j) body(k, j);
    return;
  }
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j) body(k, j);
}

/// body(k) for k in [0, nk) (planes; when rows of one plane must stay on one thread).
template <class Body>
void for_planes(int nk, std::size_t nodes, Body&& body) {
  if (run_parallel(nodes)) {
#pragma omp parallel for schedule(static) num_threads(team_size())
    for (int k = 0; k < nk; ++k) body(k);
    return;
  }
  for (int k = 0; k < nk; ++k) body(k);
}

/// Sums over rows: body(k, j, s0, s1) adds to the two accumulators; returns them in s0, s1.
/// Small loops: one running sum over all rows. Large loops: one running sum per plane k (its
/// rows in order), then the planes' sums in order; the same bits on any number of threads.
template <class Body>
void sum_rows(int nk, int nj, std::size_t nodes, double& s0, double& s1, Body&& body) {
  double a = 0.0, b = 0.0;
  if (!large_loop(nodes)) {
    for (int k = 0; k < nk; ++k)
      for (int j = 0; j < nj; ++j) body(k, j, a, b);
    s0 = a, s1 = b;
    return;
  }
  thread_local std::vector<double> scratch;
  scratch.assign(2 * std::size_t(nk), 0.0);
  double* part = scratch.data();  // not the thread_local itself: workers would see their own
  for_planes(nk, nodes, [&](int k) {
    double pa = 0.0, pb = 0.0;
    for (int j = 0; j < nj; ++j) body(k, j, pa, pb);
    part[2 * k] = pa, part[2 * k + 1] = pb;
  });
  for (int k = 0; k < nk; ++k) a += part[2 * k], b += part[2 * k + 1];
  s0 = a, s1 = b;
}

/// One accumulator: body(k, j, s).
template <class Body>
double sum_rows(int nk, int nj, std::size_t nodes, Body&& body) {
  double s0 = 0.0, s1 = 0.0;
  sum_rows(nk, nj, nodes, s0, s1, [&](int k, int j, double& a, double&) { body(k, j, a); });
  return s0;
}

}  // namespace riprap::fluid
