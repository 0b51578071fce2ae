// A scenario file's start and goal turned into a planning problem: the step from the file format
// (io) to the planners, which know no file formats.
#pragma once

#include <optional>

#include "apfstar/io/scenario_file.hpp"
#include "apfstar/planning/problem.hpp"

namespace apfstar {

/// Solves positions by IK (docs/paper-notes.md: "IK solution rule"; the goal's reference is the
/// start, and among the goal's solutions the first collision-free one is taken), then validates:
/// limits, obstacles through the base column, start or goal in collision. Raises InputError
/// naming the scenario key and the colliding link and obstacle.
[[nodiscard]] Problem resolve_problem(const Scenario& scenario);

/// The same, or nullopt where resolve_problem raises: a scene still worth showing or checking,
/// whose paths are then judged by their limits and segments alone (planning/path_verdict.hpp).
[[nodiscard]] std::optional<Problem> resolve_problem_if_possible(const Scenario& scenario);

}  // namespace apfstar
