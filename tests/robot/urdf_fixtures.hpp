// URDF texts for the tests: the shipped IRB120 with edits, and a general chain (tilted axes, rpy
// everywhere, fixed joints inside and after it) with its own reference kinematics written as
// plain Eigen isometry products, independent of urdfdom and of apfstar's folding of fixed joints.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "apfstar/core/types.hpp"
#include "test_support.hpp"

namespace apfstar::test {

inline std::string irb120_urdf_path() { return source_path("robots/irb120.urdf"); }

/// The shipped IRB120 URDF with `from` replaced by `to` (exactly once; a test with a stale
/// pattern fails rather than testing the unedited file).
inline std::string irb120_urdf_with(const std::string& from, const std::string& to) {
  std::string text = slurp(irb120_urdf_path());
  const auto at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos) {
    return "pattern '" + from + "' is not unique in irb120.urdf";
  }
  return text.replace(at, from.size(), to);
}

struct UrdfJointSpec {
  std::string type;  ///< "revolute" or "fixed"
  Vec3 xyz, rpy, axis;
  double lower = -2.5, upper = 2.5;
};

/// A collision element on the child link of joint `joint` (0 = the root link); length < 0 is a
/// sphere.
struct UrdfCollisionSpec {
  int joint;
  Vec3 xyz, rpy;
  double radius, length;
};

struct GeneralChain {
  std::vector<UrdfJointSpec> joints;
  std::vector<UrdfCollisionSpec> collisions;
};

inline GeneralChain general_chain() {
  GeneralChain c;
  const Vec3 z = Vec3::UnitZ();
  c.joints = {
      {"revolute", Vec3(0.01, -0.02, 0.25), Vec3(0.1, -0.05, 0.3), Vec3(0.1, 0.2, 1.0)},
      {"fixed", Vec3(0.0, 0.0, 0.05), Vec3(0.0, 0.0, 0.4), z},
      {"revolute", Vec3(0.03, 0.0, 0.04), Vec3(-1.5, 0.1, 0.0), Vec3(0.0, 0.0, 1.0), -1.9, 1.9},
      {"revolute", Vec3(0.30, 0.02, -0.01), Vec3(0.05, 0.0, 0.2), Vec3(0.0, 0.3, 1.0), -2.0, 1.2},
      {"fixed", Vec3(0.05, 0.0, 0.0), Vec3(0.0, 0.3, 0.0), z},
      {"fixed", Vec3(0.0, 0.01, 0.0), Vec3(0.2, 0.0, 0.0), z},
      {"revolute", Vec3(0.02, 0.0, 0.25), Vec3(1.4, 0.0, 0.1), Vec3(0.0, 1.0, 0.1), -2.8, 2.8},
      {"revolute", Vec3(0.0, 0.0, 0.03), Vec3(-1.6, 0.05, 0.0), Vec3(0.0, -1.0, 0.0), -2.0, 2.0},
      {"revolute", Vec3(0.0, 0.01, 0.07), Vec3(0.0, 0.0, -3.0), Vec3(0.05, 0.0, 1.0), -6.0, 6.0},
      {"fixed", Vec3(0.01, 0.0, 0.08), Vec3(0.2, 0.1, -0.3), z},
  };
  c.collisions = {
      {0, Vec3(0, 0, 0.12), Vec3(0, 0, 0), 0.08, 0.24},
      {2, Vec3(0.02, 0, 0.0), Vec3(0.1, 0, 0), 0.04, 0.05},  // a fixed link of frame 1
      {3, Vec3(0.15, 0, 0), Vec3(0, 1.5707963267948966, 0), 0.05, 0.3},
      {6, Vec3(0.01, 0.0, 0.12), Vec3(0.05, 0.02, 0), 0.045, 0.22},  // after two fixed joints
      {8, Vec3(0, 0, 0), Vec3(0, 0, 0), 0.05, -1},                   // a sphere
      {9, Vec3(0, 0, 0.03), Vec3(0, 0, 0), 0.04, 0.06},
      {10, Vec3(0, 0, 0.02), Vec3(0, 0, 0), 0.03, 0.04},  // the tip link (frame 6)
  };
  return c;
}

inline std::string urdf_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline std::string urdf_vec(const Vec3& v) {
  return urdf_number(v.x()) + " " + urdf_number(v.y()) + " " + urdf_number(v.z());
}

/// Links l0 (root) .. lN, joint k (1-based) from l(k-1) to lk.
inline std::string general_chain_urdf(const GeneralChain& c) {
  std::string s = "<?xml version=\"1.0\"?>\n<robot name=\"general\">\n";
  for (std::size_t k = 0; k <= c.joints.size(); ++k) {
    s += "  <link name=\"l" + std::to_string(k) + "\">\n";
    for (const UrdfCollisionSpec& col : c.collisions) {
      if (col.joint != static_cast<int>(k)) continue;
      s += "    <collision><origin xyz=\"" + urdf_vec(col.xyz) + "\" rpy=\"" + urdf_vec(col.rpy) + "\"/><geometry>";
      s += col.length < 0
               ? "<sphere radius=\"" + urdf_number(col.radius) + "\"/>"
               : "<cylinder radius=\"" + urdf_number(col.radius) + "\" length=\"" + urdf_number(col.length) + "\"/>";
      s += "</geometry></collision>\n";
    }
    s += "  </link>\n";
  }
  for (std::size_t k = 0; k < c.joints.size(); ++k) {
    const UrdfJointSpec& j = c.joints[k];
    s += "  <joint name=\"j" + std::to_string(k + 1) + "\" type=\"" + j.type + "\">\n";
    s += "    <parent link=\"l" + std::to_string(k) + "\"/><child link=\"l" + std::to_string(k + 1) + "\"/>\n";
    s += "    <origin xyz=\"" + urdf_vec(j.xyz) + "\" rpy=\"" + urdf_vec(j.rpy) + "\"/>\n";
    if (j.type == "revolute") {
      s += "    <axis xyz=\"" + urdf_vec(j.axis) + "\"/>\n";
      s += "    <limit lower=\"" + urdf_number(j.lower) + "\" upper=\"" + urdf_number(j.upper) +
           "\" velocity=\"3\" effort=\"10\"/>\n";
    }
    s += "  </joint>\n";
  }
  return s + "</robot>\n";
}

inline Eigen::Isometry3d urdf_pose(const Vec3& xyz, const Vec3& rpy) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(xyz);
  t.rotate(Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
           Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()));
  return t;
}

/// Reference: the child frame of every joint (fixed ones included), in the root frame.
inline std::vector<Eigen::Isometry3d> general_chain_link_poses(const GeneralChain& c, const Joints& q) {
  std::vector<Eigen::Isometry3d> out{Eigen::Isometry3d::Identity()};
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  int i = 0;
  for (const UrdfJointSpec& j : c.joints) {
    t = t * urdf_pose(j.xyz, j.rpy);
    if (j.type == "revolute") t = t * Eigen::AngleAxisd(q[i++], j.axis.normalized());
    out.push_back(t);
  }
  return out;
}

/// Frames 0..6 of the reference: the root, the child links of the revolute joints 1..5 and the
/// last link of the chain.
inline std::vector<Eigen::Isometry3d> general_chain_frames(const GeneralChain& c, const Joints& q) {
  const auto links = general_chain_link_poses(c, q);
  std::vector<Eigen::Isometry3d> f{links[0]};
  for (std::size_t k = 0; k < c.joints.size(); ++k) {
    if (c.joints[k].type == "revolute" && f.size() < kDof) f.push_back(links[k + 1]);
  }
  f.push_back(links.back());
  return f;
}

/// Revolute joint count up to and including joint index k (0 = root link): the frame of link k.
inline int general_chain_frame_of(const GeneralChain& c, int link) {
  int n = 0;
  for (int k = 0; k < link; ++k) n += c.joints[static_cast<std::size_t>(k)].type == "revolute";
  return n;
}

}  // namespace apfstar::test
