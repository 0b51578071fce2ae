#include "apfstar/kinematics/forward.hpp"

#include <cmath>

#include "apfstar/core/cpu_dispatch.hpp"
#include "apfstar/kinematics/fast_trig.hpp"

namespace apfstar {

namespace {

using Twist = ForwardKinematics::Twist;
constexpr std::size_t kLanes = ForwardKinematics::kBatchWidth;

/// The rotation columns x, y, z and the origin o of L frames; component c of lane w is [c][w]
/// (structure of arrays, so that each statement is one loop over the lanes). A local
/// LaneFrames<1> lives in registers: the chain never reads back a frame it has stored.
template <std::size_t L>
struct LaneFrames {
  double x[3][L], y[3][L], z[3][L], o[3][L];
};

/// One DH joint on every lane: frame_i = frame_{i-1} * Rotz(theta) * Transz(d) * Transx(a) *
/// Rotx(alpha), column by column, the twist chosen at compile time, so the lanes' loop has no
/// branch and vectorizes.
template <Twist T, std::size_t L>
inline void dh_step(const ForwardKinematics& fk, int i, const double* ct, const double* st, LaneFrames<L>& f) {
  const double d = fk.d_m[i], a = fk.a_m[i], ca = fk.cos_alpha[i], sa = fk.sin_alpha[i];
  for (int c = 0; c < 3; ++c) {
    for (std::size_t w = 0; w < L; ++w) {
      const double xr = ct[w] * f.x[c][w] + st[w] * f.y[c][w];  // x after Rotz(theta)
      const double yr = ct[w] * f.y[c][w] - st[w] * f.x[c][w];  // y after Rotz(theta)
      f.o[c][w] = (f.o[c][w] + d * f.z[c][w]) + a * xr;
      if constexpr (T == Twist::kZero) {
        f.y[c][w] = yr;
      } else if constexpr (T == Twist::kPlus90) {
        f.y[c][w] = f.z[c][w];
        f.z[c][w] = -yr;
      } else if constexpr (T == Twist::kMinus90) {
        f.y[c][w] = -f.z[c][w];
        f.z[c][w] = yr;
      } else {
        const double z_next = ca * f.z[c][w] - sa * yr;
        f.y[c][w] = ca * yr + sa * f.z[c][w];
        f.z[c][w] = z_next;
      }
      f.x[c][w] = xr;
    }
  }
}

/// The chain of six joints on L configurations side by side, their sines and cosines through
/// the vectorized sincos; after_joint(i, f) sees frame i + 1.
template <Twist T1, Twist T2, Twist T3, Twist T4, Twist T5, Twist T6, std::size_t L, class AfterJoint>
inline void dh_chain(const ForwardKinematics& fk, const Joints* qs, AfterJoint&& after_joint) {
  double theta[kDof][L], st[kDof][L], ct[kDof][L];
  for (int i = 0; i < kDof; ++i) {
    for (std::size_t w = 0; w < L; ++w) theta[i][w] = qs[w][i] + fk.offset_rad[i];
  }
  sincos_fast(&theta[0][0], &st[0][0], &ct[0][0], kDof * L);
  LaneFrames<L> f;  // the base frame: the identity
  for (int c = 0; c < 3; ++c) {
    for (std::size_t w = 0; w < L; ++w) {
      f.x[c][w] = c == 0 ? 1.0 : 0.0;
      f.y[c][w] = c == 1 ? 1.0 : 0.0;
      f.z[c][w] = c == 2 ? 1.0 : 0.0;
      f.o[c][w] = 0.0;
    }
  }
  dh_step<T1>(fk, 0, ct[0], st[0], f);
  after_joint(0, f);
  dh_step<T2>(fk, 1, ct[1], st[1], f);
  after_joint(1, f);
  dh_step<T3>(fk, 2, ct[2], st[2], f);
  after_joint(2, f);
  dh_step<T4>(fk, 3, ct[3], st[3], f);
  after_joint(3, f);
  dh_step<T5>(fk, 4, ct[4], st[4], f);
  after_joint(4, f);
  dh_step<T6>(fk, 5, ct[5], st[5], f);
  after_joint(5, f);
}

/// Flange positions of kLanes configurations.
template <Twist T1, Twist T2, Twist T3, Twist T4, Twist T5, Twist T6>
void dh_flange_block(const ForwardKinematics& fk, const Joints* qs, Vec3* out) {
  dh_chain<T1, T2, T3, T4, T5, T6, kLanes>(fk, qs, [&](int i, const LaneFrames<kLanes>& f) {
    if (i != kDof - 1) return;
    for (std::size_t w = 0; w < kLanes; ++w) out[w] = Vec3(f.o[0][w], f.o[1][w], f.o[2][w]);
  });
}

/// All frames of one configuration: the same chain on one lane, each frame stored once. Built
/// for x86-64 and AVX2, and flattened so that the AVX2 build inlines the chain.
template <Twist T1, Twist T2, Twist T3, Twist T4, Twist T5, Twist T6>
APFSTAR_CPU_CLONES [[gnu::flatten]] void dh_frames(const ForwardKinematics& fk, const Joints& q, FrameSet& out) {
  out[0].rotation.setIdentity();
  out[0].origin_m.setZero();
  dh_chain<T1, T2, T3, T4, T5, T6, 1>(fk, &q, [&](int i, const LaneFrames<1>& f) {
    Frame& frame = out[i + 1];
    for (int c = 0; c < 3; ++c) {
      frame.rotation(c, 0) = f.x[c][0];
      frame.rotation(c, 1) = f.y[c][0];
      frame.rotation(c, 2) = f.z[c][0];
      frame.origin_m[c] = f.o[c][0];
    }
  });
}

/// The twist patterns compiled (4^6 would be too much code): those of common industrial arms in
/// standard DH. Any other robot runs the general formula on every joint, which gives the same
/// values as the shortcuts (1 * v + 0 * w = v) a little slower.
constexpr Twist kG = Twist::kGeneral, k0 = Twist::kZero, kP = Twist::kPlus90, kM = Twist::kMinus90;
struct CompiledPattern {
  std::array<Twist, kDof> twists;
  ForwardKinematics::FlangeBlock block;
  ForwardKinematics::FramesOne frames;
};
template <Twist T1, Twist T2, Twist T3, Twist T4, Twist T5, Twist T6>
constexpr CompiledPattern compiled() {
  return {{T1, T2, T3, T4, T5, T6}, &dh_flange_block<T1, T2, T3, T4, T5, T6>, &dh_frames<T1, T2, T3, T4, T5, T6>};
}
constexpr CompiledPattern kCompiledPatterns[] = {
    compiled<kM, k0, kM, kP, kM, k0>(),  // ABB IRB, KUKA
    compiled<kP, k0, kP, kM, kP, k0>(),  // the same, mirrored
    compiled<kP, k0, kM, kP, kM, k0>(),  // PUMA 560
    compiled<kP, k0, k0, kP, kM, k0>(),  // Universal Robots
};
constexpr CompiledPattern kGeneralPattern = compiled<kG, kG, kG, kG, kG, kG>();

const CompiledPattern& choose_pattern(const std::array<Twist, kDof>& twists) {
  for (const CompiledPattern& p : kCompiledPatterns) {
    if (p.twists == twists) return p;
  }
  return kGeneralPattern;
}

}  // namespace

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
  std::array<Twist, kDof> twist{};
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
      twist[i] = Twist::kZero;
    } else if (cos_alpha[i] == 0.0 && sin_alpha[i] == 1.0) {
      twist[i] = Twist::kPlus90;
    } else if (cos_alpha[i] == 0.0 && sin_alpha[i] == -1.0) {
      twist[i] = Twist::kMinus90;
    } else {
      twist[i] = Twist::kGeneral;
    }
  }
  const CompiledPattern& pattern = choose_pattern(twist);
  flange_block_ = pattern.block;
  frames_one_ = pattern.frames;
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
    for (; k + kBatchWidth <= qs.size(); k += kBatchWidth) flange_block_(*this, &qs[k], &out[k]);
  }
  FrameSet f;
  for (; k < qs.size(); ++k) {
    frames(qs[k], f);
    out[k] = f[kDof].origin_m;
  }
}

}  // namespace apfstar
