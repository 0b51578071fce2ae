#include "apfstar/kinematics/forward.hpp"

#include <cmath>

#include "apfstar/kinematics/fast_trig.hpp"

namespace apfstar {

ForwardKinematics::ForwardKinematics(const Robot& robot) {
  if (robot.chain) {
    chain_ = true;
    tip_ = robot.chain->tip;
    for (int i = 0; i < kDof; ++i) {
      origin_[i] = robot.chain->joints[i].origin;
      axis_[i] = robot.chain->joints[i].axis.normalized();
      axis_point_[i] = Vec3::Zero();
      axis_dir_[i] = axis_[i];
    }
    // Frame 6 = child of joint 6 * tip, so joint 6's axis in frame 6 is the inverse tip's image.
    const Mat3 back = tip_.rotation.transpose();
    axis_point_[kDof - 1] = -(back * tip_.origin_m);
    axis_dir_[kDof - 1] = back * axis_[kDof - 1];
    return;
  }
  for (int i = 0; i < kDof; ++i) {
    const DhJoint& j = robot.joints[i];
    d_m[i] = j.d_m;
    a_m[i] = j.a_m;
    offset_rad[i] = j.offset_rad;
    // Snap exact multiples of 90 deg so that cos(-90 deg) is 0, not 6e-17.
    const double c = std::cos(j.alpha_rad), s = std::sin(j.alpha_rad);
    cos_alpha[i] = std::fabs(c) < 1e-15 ? 0.0 : c;
    sin_alpha[i] = std::fabs(s) < 1e-15 ? 0.0 : s;
    if (cos_alpha[i] == 1.0 && sin_alpha[i] == 0.0) {
      twist_[i] = Twist::kZero;
    } else if (cos_alpha[i] == 0.0 && sin_alpha[i] == 1.0) {
      twist_[i] = Twist::kPlus90;
    } else if (cos_alpha[i] == 0.0 && sin_alpha[i] == -1.0) {
      twist_[i] = Twist::kMinus90;
    } else {
      twist_[i] = Twist::kGeneral;
    }
  }
}

void ForwardKinematics::frames(const Joints& q, FrameSet& out) const {
  if (chain_) {
    chain_frames(q, out);
    return;
  }
  double theta[kDof], ct[kDof], st[kDof];
  for (int i = 0; i < kDof; ++i) theta[i] = q[i] + offset_rad[i];
  sincos_fast(theta, st, ct, kDof);
  out[0].rotation.setIdentity();
  out[0].origin_m.setZero();
  // frame_i = frame_{i-1} * Rotz(theta) * Transz(d) * Transx(a) * Rotx(alpha), column by column.
  for (int i = 0; i < kDof; ++i) {
    const Mat3& r = out[i].rotation;
    const Vec3 x = r.col(0), y = r.col(1), z = r.col(2);
    const Vec3 xr = ct[i] * x + st[i] * y;   // x after Rotz(theta)
    const Vec3 yr = ct[i] * y - st[i] * x;   // y after Rotz(theta)
    Frame& f = out[i + 1];
    f.rotation.col(0) = xr;
    switch (twist_[i]) {
      case Twist::kZero:
        f.rotation.col(1) = yr;
        f.rotation.col(2) = z;
        break;
      case Twist::kPlus90:
        f.rotation.col(1) = z;
        f.rotation.col(2) = -yr;
        break;
      case Twist::kMinus90:
        f.rotation.col(1) = -z;
        f.rotation.col(2) = yr;
        break;
      case Twist::kGeneral:
        f.rotation.col(1) = cos_alpha[i] * yr + sin_alpha[i] * z;
        f.rotation.col(2) = cos_alpha[i] * z - sin_alpha[i] * yr;
        break;
    }
    f.origin_m = out[i].origin_m + d_m[i] * z + a_m[i] * xr;
  }
}

void ForwardKinematics::chain_frames(const Joints& q, FrameSet& out) const {
  out[0].rotation.setIdentity();
  out[0].origin_m.setZero();
  for (int i = 0; i < kDof; ++i) {
    double s, c;
    sincos_fast(q[i], s, c);
    const Frame& parent = out[i];
    const Mat3 b = parent.rotation * origin_[i].rotation;
    // b * Rot(k, q) by Rodrigues: c b + s b [k]x + (1 - c) (b k) k^T.
    const Vec3& k = axis_[i];
    const Vec3 bk = b * k;
    Mat3 r = c * b + ((1.0 - c) * bk) * k.transpose();
    r.col(0) += s * (k.z() * b.col(1) - k.y() * b.col(2));
    r.col(1) += s * (k.x() * b.col(2) - k.z() * b.col(0));
    r.col(2) += s * (k.y() * b.col(0) - k.x() * b.col(1));
    Frame& f = out[i + 1];
    f.origin_m = parent.origin_m + parent.rotation * origin_[i].origin_m;
    f.rotation = r;
  }
  Frame& last = out[kDof];
  last.origin_m = last.apply(tip_.origin_m);
  last.rotation = last.rotation * tip_.rotation;
}

JointAxis ForwardKinematics::joint_axis(const FrameSet& frames, int j) const {
  if (!chain_) return {frames[j].origin_m, frames[j].rotation.col(2)};
  const Frame& f = frames[j + 1];
  return {f.apply(axis_point_[j]), f.rotation * axis_dir_[j]};
}

FrameSet ForwardKinematics::frames(const Joints& q) const {
  FrameSet out;
  frames(q, out);
  return out;
}

Frame ForwardKinematics::flange(const Joints& q) const {
  FrameSet f;
  frames(q, f);
  return f[kDof];
}

Vec3 ForwardKinematics::flange_position(const Joints& q) const { return flange(q).origin_m; }

void ForwardKinematics::flange_positions(std::span<const Joints> qs, std::span<Vec3> out) const {
  std::size_t k = 0;
  if (!chain_) {
    for (; k + kBatchWidth <= qs.size(); k += kBatchWidth) dh_flange_block(&qs[k], &out[k]);
  }
  FrameSet f;
  for (; k < qs.size(); ++k) {
    frames(qs[k], f);
    out[k] = f[kDof].origin_m;
  }
}

// kBatchWidth configurations side by side (structure of arrays): every statement of frames()
// becomes a loop over the lanes, which the compiler turns into vector instructions, and the
// sines and cosines of all lanes go through the vectorized sincos. Same operations in the same
// order as frames(), so the results are identical to it, bit for bit (tested).
void ForwardKinematics::dh_flange_block(const Joints* qs, Vec3* out) const {
  constexpr std::size_t w_n = kBatchWidth;
  double theta[kDof][w_n], st[kDof][w_n], ct[kDof][w_n];
  for (int i = 0; i < kDof; ++i) {
    for (std::size_t w = 0; w < w_n; ++w) theta[i][w] = qs[w][i] + offset_rad[i];
  }
  sincos_fast(&theta[0][0], &st[0][0], &ct[0][0], kDof * w_n);
  // Columns x, y, z of the rotation and the origin; component c of lane w is [c][w].
  double x[3][w_n], y[3][w_n], z[3][w_n], o[3][w_n];
  for (int c = 0; c < 3; ++c) {
    for (std::size_t w = 0; w < w_n; ++w) {
      x[c][w] = c == 0 ? 1.0 : 0.0;
      y[c][w] = c == 1 ? 1.0 : 0.0;
      z[c][w] = c == 2 ? 1.0 : 0.0;
      o[c][w] = 0.0;
    }
  }
  for (int i = 0; i < kDof; ++i) {
    const double d = d_m[i], a = a_m[i], ca = cos_alpha[i], sa = sin_alpha[i];
    // The general twist here: a branch on the twist inside the lanes' loop stops the vectorizing.
    for (int c = 0; c < 3; ++c) {
      for (std::size_t w = 0; w < w_n; ++w) {
        const double xr = ct[i][w] * x[c][w] + st[i][w] * y[c][w];
        const double yr = ct[i][w] * y[c][w] - st[i][w] * x[c][w];
        o[c][w] = (o[c][w] + d * z[c][w]) + a * xr;
        const double z_next = ca * z[c][w] - sa * yr;
        y[c][w] = ca * yr + sa * z[c][w];
        z[c][w] = z_next;
        x[c][w] = xr;
      }
    }
  }
  for (std::size_t w = 0; w < w_n; ++w) out[w] = Vec3(o[0][w], o[1][w], o[2][w]);
}

}  // namespace apfstar
