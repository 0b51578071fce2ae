// The benchmark suite: bench.json has INTERFACE.md's shape on a few tiny scenes, successes are
// re-certified (a colliding "success" counts as a failure), the statistics and the targets.
#include "apfstar/bench/bench_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "apfstar/bench/bench_writers.hpp"
#include "apfstar/core/error.hpp"
#include "apfstar/planning/path_verdict.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

std::vector<BenchScene> tiny_scenes() {
  return generated_bench_scenes(1, 3, {SceneKind::kOpen, SceneKind::kTrap, SceneKind::kNearGoal});
}

BenchOptions quick(std::vector<std::string> planners) {
  BenchOptions o;
  o.planners = std::move(planners);
  o.time_limit_s = 2.0;
  return o;
}

TEST(BenchStatistics, MedianAndQuantileInterpolate) {
  EXPECT_EQ(median_of({}), 0.0);
  EXPECT_EQ(median_of({3.0}), 3.0);
  EXPECT_EQ(median_of({4.0, 1.0, 3.0}), 3.0);
  EXPECT_EQ(median_of({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_DOUBLE_EQ(quantile_of({0.0, 10.0}, 0.95), 9.5);
  EXPECT_DOUBLE_EQ(quantile_of({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}, 0.95), 10.5);
  EXPECT_EQ(quantile_of({5.0, 1.0}, 1.0), 5.0);
}

TEST(BenchJson, HasTheInterfaceShape) {
  const std::vector<BenchScene> scenes = tiny_scenes();
  ASSERT_EQ(scenes.size(), 3u);
  int calls = 0;
  BenchOptions o = quick({"apf-astar", "rrt-connect"});
  o.repeats = 2;
  o.progress = [&](const BenchProgress& p) {
    ++calls;
    EXPECT_EQ(p.total, 12);
    EXPECT_EQ(p.done, calls);
    ASSERT_NE(p.run, nullptr);
    ASSERT_NE(p.scene, nullptr);
  };
  BenchReport report = run_bench(scenes, o);
  EXPECT_EQ(calls, 12);
  report.source = "test";
  const nlohmann::ordered_json j = bench_json(report);
  ASSERT_TRUE(j.contains("rows"));
  ASSERT_TRUE(j["rows"].is_array());
  ASSERT_EQ(j["rows"].size(), 6u) << "one row per (kind, planner)";
  const std::vector<std::string> kinds = {"open", "open", "trap", "trap", "near-goal", "near-goal"};
  for (std::size_t i = 0; i < j["rows"].size(); ++i) {
    const auto& row = j["rows"][i];
    SCOPED_TRACE(row.dump());
    EXPECT_EQ(row["kind"], kinds[i]);
    EXPECT_EQ(row["planner"], i % 2 == 0 ? "apf-astar" : "rrt-connect");
    for (const char* key : {"success_rate", "median_time_s", "p95_time_s", "median_target_error_m"}) {
      ASSERT_TRUE(row.contains(key)) << key;
      EXPECT_TRUE(row[key].is_number()) << key;
    }
    for (const char* key : {"median_path_length_m", "median_min_clearance_m", "median_joint_path_length_rad",
                            "time_ratio_to_rrt_connect"}) {
      ASSERT_TRUE(row.contains(key)) << key;
      EXPECT_TRUE(row[key].is_number() || row[key].is_null()) << key;
    }
    EXPECT_GE(row["success_rate"].get<double>(), 0.0);
    EXPECT_LE(row["success_rate"].get<double>(), 1.0);
    EXPECT_LE(row["median_time_s"].get<double>(), row["p95_time_s"].get<double>());
    EXPECT_EQ(row["runs"], 2);
    EXPECT_EQ(row["scenes"], 1);
    if (row["planner"] == "rrt-connect" && row["median_time_s"].get<double>() > 0) {
      EXPECT_DOUBLE_EQ(row["time_ratio_to_rrt_connect"].get<double>(), 1.0);
    }
    if (row["success_rate"].get<double>() > 0) {
      EXPECT_TRUE(row["median_path_length_m"].is_number());
      EXPECT_GT(row["median_min_clearance_m"].get<double>(), 0.0);
    }
  }
  EXPECT_EQ(j["overall"].size(), 2u);
  EXPECT_EQ(j["overall"][0]["kind"], "all");
  EXPECT_EQ(j["runs"].size(), 12u);
  EXPECT_EQ(j["certification_failures"], 0);
  // Targets: three per kind and three over all scenes.
  EXPECT_EQ(j["targets"].size(), 12u);
  EXPECT_TRUE(j["targets_met"].is_boolean());

  const std::string csv = bench_csv(report);
  EXPECT_EQ(csv.rfind("kind,planner,scenes,runs,successes,success_rate,median_time_s,p95_time_s,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);
  const std::string md = bench_markdown(report);
  EXPECT_NE(md.find("## Targets"), std::string::npos);
  EXPECT_NE(md.find("| trap | rrt-connect |"), std::string::npos);
}

TEST(BenchCertification, ACollidingSuccessCountsAsAFailure) {
  const std::vector<BenchScene> scenes = tiny_scenes();
  BenchOptions o = quick({"apf-astar"});
  // A "planner" that claims the straight motion: the trap scene's collides.
  o.pipeline.planner = [](const Problem& p) {
    PlanResult r;
    r.planner = p.settings.name;
    r.status = PlanStatus::kReached;
    r.path = {p.start, p.goal};
    r.planning_time_s = 1e-3;
    return r;
  };
  std::vector<std::string> loud;
  o.progress = [&](const BenchProgress& p) {
    if (p.run->certification_failure) loud.push_back(p.scene->name + ": " + p.run->failure_reason);
  };
  const BenchReport report = run_bench(scenes, o);
  ASSERT_EQ(loud.size(), 1u);
  EXPECT_NE(loud[0].find("trap-000: the planner's path: segment 0 (waypoints 0 to 1) is not collision-free"),
            std::string::npos)
      << loud[0];
  EXPECT_EQ(report.certification_failures, 1);
  ASSERT_EQ(report.rows.size(), 3u);
  EXPECT_EQ(report.rows[0].successes, 1) << "open: the straight motion is free";
  EXPECT_EQ(report.rows[1].successes, 0) << "trap: counted as a failure";
  EXPECT_EQ(report.rows[1].certification_failures, 1);
  EXPECT_NE(bench_markdown(report).find("FAILED re-certification"), std::string::npos);
}

TEST(BenchCertification, NamesWhatIsWrongWithAPath) {
  const BenchScene scene = tiny_scenes()[0];
  Problem p = scene.problem;
  const auto says = [&](const std::vector<Joints>& path, const std::string& text) {
    const std::optional<std::string> why = certification_failure(p, path);
    ASSERT_TRUE(why.has_value()) << text;
    EXPECT_NE(why->find(text), std::string::npos) << *why;
  };
  EXPECT_EQ(certification_failure(p, {}), "the path is empty");
  says({p.goal, p.goal}, "waypoint 0 is not the scenario's start (a joint differs by ");
  says({p.start}, " m from the goal, beyond the goal tolerance of 1e-06 m");
  Joints outside = p.start;
  outside[2] = deg_to_rad(75);
  says({p.start, outside, p.goal}, "waypoint 1: joint 3 = 75 deg is outside its limits [");
  EXPECT_EQ(certification_failure(p, {p.start, p.goal}), std::nullopt) << "an open scene's straight motion is free";
  // The scene's clearance margin is part of the certification: no segment keeps half a metre.
  p.settings.clearance_margin_m = 0.5;
  says({p.start, p.goal}, "segment 0 (waypoints 0 to 1) is not collision-free");
}

TEST(BenchOptionsCheck, BadInputIsAnInputError) {
  const std::vector<BenchScene> none;
  EXPECT_THROW((void)run_bench(none, quick({"rrt"})), InputError);
  EXPECT_THROW((void)run_bench(none, quick({})), InputError);
  BenchOptions o = quick({"apf"});
  o.repeats = 0;
  EXPECT_THROW((void)run_bench(none, o), InputError);
  o = quick({"apf"});
  o.settings = {{"no_such_key", "1"}};
  EXPECT_THROW((void)run_bench(none, o), InputError);
  o.settings = {{"name", "apf"}};
  EXPECT_THROW((void)run_bench(none, o), InputError);
  o.settings = {{"ompl_simplify", "0"}};
  EXPECT_NO_THROW((void)run_bench(none, o));
}

TEST(BenchScenes, AFolderIsReadInNameOrderWithItsKinds) {
  namespace fs = std::filesystem;
  const fs::path dir = test::temp_dir("bench_scenes");
  const auto generated = generate_scenes({SceneKind::kTrap, SceneKind::kOpen}, 1, 9);
  for (const GeneratedScene& g : generated) std::ofstream(dir / (g.name + ".yaml")) << scene_yaml(g);
  std::ofstream(dir / "notes.txt") << "not a scenario";
  const std::vector<BenchScene> scenes = load_bench_scenes(dir.string());
  ASSERT_EQ(scenes.size(), 2u);
  EXPECT_EQ(scenes[0].name, "open-000.yaml");
  EXPECT_EQ(scenes[0].kind, "open");
  EXPECT_EQ(scenes[1].kind, "trap");
  EXPECT_EQ(scenes[1].problem.start, generated[0].start);
  fs::remove_all(dir);
  EXPECT_THROW((void)load_bench_scenes(dir.string()), InputError);
}

}  // namespace
}  // namespace apfstar
