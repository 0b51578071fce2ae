// apfstar scenes: seeded benchmark scenarios of documented kinds (scene_generator.hpp).
#include <iostream>
#include <memory>

#include "apfstar/core/error.hpp"
#include "apfstar/io/atomic_file.hpp"
#include "apfstar/scenes/scene_generator.hpp"
#include "cli.hpp"

namespace apfstar::cli {
namespace {

struct Options {
  int count = 10;
  std::uint64_t seed = 1;
  std::string kind = "all";
  std::string out = "scenes";
  std::string format = "yaml";
  bool quiet = false;
};

constexpr int kMaxCount = 100000;

std::string kind_list() {
  std::string list;
  for (const SceneKind k : all_scene_kinds()) list += std::string(list.empty() ? "" : ", ") + to_string(k);
  return list + ", all";
}

int run(const Options& o) {
  if (o.count < 1 || o.count > kMaxCount) {
    throw InputError("--count: must be between 1 and " + std::to_string(kMaxCount) + ", got " +
                     std::to_string(o.count));
  }
  std::vector<SceneKind> kinds;
  if (o.kind == "all") {
    kinds = all_scene_kinds();
  } else if (const auto k = parse_scene_kind(o.kind)) {
    kinds = {*k};
  } else {
    throw InputError("--kind: unknown kind '" + o.kind + "' (known: " + kind_list() + ")");
  }
  if (o.format != "yaml" && o.format != "json") {
    throw InputError("--format: expected yaml or json, got '" + o.format + "'");
  }
  check_output_folder(o.out);
  const std::vector<GeneratedScene> scenes = generate_scenes(kinds, o.count, o.seed);
  const bool json = o.format == "json";
  for (const GeneratedScene& s : scenes) check_output_file(o.out + "/" + s.name + (json ? ".json" : ".yaml"));
  ensure_directory(o.out);
  for (const GeneratedScene& s : scenes) {
    write_file_atomically(o.out + "/" + s.name + (json ? ".json" : ".yaml"), json ? scene_json(s) : scene_yaml(s));
  }
  if (!o.quiet) {
    std::cout << "wrote " << scenes.size() << " scenario files (" << o.count << " per kind: " << o.kind << ", seed "
              << o.seed << ") to " << o.out << "/\n";
  }
  return kExitDone;
}

}  // namespace

void add_scenes(CLI::App& app, Action& action) {
  auto o = std::make_shared<Options>();
  CLI::App* sub =
      app.add_subcommand("scenes", "Writes seeded benchmark scenarios: DIR/<kind>-<index>.yaml (kinds: " + kind_list() +
                                       "; docs/benchmarks.md defines each)");
  sub->add_option("--count", o->count, "Scenes per kind")->capture_default_str();
  sub->add_option("--seed", o->seed, "Seed: scene i of a kind depends on (seed, kind, i) only")
      ->capture_default_str()
      ->check(whole_seed());
  sub->add_option("--kind", o->kind, "One kind, or all")->capture_default_str();
  sub->add_option("--out", o->out, "Output folder")->capture_default_str()->check(path_given());
  sub->add_option("--format", o->format, "yaml or json")->capture_default_str();
  sub->add_flag("--quiet", o->quiet, "Print nothing");
  sub->callback([o, &action] { action = [o] { return run(*o); }; });
}

}  // namespace apfstar::cli
