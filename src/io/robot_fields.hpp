// The collision keys shared by robot files (YAML) and the collision YAML beside a URDF file:
// capsules, base_column, self_collision (docs/file-formats.md). Internal to src/io.
#pragma once

#include "apfstar/robot/robot.hpp"
#include "yaml_fields.hpp"

namespace apfstar::io {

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
