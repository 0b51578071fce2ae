// `apfstar plan` of a task (scenario `targets`, docs/file-formats.md "Targets: a task"): the
// report's `legs`, every target met by an FK computed here, a failed leg's exit 1 and message,
// and the exports of the whole task.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "apfstar/io/export.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "cli/cli_support.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

using test::run_apfstar;

const std::string kPickPlace = test::source_path("scenarios/task-pick-and-place.yaml");

Joints joints_of(const nlohmann::json& j) {
  Joints q;
  for (int i = 0; i < kDof; ++i) q[i] = j.at(static_cast<std::size_t>(i)).get<double>();
  return q;
}

/// The TCP pose by the DH rule, written here (not ForwardKinematics).
Eigen::Isometry3d dh_tcp(const Robot& robot, const Joints& q, const Frame& tcp) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kDof; ++i) {
    const DhJoint& j = robot.joints[static_cast<std::size_t>(i)];
    t = t * Eigen::AngleAxisd(q[i] + j.offset_rad, Vec3::UnitZ()) * Eigen::Translation3d(j.a_m, 0, j.d_m) *
        Eigen::AngleAxisd(j.alpha_rad, Vec3::UnitX());
  }
  return t * tcp.isometry();
}

TEST(CliTask, ThePickAndPlaceReportsEveryLegAndMeetsEveryTarget) {
  const std::string dir = test::temp_dir("task_pick_place");
  const auto r = run_apfstar("plan " + kPickPlace + " --no-view --export rapid,trajectory-json --out " + dir);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("reached all 7 targets"), std::string::npos) << r.out;
  const auto report = nlohmann::json::parse(test::slurp(dir + "/report.json"));
  EXPECT_TRUE(report["success"].get<bool>());
  const Scenario s = load_scenario(kPickPlace);
  ASSERT_TRUE(s.tcp);
  const nlohmann::json& legs = report["legs"];
  ASSERT_EQ(legs.size(), s.targets.size());
  const nlohmann::json& path = report["path"];
  int previous_end = 0;
  for (std::size_t k = 0; k < legs.size(); ++k) {
    const nlohmann::json& leg = legs[k];
    SCOPED_TRACE(leg.dump());
    for (const char* key : {"name", "start_index", "end_index", "path_length_m", "planning_time_s", "target_error_m",
                            "orientation_error_rad", "status"}) {
      EXPECT_TRUE(leg.contains(key)) << key;
    }
    EXPECT_EQ(leg["name"], s.targets[k].name);
    EXPECT_EQ(leg["status"], "reached");
    EXPECT_EQ(leg["start_index"].get<int>(), previous_end) << "each leg starts where the one before ended";
    previous_end = leg["end_index"].get<int>();
    EXPECT_GT(previous_end, leg["start_index"].get<int>());
    EXPECT_GT(leg["path_length_m"].get<double>(), 0.0);
    const Eigen::Isometry3d at = dh_tcp(s.robot, joints_of(path.at(static_cast<std::size_t>(previous_end))), *s.tcp);
    const ConfigSpec& c = s.targets[k].config;
    const Eigen::Isometry3d want = c.kind == ConfigSpec::Kind::kJoints ? dh_tcp(s.robot, c.joints, *s.tcp) : [&] {
      Eigen::Isometry3d w = Eigen::Isometry3d::Identity();
      w.translation() = c.position_m;
      w.linear() = c.orientation->toRotationMatrix();
      return w;
    }();
    EXPECT_LT((at.translation() - want.translation()).norm(), 1e-6);
    EXPECT_LT(Eigen::AngleAxisd(Mat3(at.linear().transpose() * want.linear())).angle(), 1e-6);
    EXPECT_LT(leg["target_error_m"].get<double>(), 1e-6);
    EXPECT_LT(leg["orientation_error_rad"].get<double>(), 1e-6);
  }
  EXPECT_EQ(static_cast<std::size_t>(previous_end) + 1, path.size()) << "the last leg ends the path";
  // The RAPID module of the whole task reads back (io/export.hpp).
  const RapidModuleFile mod = read_rapid_module(test::slurp(dir + "/program.mod"), "program.mod");
  EXPECT_FALSE(mod.targets_rad.empty());
  EXPECT_LT((mod.targets_rad.back() - joints_of(path.back())).norm(), 1e-5);
  // The report stands for its scenario: check certifies the whole path from it.
  const auto check = run_apfstar("check " + dir + "/report.json --path " + dir + "/report.json");
  EXPECT_EQ(check.status, 0) << check.out << check.err;
  std::filesystem::remove_all(dir);
}

TEST(CliTask, AFailedLegStopsTheTaskWithExitOneKeepingTheLegsReached) {
  const std::string dir = test::temp_dir("task_failed_leg");
  // Six iterations a leg: the short moves down and up fit, the move over the divider does not.
  const auto r = run_apfstar("plan " + kPickPlace + " --no-view --max-iterations 6 --out " + dir);
  ASSERT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("leg 3 to target 3 ('above place') failed"), std::string::npos) << r.out;
  const auto report = nlohmann::json::parse(test::slurp(dir + "/report.json"));
  EXPECT_FALSE(report["success"].get<bool>());
  ASSERT_EQ(report["legs"].size(), 4u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(report["legs"][k]["status"], "reached");
  EXPECT_NE(report["legs"][3]["status"], "reached");
  EXPECT_NE(report["message"].get<std::string>().find("'above place'"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace apfstar
