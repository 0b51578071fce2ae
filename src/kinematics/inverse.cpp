// Closed-form IK for ortho-parallel arms with a spherical wrist (the position-only search:
// inverse_position.cpp; the messages for what cannot be reached: inverse_messages.cpp).
//
// Derivation (standard DH, theta_i = q_i + offset_i; s_k = sin(alpha_k) = +-1 for k = 1,3,4,5):
//  * Wrist centre. Row 6 is Rotz(theta6) Transz(d6) Transx(a6) Rotx(alpha6), so with
//    R' = R06 Rotx(-alpha6) (= R05 Rotz(theta6)) the flange origin is o5 + d6 z' + a6 x6, and
//    o4 = o5 (a4 = a5 = d5 = 0): c = p - d6 R' e_z - a6 R06 e_x.
//  * In frame 1 the wrist centre is (x1, y1, dz), dz = d2 + d3, with
//    x1 + i y1 = e^{i theta2} (a2 + L e^{i beta}),  L = |a3 - i s3 d4|, beta = theta3 + phi,
//    phi = arg(a3 - i s3 d4).  In the base: c = Rotz(theta1) (a1 + x1, -s1 dz, d1 + s1 y1).
//  * Joint 1: with B = -s1 dz, A = a1 + x1 = +-sqrt(cx^2 + cy^2 - B^2) (two shoulder branches),
//    e^{i theta1} = (cx + i cy)(A - i B) / (cx^2 + cy^2). No trigonometry is needed.
//  * Joints 2, 3: y1 = s1 (cz - d1), x1 = A - a1, D^2 = x1^2 + y1^2,
//    cos(beta) = (D^2 - a2^2 - L^2) / (2 a2 L), sin(beta) = +-sqrt(1 - cos^2) (two elbows),
//    e^{i theta2} = (x1 + i y1) conj(a2 + L e^{i beta}) / |.|, e^{i theta3} = e^{i beta} e^{-i phi}.
//  * Wrist: M = R03^T R' = Rotz(theta4) Rotx(alpha4) Rotz(theta5) Rotx(alpha5) Rotz(theta6), so
//    M13 = s5 sin5 cos4, M23 = s5 sin5 sin4, M33 = -s4 s5 cos5: sin5 = +-hypot(M13, M23) (two
//    wrists), theta4 from (M23, M13), and theta6 from N = (Rotz4 Rotx4 Rotz5 Rotx5)^T M = Rotz6
//    (so theta6 is consistent with the computed theta4, theta5 even near the singularity).
//    The flipped wrist is (theta4 + pi, -theta5, theta6 + pi).
#include "apfstar/kinematics/inverse.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace apfstar {

namespace {

// atan2 for solve(): 22 calls per pose made glibc's atan2 two thirds of its time. Branch-free
// in the angle (the branches of fdlibm-style reductions mispredict on random angles): fold into
// t = min(|x|,|y|) / max(|x|,|y|) in [0, 1], reduce about the nearest c = k/8 with
// atan(t) = atan(c) + atan((t - c) / (1 + c t)), |u| <= 1/16, and sum the odd Taylor series of
// atan(u) to u^13 (truncation < 1e-19 relative); atan(k/8), pi/2 and pi as hi + lo (computed
// with 200-bit mpmath). Within 3 ulp of std::atan2 (absolute error < 5e-17 rad), tested.
inline double fast_atan2(double y, double x) {
  static constexpr double kHi[9] = {0.0,
                                    0.12435499454676144,
                                    0.24497866312686414,
                                    0.35877067027057225,
                                    0.4636476090008061,
                                    0.5585993153435624,
                                    0.6435011087932844,
                                    0.7188299996216245,
                                    0.7853981633974483};
  static constexpr double kLo[9] = {0.0,
                                    -3.1253241424539383e-18,
                                    1.0698755618734451e-17,
                                    -2.4623815582638635e-17,
                                    2.2698777452961687e-17,
                                    -5.4556305485916264e-18,
                                    1.5834785051444286e-17,
                                    -2.1478388444456983e-17,
                                    3.061616997868383e-17};
  static constexpr double kSign[2] = {1.0, -1.0};
  static constexpr double kHalfPiHi[2] = {0.0, 1.5707963267948966};
  static constexpr double kHalfPiLo[2] = {0.0, 6.123233995736766e-17};
  static constexpr double kPiHi[2] = {0.0, 3.141592653589793};
  static constexpr double kPiLo[2] = {0.0, 1.2246467991473532e-16};
  if (std::isnan(x) || std::isnan(y)) return x + y;
  const double ax = std::fabs(x), ay = std::fabs(y);
  const double lo = std::min(ax, ay), hi = std::max(ax, ay);
  if (!(hi > 0.0)) return std::signbit(x) ? std::copysign(kPi, y) : std::copysign(0.0, y);
  if (std::isinf(hi)) return std::atan2(y, x);
  const double t = lo / hi;                       // [0, 1]
  const int k = static_cast<int>(t * 8.0 + 0.5);  // 0..8
  const double c = 0.125 * k;
  const double u = (t - c) / (1.0 + c * t);
  const double z = u * u, z2 = z * z, z4 = z2 * z2;
  const double p =
      ((-1.0 / 3.0 + z * (1.0 / 5.0)) + z2 * (-1.0 / 7.0 + z * (1.0 / 9.0))) + z4 * (-1.0 / 11.0 + z * (1.0 / 13.0));
  const double r = kHi[k] + (kLo[k] + (u + u * z * p));  // atan(lo / hi), [0, pi/4]
  const int swapped = ay > ax;
  const double w = kHalfPiHi[swapped] + (kHalfPiLo[swapped] + kSign[swapped] * r);  // [0, pi/2]
  const int negative_x = std::signbit(x);
  return std::copysign(kPiHi[negative_x] + (kPiLo[negative_x] + kSign[negative_x] * w), y);
}

}  // namespace

double ik_detail::atan2_fast(double y, double x) { return fast_atan2(y, x); }

namespace {

constexpr double kTwoPi = 2.0 * kPi;
constexpr double kStructureTol = 1e-12;

/// r <- r * Rotz(theta) * Rotx(alpha), given the cosines and sines (as in forward.cpp).
inline void turn(Mat3& r, double ct, double st, double ca, double sa) {
  const Vec3 x = r.col(0), y = r.col(1), z = r.col(2);
  const Vec3 xr = ct * x + st * y;
  const Vec3 yr = ct * y - st * x;
  r.col(0) = xr;
  r.col(1) = ca * yr + sa * z;
  r.col(2) = ca * z - sa * yr;
}

/// Into [-pi, pi]. Inputs are atan2 results (+ pi) minus a joint offset, so a few steps at most;
/// loops rather than nearbyint/floor, which are library calls on baseline x86-64.
inline double wrap_pi(double a) {
  while (a > kPi) a -= kTwoPi;
  while (a < -kPi) a += kTwoPi;
  return a;
}

bool is_right_angle(double alpha, double& sign) {
  if (std::fabs(std::cos(alpha)) > kStructureTol) return false;
  sign = std::sin(alpha) > 0 ? 1.0 : -1.0;
  return true;
}

}  // namespace

std::optional<ClosedFormIk> ClosedFormIk::create(const Robot& robot) {
  // The closed form reads DH numbers; a joint-origin chain (URDF) uses the numeric IK.
  if (robot.chain) return std::nullopt;
  const auto& j = robot.joints;
  ClosedFormIk ik;
  if (!is_right_angle(j[0].alpha_rad, ik.s_alpha1_)) return std::nullopt;
  if (std::fabs(std::sin(j[1].alpha_rad)) > kStructureTol || std::cos(j[1].alpha_rad) < 0) {
    return std::nullopt;
  }
  if (!is_right_angle(j[2].alpha_rad, ik.s_alpha3_)) return std::nullopt;
  if (!is_right_angle(j[3].alpha_rad, ik.s_alpha4_)) return std::nullopt;
  if (!is_right_angle(j[4].alpha_rad, ik.s_alpha5_)) return std::nullopt;
  if (std::fabs(j[3].a_m) > kStructureTol || std::fabs(j[4].a_m) > kStructureTol ||
      std::fabs(j[4].d_m) > kStructureTol) {
    return std::nullopt;
  }
  const double a3 = j[2].a_m, d4 = j[3].d_m;
  ik.forearm_ = std::hypot(a3, d4);
  ik.a2_ = j[1].a_m;
  if (std::fabs(ik.a2_) < 1e-9 || ik.forearm_ < 1e-9) return std::nullopt;
  for (int i = 0; i < kDof; ++i) {
    if (!std::isfinite(j[i].min_rad) || !std::isfinite(j[i].max_rad) || !std::isfinite(j[i].offset_rad) ||
        j[i].min_rad > j[i].max_rad) {
      return std::nullopt;
    }
    ik.lo_[i] = j[i].min_rad;
    ik.hi_[i] = j[i].max_rad;
    ik.offset_[i] = std::remainder(j[i].offset_rad, kTwoPi);  // so wrap_pi loops at most twice
    ik.k_first_[i] = static_cast<int>(std::ceil((j[i].min_rad - kLimitTolerance - kPi) / kTwoPi));
    ik.k_last_[i] = static_cast<int>(std::floor((j[i].max_rad + kLimitTolerance + kPi) / kTwoPi));
    if (ik.k_last_[i] - ik.k_first_[i] > 1000) return std::nullopt;  // absurd limits
  }
  ik.d1_ = j[0].d_m;
  ik.a1_ = j[0].a_m;
  ik.dz_ = j[1].d_m + j[2].d_m;
  ik.cos_phi_ = a3 / ik.forearm_;
  ik.sin_phi_ = -ik.s_alpha3_ * d4 / ik.forearm_;
  ik.d6_ = j[5].d_m;
  ik.a6_ = j[5].a_m;
  const double c6 = std::cos(j[5].alpha_rad), s6 = std::sin(j[5].alpha_rad);
  ik.cos_alpha6_ = std::fabs(c6) < 1e-15 ? 0.0 : c6;
  ik.sin_alpha6_ = std::fabs(s6) < 1e-15 ? 0.0 : s6;
  return ik;
}

void ClosedFormIk::solve(const Frame& flange_pose, IkSolutionSet& out) const { solve(flange_pose, out, 0.0, 0.0); }

void ClosedFormIk::emit(const double (&theta)[kDof], IkSolutionSet& out) const {
  constexpr int kMaxCopies = 8;
  double values[kDof][kMaxCopies];
  int n[kDof];
  for (int i = 0; i < kDof; ++i) {
    const double q = wrap_pi(theta[i] - offset_[i]);
    const double lo = lo_[i] - kLimitTolerance, hi = hi_[i] + kLimitTolerance;
    n[i] = 0;
    // q + 2 pi k over the k (precomputed) that can move a value of [-pi, pi] into the limits.
    for (int k = k_first_[i]; k <= k_last_[i]; ++k) {
      const double v = q + kTwoPi * k;
      if (v < lo || v > hi) continue;
      if (n[i] == kMaxCopies) {
        out.truncated = true;
        break;
      }
      values[i][n[i]++] = std::clamp(v, lo_[i], hi_[i]);
    }
    if (n[i] == 0) return;
  }
  int idx[kDof] = {0, 0, 0, 0, 0, 0};
  for (;;) {
    if (out.count == IkSolutionSet::kCapacity) {
      out.truncated = true;
      return;
    }
    Joints& q = out.solutions[out.count++];
    for (int i = 0; i < kDof; ++i) q[i] = values[i][idx[i]];
    int i = kDof - 1;
    while (i >= 0 && ++idx[i] == n[i]) idx[i--] = 0;
    if (i < 0) return;
  }
}

void ClosedFormIk::solve(const Frame& flange_pose, IkSolutionSet& out, double singular_q1, double singular_q4) const {
  out.count = 0;
  out.truncated = false;
  const Mat3& r06 = flange_pose.rotation;
  // R' = R06 Rotx(-alpha6): its z is z5, the axis of joint 6.
  Mat3 rp;
  rp.col(0) = r06.col(0);
  rp.col(1) = cos_alpha6_ * r06.col(1) - sin_alpha6_ * r06.col(2);
  rp.col(2) = sin_alpha6_ * r06.col(1) + cos_alpha6_ * r06.col(2);
  const Vec3 c = flange_pose.origin_m - d6_ * rp.col(2) - a6_ * r06.col(0);
  if (!c.allFinite() || !rp.allFinite()) return;

  // Joint 1.
  const double b = -s_alpha1_ * dz_;
  const double rho2 = c.x() * c.x() + c.y() * c.y();
  double r2 = rho2 - b * b;
  if (r2 < 0) {
    if (r2 < -1e-20) return;  // inside the cylinder |dz| around joint 1's axis
    r2 = 0;
  }
  double c1s[2], s1s[2], as[2];
  int shoulders = 0;
  if (rho2 < 1e-24) {
    // Shoulder singularity: the wrist centre on joint 1's axis; q1 by convention.
    const double t1 = singular_q1 + offset_[0];
    c1s[0] = std::cos(t1);
    s1s[0] = std::sin(t1);
    c1s[1] = -c1s[0];
    s1s[1] = -s1s[0];
    as[0] = as[1] = 0.0;
    shoulders = 2;
  } else {
    const double r = std::sqrt(r2);
    const double inv = 1.0 / rho2;
    for (const double a : {r, -r}) {
      c1s[shoulders] = (c.x() * a + c.y() * b) * inv;
      s1s[shoulders] = (c.y() * a - c.x() * b) * inv;
      as[shoulders] = a;
      ++shoulders;
      if (r == 0) break;
    }
  }

  const double y1 = s_alpha1_ * (c.z() - d1_);
  const double inv_2a2l = 1.0 / (2.0 * a2_ * forearm_);
  double theta[kDof];
  for (int sh = 0; sh < shoulders; ++sh) {
    const double c1 = c1s[sh], s1 = s1s[sh];
    theta[0] = fast_atan2(s1, c1);
    const double x1 = as[sh] - a1_;
    const double dd = x1 * x1 + y1 * y1;
    double cb = (dd - a2_ * a2_ - forearm_ * forearm_) * inv_2a2l;
    if (cb > 1.0 + 1e-10 || cb < -1.0 - 1e-10) continue;  // out of (or inside) the arm's reach
    cb = std::clamp(cb, -1.0, 1.0);
    const double sb_abs = std::sqrt(std::max(0.0, 1.0 - cb * cb));
    for (const double sb : {sb_abs, -sb_abs}) {
      // Joint 2: e^{i theta2} = (x1 + i y1) conj(w), w = a2 + L e^{i beta}.
      const double wr = a2_ + forearm_ * cb, wi = forearm_ * sb;
      double c2 = x1 * wr + y1 * wi, s2 = y1 * wr - x1 * wi;
      const double n2 = std::sqrt(c2 * c2 + s2 * s2);
      if (n2 < 1e-300) {
        c2 = 1.0;  // wrist centre on joint 2's axis (a2 = L only): theta2 = 0 by convention
        s2 = 0.0;
      } else {
        c2 /= n2;
        s2 /= n2;
      }
      const double c3 = cb * cos_phi_ + sb * sin_phi_;
      const double s3 = sb * cos_phi_ - cb * sin_phi_;
      theta[1] = fast_atan2(s2, c2);
      theta[2] = fast_atan2(s3, c3);
      const double c23 = c2 * c3 - s2 * s3, s23 = s2 * c3 + c2 * s3;
      Mat3 r03 = Mat3::Identity();
      turn(r03, c1, s1, 0.0, s_alpha1_);
      turn(r03, c23, s23, 0.0, s_alpha3_);
      const Mat3 m = r03.transpose() * rp;
      const double h = std::sqrt(m(0, 2) * m(0, 2) + m(1, 2) * m(1, 2));
      const double c5raw = -s_alpha4_ * s_alpha5_ * m(2, 2);
      double c4, s4, c5, s5;
      const bool singular = h < 1e-12;
      if (singular) {
        const double q4 = std::clamp(singular_q4, lo_[3], hi_[3]);
        theta[3] = q4 + offset_[3];
        c4 = std::cos(theta[3]);
        s4 = std::sin(theta[3]);
        c5 = c5raw >= 0 ? 1.0 : -1.0;
        s5 = 0.0;
        theta[4] = c5raw >= 0 ? 0.0 : kPi;
      } else {
        const double inv_h = 1.0 / h;
        c4 = s_alpha5_ * m(0, 2) * inv_h;
        s4 = s_alpha5_ * m(1, 2) * inv_h;
        const double inv5 = 1.0 / std::sqrt(h * h + c5raw * c5raw);
        c5 = c5raw * inv5;
        s5 = h * inv5;
        theta[3] = fast_atan2(s4, c4);
        theta[4] = fast_atan2(h, c5raw);
      }
      Mat3 r35 = Mat3::Identity();
      turn(r35, c4, s4, 0.0, s_alpha4_);
      turn(r35, c5, s5, 0.0, s_alpha5_);
      const double n00 = r35.col(0).dot(m.col(0)), n10 = r35.col(1).dot(m.col(0));
      theta[5] = fast_atan2(n10, n00);
      emit(theta, out);
      if (!singular) {
        theta[3] += kPi;
        theta[4] = -theta[4];
        theta[5] += kPi;
        emit(theta, out);
      }
      if (sb_abs == 0) break;
    }
  }
}

}  // namespace apfstar
