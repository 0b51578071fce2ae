// Robot files (YAML): a serial robot in standard DH with limits and collision capsules.
// The format is documented in docs/file-formats.md; robots/irb120.yaml is an example.
#pragma once

#include <string>

#include "apfstar/robot/robot.hpp"

namespace apfstar {

/// Reads and validates a robot file. Raises InputError naming the file, key and line.
[[nodiscard]] Robot load_robot_file(const std::string& file);
[[nodiscard]] Robot parse_robot_text(const std::string& text, const std::string& name);

/// True when `file` ends in ".urdf" (any case): read as a URDF, else as a robot file.
[[nodiscard]] bool has_urdf_suffix(const std::string& file);

/// "irb120" (built in) or a path to a robot file.
[[nodiscard]] Robot load_robot(const std::string& name_or_file);

}  // namespace apfstar
