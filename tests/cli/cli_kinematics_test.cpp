// The command-line contract of fk, ik and workspace: JSON shapes and exit statuses.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/cli_support.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

using test::run_apfstar;

TEST(CliFk, HomeJsonHasTheFlangePositionAndSevenFrames) {
  const auto r = run_apfstar("fk --joints-deg 0,0,0,0,0,0 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["position"][0].get<double>(), 0.374, 1e-12);
  EXPECT_NEAR(j["position"][1].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(j["position"][2].get<double>(), 0.630, 1e-12);
  ASSERT_EQ(j["frames"].size(), 7u);
  EXPECT_NEAR(j["frames"][1][2].get<double>(), 0.29, 1e-12);
}

TEST(CliFk, RobotFileIsAccepted) {
  const auto r =
      run_apfstar("fk --robot " + test::source_path("robots/irb120.yaml") + " --joints-deg 0,0,0,0,0,0 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["position"][0].get<double>(), 0.374, 1e-12);
}

struct BadInput {
  const char* args;
  const char* message;  // the one line on stderr contains this
};

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, ExitsTwoWithOneClearMessage) {
  const auto r = run_apfstar(GetParam().args);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Catalogue, CliBadInput,
    ::testing::Values(BadInput{"fk --joints-deg 0,0,x,0,0,0", "--joints-deg: 'x' is not a number"},
                      BadInput{"fk --joints-deg 0,0,0,0,0", "--joints-deg: expected 6 comma-separated numbers, got 5"},
                      BadInput{"fk --joints-deg 0,0,0,0,0,0,0", "expected 6 comma-separated numbers, got 7"},
                      BadInput{"fk --joints-deg nan,0,0,0,0,0", "--joints-deg: 'nan' is not a finite number"},
                      BadInput{"fk --joints-deg 0,0,80,0,0,0",
                               "--joints-deg: joint 3 = 80 deg is outside its limits [-110, 70] deg"},
                      BadInput{"fk --joints-deg 0,0,0,0,0,0 --bogus", "--bogus"},
                      BadInput{"fk", "--joints-deg is required"},
                      BadInput{"fk --robot /nonexistent.yaml --joints-deg 0,0,0,0,0,0",
                               "/nonexistent.yaml: cannot open the file for reading"},
                      BadInput{"nosuchcommand", "nosuchcommand"}, BadInput{"ik --position 2,0,0", "beyond"},
                      BadInput{"ik --position 0.3,0,0.5 --reference-deg 0,0,0", "--reference-deg: expected 6"},
                      BadInput{"workspace --samples 0", "--samples: must be between 1 and"},
                      BadInput{"workspace --samples abc", "--samples"}));

TEST(CliIk, SolutionsReachThePositionPreferredFirst) {
  const auto r = run_apfstar("ik --position 0.09,-0.335,0.297 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_GE(j["solutions"].size(), 1u);
  std::string q;
  for (int i = 0; i < 6; ++i) {
    if (i) q.push_back(',');
    q.append(std::to_string(rad_to_deg(j["solutions"][0][i].get<double>())));
  }
  const auto fk = nlohmann::json::parse(run_apfstar("fk --json --joints-deg " + q).out);
  EXPECT_NEAR(fk["position"][0].get<double>(), 0.09, 1e-5);
  EXPECT_NEAR(fk["position"][1].get<double>(), -0.335, 1e-5);
  EXPECT_NEAR(fk["position"][2].get<double>(), 0.297, 1e-5);
}

TEST(CliWorkspace, JsonReproducesTable2AndWritesThePoints) {
  const std::string dir = test::temp_dir("workspace");
  const auto r = run_apfstar("workspace --samples 20000 --seed 1 --json --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["samples"].get<int>(), 20000);
  // Table 2 to its two decimals: x, y in [-0.65, 0.65], z in [-0.18, 0.94].
  EXPECT_NEAR(j["x"][0].get<double>(), -0.65, 0.01);
  EXPECT_NEAR(j["x"][1].get<double>(), 0.65, 0.01);
  EXPECT_NEAR(j["y"][0].get<double>(), -0.65, 0.01);
  EXPECT_NEAR(j["y"][1].get<double>(), 0.65, 0.01);
  EXPECT_NEAR(j["z"][0].get<double>(), -0.18, 0.01);
  EXPECT_NEAR(j["z"][1].get<double>(), 0.94, 0.01);
  EXPECT_NEAR(j["max_reach_m"].get<double>(), 0.652, 0.002);
  const std::string csv = test::slurp(dir + "/workspace.csv");
  EXPECT_EQ(csv.rfind("x,y,z\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 20001);
  EXPECT_NE(test::slurp(dir + "/workspace.svg").find("<svg"), std::string::npos);
  // The same seed gives the same samples.
  const auto again = nlohmann::json::parse(run_apfstar("workspace --samples 20000 --seed 1 --json --out " + dir).out);
  EXPECT_EQ(again["x"], j["x"]);
  EXPECT_EQ(again["z"], j["z"]);
}

}  // namespace
}  // namespace apfstar
