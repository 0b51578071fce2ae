// Golden-section search, the tests' independent minimiser of a function along a segment.
#pragma once

#include <cmath>

namespace apfstar::test {

/// The smallest value f takes at the points a golden-section search on [lo, hi] evaluates
/// (`iterations` steps, both ends included), and in *argmin its argument. Exact for a unimodal
/// f up to the final bracket, about 0.618^iterations of the interval.
template <class F>
double golden_section_min(const F& f, double lo, double hi, int iterations, double* argmin = nullptr) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double best = f(lo);
  double best_x = lo;
  const auto note = [&](double x, double v) {
    if (v < best) {
      best = v;
      best_x = x;
    }
  };
  note(hi, f(hi));
  double x1 = hi - g * (hi - lo);
  double x2 = lo + g * (hi - lo);
  double f1 = f(x1);
  double f2 = f(x2);
  note(x1, f1);
  note(x2, f2);
  for (int it = 0; it < iterations; ++it) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(x1);
      note(x1, f1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(x2);
      note(x2, f2);
    }
  }
  if (argmin != nullptr) *argmin = best_x;
  return best;
}

}  // namespace apfstar::test
