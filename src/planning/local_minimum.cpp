#include "apfstar/planning/local_minimum.hpp"

#include <algorithm>

namespace apfstar {

LocalMinimumDetector::LocalMinimumDetector(const LocalMinimumRule& rule, double step_rad) : rule_(rule) {
  rule_.window = std::clamp(rule_.window, 2, LocalMinimumRule::kMaxWindow);
  min_displacement_rad_ = rule_.progress * rule_.window * step_rad;
}

bool LocalMinimumDetector::push(const Joints& q, double potential) {
  const int size = rule_.window + 1;  // ring of the last W + 1 entries
  const int slot = count_ % size;
  walked_rad_[slot] = count_ == 0 ? 0.0 : walked_rad_[(count_ - 1) % size] + (q - q_[(count_ - 1) % size]).norm();
  q_[slot] = q;
  u_[slot] = potential;
  ++count_;
  if (count_ < size) return false;
  const int oldest = count_ % size;  // the entry W steps before this one
  const double min_displacement_rad =
      rule_.relative_to_path ? rule_.progress * (walked_rad_[slot] - walked_rad_[oldest]) : min_displacement_rad_;
  oscillating_ = (q - q_[oldest]).norm() < min_displacement_rad;
  const bool stalled = potential > u_[oldest] - rule_.decrease * std::abs(u_[oldest]);
  return oscillating_ || stalled;
}

}  // namespace apfstar
