// What the benchmark programs share: the paper's Experiment II, read once.
#pragma once

#include <filesystem>

#include "apfstar/io/scenario_file.hpp"
#include "apfstar/io/scenario_problem.hpp"
#include "apfstar/planning/planner.hpp"

namespace apfstar::bench {

/// The scenario's path is built with std::filesystem, not std::string's operator+ on the
/// APFSTAR_SOURCE_DIR literal: g++ 12 reports a false -Warray-bounds on the latter when the
/// clone's path is longer than 15 characters.
inline const Problem& paper_experiment2() {
  static const Problem p = resolve_problem(
      load_scenario((std::filesystem::path(APFSTAR_SOURCE_DIR) / "scenarios" / "paper-experiment-2.yaml").string()));
  return p;
}

}  // namespace apfstar::bench
