// The command line with URDF robots: planning the paper's Experiment II with robot:
// robots/irb120.urdf (path re-checked with the DH model, independently of the URDF code), fk
// equal to the built-in DH robot, and exit status 2 with one message for a malformed URDF.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "apfstar/collision/motion_check.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "apfstar/kinematics/forward.hpp"
#include "cli/cli_support.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

using test::run_apfstar;

const std::string kUrdf = test::source_path("robots/irb120.urdf");

/// Experiment II with `robot:` set to `robot`, written into `dir`.
std::string experiment_two_with_robot(const std::string& dir, const std::string& robot) {
  std::string text = test::slurp(test::source_path("scenarios/paper-experiment-2.yaml"));
  const std::string key = "robot: irb120\n";
  const auto at = text.find(key);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, key.size(), "robot: " + robot + "\n");
  const std::string file = dir + "/experiment-2-urdf.yaml";
  std::ofstream(file) << text;
  return file;
}

TEST(CliUrdf, ExperimentTwoWithTheUrdfRobotReachesTheGoalCollisionFree) {
  const std::string dir = test::temp_dir("cli_urdf_exp2");
  const std::string scenario = experiment_two_with_robot(dir, kUrdf);
  const auto r = run_apfstar("plan " + scenario + " --no-view --out " + dir + "/out");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("reached the goal"), std::string::npos) << r.out;
  const auto report = nlohmann::json::parse(test::slurp(dir + "/out/report.json"));
  EXPECT_TRUE(report["success"].get<bool>());
  EXPECT_GT(report["min_clearance_m"].get<double>(), 0.0);

  // Independent re-check with the built-in DH model and the original scenario's obstacles.
  const Scenario original = load_scenario(test::source_path("scenarios/paper-experiment-2.yaml"));
  std::vector<Joints> path;
  for (const auto& w : report["path"]) {
    Joints q;
    for (int i = 0; i < kDof; ++i) q[i] = w.at(static_cast<std::size_t>(i)).get<double>();
    path.push_back(q);
  }
  ASSERT_GE(path.size(), 2u);
  const CollisionModel dh(irb120(), original.obstacles);
  const PathCheck check = check_path(dh, path);
  EXPECT_TRUE(check.collision_free);
  EXPECT_GT(check.min_clearance_m, 0.0);
  const ForwardKinematics fk(irb120());
  EXPECT_LT((fk.flange_position(path.back()) - original.goal.position_m).norm(), 1e-9);
  EXPECT_LT((fk.flange_position(path.front()) - original.start.position_m).norm(), 1e-9);
  std::printf("Experiment II, URDF robot: %zu waypoints, %.3f m, min clearance %.4f m\n", path.size(),
              report["path_length_m"].get<double>(), check.min_clearance_m);
}

TEST(CliUrdf, FkWithTheUrdfEqualsTheBuiltInRobot) {
  const std::string q = "--joints-deg 10,-20,30,-40,50,-60 --json";
  const auto a = run_apfstar("fk --robot irb120 " + q);
  const auto b = run_apfstar("fk --robot " + kUrdf + " " + q);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(ja["position"][i].get<double>(), jb["position"][i].get<double>(), 1e-12);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(ja["rotation"][i][k].get<double>(), jb["rotation"][i][k].get<double>(), 1e-12);
    }
  }
}

TEST(CliUrdf, AMalformedUrdfExitsTwoWithOneMessageNamingTheElement) {
  const std::string dir = test::temp_dir("cli_urdf_bad");
  std::string text = test::slurp(kUrdf);
  const std::string from = R"(<joint name="joint_4" type="revolute">)";
  text.replace(text.find(from), from.size(), R"(<joint name="joint_4" type="prismatic">)");
  std::ofstream(dir + "/bad.urdf") << text;
  const auto r = run_apfstar("fk --robot " + dir + "/bad.urdf --joints-deg 0,0,0,0,0,0");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(dir + "/bad.urdf"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("joint 'joint_4'"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

  // Not XML at all, through a scenario's robot key: the same status, one line.
  std::ofstream(dir + "/junk.urdf") << "\x01\x02 not xml <<";
  const std::string scenario = experiment_two_with_robot(dir, dir + "/junk.urdf");
  const auto p = run_apfstar("plan " + scenario + " --no-view --out " + dir + "/out");
  EXPECT_EQ(p.status, 2);
  EXPECT_NE(p.err.find("junk.urdf"), std::string::npos) << p.err;
  EXPECT_EQ(std::count(p.err.begin(), p.err.end(), '\n'), 1) << p.err;
}

}  // namespace
}  // namespace apfstar
