// `apfstar scenes` and `apfstar bench` end to end: files written, the bench's outputs and exit
// statuses, and bad input rejected with exit 2 and one message naming the argument.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/cli_support.hpp"

namespace apfstar::test {
namespace {

namespace fs = std::filesystem;

TEST(CliScenes, WritesCountFilesPerKind) {
  const std::string dir = temp_dir("scenes_all");
  const apfstar::test::Run r = run_apfstar("scenes --count 2 --seed 4 --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.path().extension() == ".yaml";
  EXPECT_EQ(files, 12);  // 2 of each of the 6 kinds
  EXPECT_TRUE(fs::exists(dir + "/near-goal-001.yaml"));
  EXPECT_NE(slurp(dir + "/cell-001.yaml").find("kind: cell"), std::string::npos);
  EXPECT_NE(slurp(dir + "/trap-000.yaml").find("kind: trap"), std::string::npos);
  // The same seed writes the same files.
  const std::string again = temp_dir("scenes_again");
  ASSERT_EQ(run_apfstar("scenes --count 2 --seed 4 --kind trap --format yaml --out " + again).status, 0);
  EXPECT_EQ(slurp(again + "/trap-001.yaml"), slurp(dir + "/trap-001.yaml"));
  const std::string json = temp_dir("scenes_json");
  ASSERT_EQ(run_apfstar("scenes --count 1 --kind narrow --format json --out " + json).status, 0);
  EXPECT_TRUE(nlohmann::json::accept(slurp(json + "/narrow-000.json")));
  fs::remove_all(dir);
  fs::remove_all(again);
  fs::remove_all(json);
}

TEST(CliScenes, BadInputIsExit2WithNothingWritten) {
  const std::string dir = temp_dir("scenes_bad");
  fs::remove_all(dir);
  apfstar::test::Run r = run_apfstar("scenes --kind maze --out " + dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--kind: unknown kind 'maze'"), std::string::npos) << r.err;
  r = run_apfstar("scenes --count 0 --out " + dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--count"), std::string::npos) << r.err;
  r = run_apfstar("scenes --format xml --out " + dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(dir));
}

TEST(CliBench, RunsAFolderAndWritesTheOutputs) {
  const std::string scenes = temp_dir("bench_scenes");
  ASSERT_EQ(run_apfstar("scenes --count 1 --seed 2 --kind open --out " + scenes).status, 0);
  ASSERT_EQ(run_apfstar("scenes --count 1 --seed 2 --kind trap --out " + scenes).status, 0);
  const std::string out = temp_dir("bench_out");
  const apfstar::test::Run b =
      run_apfstar("bench " + scenes + " --planners apf-astar,rrt-connect --time-limit-s 2 --out " + out);
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_NE(b.out.find("## Targets"), std::string::npos);
  EXPECT_NE(b.out.find("| open | apf-astar |"), std::string::npos);
  EXPECT_NE(b.err.find("100%"), std::string::npos) << "the progress bar is on stderr";
  for (const char* f : {"bench.md", "bench.csv", "bench-runs.csv", "bench.json"}) {
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  }
  const auto j = nlohmann::json::parse(slurp(out + "/bench.json"));
  ASSERT_EQ(j["rows"].size(), 4u);
  for (const auto& row : j["rows"]) {
    for (const char* key : {"kind", "planner", "success_rate", "median_time_s", "p95_time_s", "median_path_length_m",
                            "median_min_clearance_m", "median_target_error_m"}) {
      EXPECT_TRUE(row.contains(key)) << key;
    }
  }
  fs::remove_all(scenes);
  fs::remove_all(out);
}

TEST(CliBench, BadInputIsExit2) {
  const std::string out = temp_dir("bench_bad");
  fs::remove_all(out);
  apfstar::test::Run r = run_apfstar("bench --planners apf-astar,rrt --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--planners: unknown planner 'rrt'"), std::string::npos) << r.err;
  r = run_apfstar("bench /no/such/folder --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'/no/such/folder' is not a folder"), std::string::npos) << r.err;
  r = run_apfstar("bench --set max_iterations=-3 --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("max_iterations"), std::string::npos) << r.err;
  r = run_apfstar("bench --repeats 0 --out " + out);
  EXPECT_EQ(r.status, 2);
  r = run_apfstar("bench " + source_path("scenarios") + " --count 3 --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("do not go with SCENARIO_DIR"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace apfstar::test
