// URDF robot files: a serial chain of six revolute joints read with urdfdom, and an optional
// collision YAML beside it (FILE.urdf -> FILE.collision.yaml). Format and lookup rule in
// docs/file-formats.md ("URDF robots"); robots/irb120.urdf is an example.
#pragma once

#include <optional>
#include <string>

#include "apfstar/robot/robot.hpp"

namespace apfstar {

/// The collision YAML looked for beside `urdf_file`: the name with ".urdf" replaced by
/// ".collision.yaml" (robots/irb120.urdf -> robots/irb120.collision.yaml).
[[nodiscard]] std::string urdf_collision_file(const std::string& urdf_file);

/// Reads a URDF file and, when it exists, its collision YAML. Raises InputError naming the file
/// and the element (link, joint, key) at fault.
[[nodiscard]] Robot load_urdf_file(const std::string& file);

/// The same from text: `name` names the URDF in messages; `collision_yaml` is the collision
/// YAML's text (none: collision from the URDF's elements and the defaults).
[[nodiscard]] Robot parse_urdf_text(const std::string& xml, const std::string& name,
                                    const std::optional<std::string>& collision_yaml = std::nullopt,
                                    const std::string& collision_name = "collision.yaml");

}  // namespace apfstar
