// Forward kinematics of the DH chain (the paper's Eqs. 1-2), or of a robot's general
// joint-origin chain (Robot::chain, from a URDF file): one branch per call, not per joint.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "apfstar/robot/robot.hpp"

namespace apfstar {

/// Frames 0..6 in the base frame: [0] is the base (identity), [6] the flange.
using FrameSet = std::array<Frame, kDof + 1>;

/// The line a joint turns about, in the base frame.
struct JointAxis {
  Vec3 point_m;
  Vec3 direction;  ///< unit
};

/// Precomputed DH constants of a robot, so the hot loop does no trigonometry on alpha.
struct ForwardKinematics {
  explicit ForwardKinematics(const Robot& robot);

  /// All seven frames; allocates nothing. Inline: the collision check calls it per
  /// configuration, and this saves a call before the one to the compiled chain.
  void frames(const Joints& q, FrameSet& out) const {
    if (chain_) {
      chain_frames(q, out);
    } else {
      frames_one_(*this, q, out);
    }
  }
  [[nodiscard]] FrameSet frames(const Joints& q) const;
  /// The flange pose (frame 6).
  [[nodiscard]] Frame flange(const Joints& q) const;
  [[nodiscard]] Vec3 flange_position(const Joints& q) const;
  /// Batch form: the flange position of each configuration; out.size() == qs.size(). DH robots
  /// run kBatchWidth configurations at a time, vectorized (kinematics_bench prints the ratio).
  void flange_positions(std::span<const Joints> qs, std::span<Vec3> out) const;
  /// Joint j's axis (0-based) given this configuration's frames: for DH, z of frame j through
  /// its origin; for a chain, the joint's axis through the origin of its child frame j+1.
  [[nodiscard]] JointAxis joint_axis(const FrameSet& frames, int j) const;
  /// True for a general chain (then the DH arrays below are zero and unused).
  [[nodiscard]] bool is_chain() const { return chain_; }

  std::array<double, kDof> d_m{}, a_m{}, cos_alpha{}, sin_alpha{}, offset_rad{};

  /// Industrial DH tables twist by 0 or +-90 deg: then Rotx(alpha) only moves columns, and the
  /// chain's serial dependency loses a multiply-add per joint (the same values: 0 * v + 1 * w = w).
  enum class Twist : unsigned char { kGeneral, kZero, kPlus90, kMinus90 };
  static constexpr std::size_t kBatchWidth = 4;
  /// Flange positions of kBatchWidth configurations, compiled for one robot's twist pattern.
  using FlangeBlock = void (*)(const ForwardKinematics&, const Joints*, Vec3*);
  /// frames() of one configuration, compiled for the same pattern.
  using FramesOne = void (*)(const ForwardKinematics&, const Joints&, FrameSet&);

 private:
  void chain_frames(const Joints& q, FrameSet& out) const;

  FlangeBlock flange_block_ = nullptr;
  FramesOne frames_one_ = nullptr;

  bool chain_ = false;
  std::array<Frame, kDof> origin_{};
  std::array<Vec3, kDof> axis_{};
  Frame tip_;
  // Joint j's axis in the coordinates of frame j+1 (differs from axis_ only for joint 6 when
  // the tip is not the identity).
  std::array<Vec3, kDof> axis_point_{}, axis_dir_{};
};

}  // namespace apfstar
