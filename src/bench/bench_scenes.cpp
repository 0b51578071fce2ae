#include "apfstar/bench/bench_scenes.hpp"

#include <algorithm>
#include <filesystem>

#include "apfstar/core/error.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "apfstar/io/scenario_problem.hpp"

namespace apfstar {

std::vector<BenchScene> load_bench_scenes(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError("SCENARIO_DIR: '" + dir + "' is not a folder");
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".yaml" || ext == ".yml" || ext == ".json")) files.push_back(e.path());
  }
  if (ec) throw InputError("SCENARIO_DIR: cannot read '" + dir + "': " + ec.message());
  if (files.empty()) throw InputError("SCENARIO_DIR: '" + dir + "' holds no scenario file (*.yaml, *.yml, *.json)");
  std::sort(files.begin(), files.end());
  std::vector<BenchScene> scenes;
  for (const fs::path& f : files) {
    const Scenario s = load_scenario(f.string());
    scenes.push_back({f.filename().string(), s.kind.empty() ? "unlabelled" : s.kind, resolve_problem(s)});
  }
  return scenes;
}

std::vector<BenchScene> generated_bench_scenes(int count, std::uint64_t seed, const std::vector<SceneKind>& kinds) {
  std::vector<BenchScene> scenes;
  for (const GeneratedScene& g : generate_scenes(kinds, count, seed)) {
    const Scenario s = parse_scenario_text(scene_yaml(g), g.name + ".yaml");
    scenes.push_back({g.name, s.kind, resolve_problem(s)});
  }
  return scenes;
}

}  // namespace apfstar
