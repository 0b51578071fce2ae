// The scenes of `apfstar bench`: a folder of scenario files, or generated ones (scenes/).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "apfstar/planning/problem.hpp"
#include "apfstar/scenes/scene_generator.hpp"

namespace apfstar {

struct BenchScene {
  std::string name;  ///< file name without its folder, or the generated name
  std::string kind;  ///< the scenario's `kind`, "unlabelled" when it has none
  Problem problem;
};

/// Every *.yaml, *.yml and *.json file directly in `dir`, sorted by name, parsed and resolved
/// (InputError names the file and what is wrong; a folder without scenarios is an error too).
[[nodiscard]] std::vector<BenchScene> load_bench_scenes(const std::string& dir);

/// `count` generated scenes of each kind (scene_generator.hpp), through the scenario parser and
/// resolve_problem exactly as their files would be.
[[nodiscard]] std::vector<BenchScene> generated_bench_scenes(int count, std::uint64_t seed,
                                                             const std::vector<SceneKind>& kinds = all_scene_kinds());

}  // namespace apfstar
