// The local-minimum rule of the potential-field planners (Fig. 5's "local minimum?" box).
//
// A fixed-step descent (q += lambda d, |d| = 1) never lands on a minimum: at a minimum, and on
// the ridge where attraction and repulsion balance, it oscillates around the stationary point.
// Over a window of W steps the rule declares "stuck" when either
//   (a) the net joint displacement |q_k - q_{k-W}| is below progress * W * lambda (the steps
//       cancel: oscillation, or the steps were cut short by limits or contacts), or
//   (b) the potential fell by less than decrease * U_{k-W} over the window (the descent stopped
//       paying: it slides along a level set or climbs back).
// Free descent moves about W * lambda over a window and lowers U by about lambda |grad U| per
// step, so neither test fires on it; both fire within about W steps of entering an oscillation.
#pragma once

#include <array>

#include "apfstar/core/types.hpp"

namespace apfstar {

struct LocalMinimumRule {
  static constexpr int kMaxWindow = 64;
  int window = 10;         ///< W, in steps (2..kMaxWindow)
  double progress = 0.25;  ///< fraction of W * lambda
  double decrease = 1e-3;  ///< relative fall of the potential over the window
  /// true (the unnormalised step, whose length varies): test (a) compares the net displacement
  /// with `progress` times the joint path walked over the window instead of W * lambda.
  bool relative_to_path = false;
};

class LocalMinimumDetector {
 public:
  LocalMinimumDetector(const LocalMinimumRule& rule, double step_rad);

  /// Forget the history (after a jump: an A* escape, a straight-line finish).
  void reset() { count_ = 0; }
  /// Records the configuration after a step and its potential; true when the rule says stuck.
  bool push(const Joints& q, double potential);

  /// Which test fired at the last `true` of push().
  [[nodiscard]] bool oscillating() const { return oscillating_; }

 private:
  LocalMinimumRule rule_;
  double min_displacement_rad_;
  std::array<Joints, LocalMinimumRule::kMaxWindow + 1> q_{};
  std::array<double, LocalMinimumRule::kMaxWindow + 1> u_{};
  std::array<double, LocalMinimumRule::kMaxWindow + 1> walked_rad_{};  ///< joint path walked so far
  int count_ = 0;
  bool oscillating_ = false;
};

}  // namespace apfstar
