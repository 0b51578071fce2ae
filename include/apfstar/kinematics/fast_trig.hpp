// Sine and cosine of several angles at once, for forward kinematics' hot loop.
// Cody-Waite reduction by pi/2 and fdlibm's minimax kernels: within 2 ulp of std::sin/std::cos
// for |x| <= 1e5 (tested); larger arguments fall back to the standard library.
// Branch-free in the quadrant: joint angles are random to a branch predictor, and a mispredicted
// switch per joint cost more than the polynomials. The array form vectorizes.
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace apfstar {
namespace detail {

/// sin and cos of x, |x| <= 1e5 (no range check).
inline void sincos_reduced(double x, double& s, double& c) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;  // first 33 bits of pi/2
  constexpr double kPio2Lo = 6.07710050650619224932e-11;  // pi/2 - kPio2Hi
  // Round to nearest by the 1.5 * 2^52 trick (exact for |x * 2/pi| < 2^51): no libm call.
  constexpr double kRound = 6755399441055744.0;
  const double t = x * kTwoOverPi + kRound;  // k sits in t's low mantissa bits
  const double k = t - kRound;
  const double r = (x - k * kPio2Hi) - k * kPio2Lo;
  const double z = r * r;
  // fdlibm __kernel_sin / __kernel_cos coefficients on [-pi/4, pi/4], the polynomials in z
  // evaluated by Estrin's scheme (pairs, then z^2 and z^4): three dependent multiply-adds
  // instead of Horner's six, at the head of forward kinematics' critical path. The polynomials
  // are small corrections (|z sp| <= 0.11), so the order of their rounding stays far below the
  // result's last bit (FastTrig.WithinTwoUlpOfTheStandardLibrary holds as it did for Horner's).
  const double z2 = z * z, z4 = z2 * z2;
  const double sp = ((-1.66666666666666324348e-01 + z * 8.33333333332248946124e-03) +
                     z2 * (-1.98412698298579493134e-04 + z * 2.75573137070700676789e-06)) +
                    z4 * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10);
  const double sr = r + (r * z) * sp;
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  const double cp = ((4.16666666666666019037e-02 + z * -1.38888888888741095749e-03) +
                     z2 * (2.48015872894767294178e-05 + z * -2.75573143513906633035e-07)) +
                    z4 * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11);
  const double cpoly = z2 * cp;
  const double cr = w + (((1.0 - w) - hz) + cpoly);
  // Quadrant q = k mod 4: odd q swaps sin and cos; q in {2, 3} negates sin, q in {1, 2} cos.
  const std::uint64_t q = std::bit_cast<std::uint64_t>(t);  // k mod 4 in the two lowest bits
  const std::uint64_t swap = 0 - (q & 1);
  const std::uint64_t sb = std::bit_cast<std::uint64_t>(sr), cb = std::bit_cast<std::uint64_t>(cr);
  const std::uint64_t s_sign = (q & 2) << 62, c_sign = ((q + 1) & 2) << 62;
  s = std::bit_cast<double>(((sb & ~swap) | (cb & swap)) ^ s_sign);
  c = std::bit_cast<double>(((cb & ~swap) | (sb & swap)) ^ c_sign);
}

}  // namespace detail

inline void sincos_fast(double x, double& s, double& c) {
  if (!(std::fabs(x) <= 1e5)) {  // also NaN and infinity
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  detail::sincos_reduced(x, s, c);
}

/// s[i], c[i] = sin, cos of x[i] for i < n; the same values as sincos_fast, several at a time.
inline void sincos_fast(const double* x, double* s, double* c, std::size_t n) {
  bool in_range = true;
  for (std::size_t i = 0; i < n; ++i) in_range &= std::fabs(x[i]) <= 1e5;
  if (!in_range) {
    for (std::size_t i = 0; i < n; ++i) sincos_fast(x[i], s[i], c[i]);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) detail::sincos_reduced(x[i], s[i], c[i]);
}

}  // namespace apfstar
