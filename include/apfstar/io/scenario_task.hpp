// A scenario's `targets` (or its one `goal`, when the tool gives a TCP) turned into a task
// (pipeline/task.hpp): every target's IK solutions, within the limits and collision-free.
#pragma once

#include "apfstar/io/scenario_file.hpp"
#include "apfstar/pipeline/task.hpp"

namespace apfstar {

/// True when `apfstar plan` plans the scenario as a task: it has `targets`, or a TCP.
[[nodiscard]] bool is_task(const Scenario& scenario);

/// The task of a scenario: the start as resolve_problem resolves it (of the TCP when there is
/// one), then each target's candidates: a joints target itself, a pose every solution of
/// solve_tcp_pose, a position those of solve_tcp_position (kinematics/tcp.hpp), each reference
/// the target before's first candidate (the start for the first), `goal_branch` keeping only its
/// branch; then those within the limits and collision-free. Raises InputError naming the target
/// by index and name: unreachable (why, and how far), outside the limits, on no solution of the
/// pinned branch, or in collision in every solution.
[[nodiscard]] Task resolve_task(const Scenario& scenario);

}  // namespace apfstar
