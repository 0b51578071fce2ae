// The planners' shared budget: an iteration count (APF steps plus A* expansions) and a wall
// clock. The clock is read at most every `kClockEvery` iterations so that cheap iterations rarely
// touch it, and at every iteration while iterations are slow (an A* expansion in a tight cage, a
// sanitizer build): the time budget is overrun by about one iteration at most, never by 32.
// The clock is steady_clock unless the caller passes another: tests drive a fake one and say
// exactly at which iteration the budget trips, whatever the machine's load.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <utility>

namespace apfstar {

/// A clock for PlanBudget: seconds from any fixed origin, never decreasing.
using BudgetClock = std::function<double()>;

/// steady_clock in seconds: the planners' clock.
inline double steady_clock_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class PlanBudget {
 public:
  /// The clock is read at most once per this many iterations (and on the first).
  static constexpr std::int64_t kClockEvery = 32;
  /// The stride between clock reads doubles (up to kClockEvery) while that many iterations take
  /// less than this, and falls back to 1 when they take more.
  static constexpr double kClockStrideS = 1e-3;

  /// Starts the time budget now, on `clock`.
  PlanBudget(std::int64_t max_iterations, double time_limit_s, BudgetClock clock = steady_clock_s)
      : max_iterations_(max_iterations), time_limit_s_(time_limit_s), clock_(std::move(clock)), start_s_(clock_()) {}

  /// Counts one iteration. False (and nothing counted) when the iteration or time budget is
  /// spent; then iterations_spent() or time_spent() says which.
  bool spend() {
    if (out_of_time_ || iterations_ >= max_iterations_) return false;
    if (iterations_ >= next_clock_) {
      const double now_s = elapsed_s();
      if (now_s > time_limit_s_) {
        out_of_time_ = true;
        return false;
      }
      stride_ = now_s - last_clock_s_ < kClockStrideS ? std::min(2 * stride_, kClockEvery) : 1;
      last_clock_s_ = now_s;
      next_clock_ = iterations_ + stride_;
    }
    ++iterations_;
    return true;
  }

  /// Reads the clock now, for work between iterations (choosing an escape target): true, and
  /// time_spent() from then on, once the time budget is spent.
  bool out_of_time() {
    if (!out_of_time_ && elapsed_s() > time_limit_s_) out_of_time_ = true;
    return out_of_time_;
  }

  [[nodiscard]] std::int64_t iterations() const { return iterations_; }
  [[nodiscard]] std::int64_t remaining() const { return max_iterations_ - iterations_; }
  [[nodiscard]] bool time_spent() const { return out_of_time_; }
  [[nodiscard]] bool exhausted() const { return out_of_time_ || iterations_ >= max_iterations_; }
  /// Reads the clock: the seconds since the budget started.
  [[nodiscard]] double elapsed_s() const { return clock_() - start_s_; }

 private:
  std::int64_t max_iterations_;
  double time_limit_s_;
  BudgetClock clock_;
  double start_s_;  ///< clock_() when the budget started
  std::int64_t iterations_ = 0;
  std::int64_t next_clock_ = 0;  ///< the iteration count at which the clock is read next
  std::int64_t stride_ = 1;
  double last_clock_s_ = 0.0;
  bool out_of_time_ = false;
};

}  // namespace apfstar
