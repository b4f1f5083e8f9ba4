#pragma once
// Scoped wall-clock timer that adds its lifetime to a named accumulator (Chrono style, no macros).
#include <chrono>

namespace riprap {

class ScopedTimer {
 public:
  explicit ScopedTimer(double& accumulator_s)
      : acc_(accumulator_s), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() {
    acc_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& acc_;
  std::chrono::steady_clock::time_point start_;
};

inline double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace riprap
