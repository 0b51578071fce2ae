// The collision keys shared by robot files (YAML) and the collision YAML beside a URDF file:
// capsules, base_column, self_collision (docs/file-formats.md). Internal to src/io.
#pragma once

#include "apfstar/robot/robot.hpp"
#include "yaml_fields.hpp"

namespace apfstar::io {

/// The joint rates robot files and URDF files may give (docs/file-formats.md): far beyond any
/// arm's, yet bounded so that a trajectory's duration and its sample count stay finite.
inline constexpr double kMinVelocityRadS = 0.01;         // 0.573 deg/s
inline constexpr double kMaxVelocityRadS = 100.0;        // 5730 deg/s
inline constexpr double kMinAccelerationRadS2 = 0.01;    // 0.573 deg/s^2
inline constexpr double kMaxAccelerationRadS2 = 1000.0;  // 57296 deg/s^2

/// A positive rate in degrees (degrees: true) or radians, per `per` ("/s" or "/s^2"), within
/// [lo, hi] in radians; returns radians.
[[nodiscard]] double rate_in_range(const Field& f, bool degrees, double lo, double hi, const char* per);

/// {name, frame, from, to, radius}; frame within 0..max_frame.
[[nodiscard]] LinkCapsule read_capsule(const Field& f, int max_frame);
/// Appends the moving capsules (frames 1..6, unique names) to r.capsules.
void read_capsules(const Field& caps, Robot& r);
[[nodiscard]] LinkCapsule read_base_column(const Field& f);
/// A point-sized column at the origin, for robot files that give none.
[[nodiscard]] LinkCapsule default_base_column();
/// Pairs of capsule names (the base column by its name) into r's self-collision lists.
void read_self_collision(const Field& pairs, Robot& r);

}  // namespace apfstar::io
