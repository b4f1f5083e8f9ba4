#pragma once
// Running statistics for per-class aggregates (Welford's algorithm, numerically stable).
#include <cstddef>

namespace riprap {

class Stats {
 public:
  void add(double x);
  std::size_t count() const { return n_; }
  double mean() const { return mean_; }
  /// Sample standard deviation (n - 1); 0 for fewer than two values.
  double stddev() const;
  double min() const { return min_; }
  double max() const { return max_; }

 private:
  std::size_t n_ = 0;
  double mean_ = 0.0, m2_ = 0.0, min_ = 0.0, max_ = 0.0;
};

}  // namespace riprap
