#pragma once
// Private: a wall-clock accumulator for the solvers' and contact's cost figures (explicit.md
// EX-14, quasi_static.md QS-10).
#include <chrono>

namespace seatfe::detail {

/// Accumulates wall time into `acc` while alive.
struct ScopedTimer {
  explicit ScopedTimer(double& a) : acc(a), t0(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() {
    acc += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;
  double& acc;
  std::chrono::steady_clock::time_point t0;
};

}  // namespace seatfe::detail
