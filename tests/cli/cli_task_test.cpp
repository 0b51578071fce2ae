// `apfstar plan` of a task (scenario `targets`, docs/file-formats.md "Targets: a task"): the
// report's `legs`, every target met by an FK computed here, a failed leg's exit 1 and message,
// and the exports of the whole task.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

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
  EXPECT_NE(r.out.find("reached all 6 targets"), std::string::npos) << r.out;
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
  // Every task target is a fine point of its own: a MoveAbsJ to its joints, or (a linear
  // approach's end) a MoveL to a robtarget at its TCP pose with the confdata of its joints.
  for (std::size_t k = 0; k < legs.size(); ++k) {
    SCOPED_TRACE("target " + std::to_string(k));
    const Joints q = joints_of(path.at(legs[k]["end_index"].get<std::size_t>()));
    bool found = false;
    for (std::size_t t = 0; t < mod.targets_rad.size(); ++t) {
      found = found || ((mod.targets_rad[t] - q).norm() < 1e-5 && mod.zones[t] == "fine");
    }
    if (!s.targets[k].approach_m) {
      EXPECT_TRUE(found);
      continue;
    }
    const Eigen::Isometry3d want = dh_tcp(s.robot, q, *s.tcp);
    for (const RapidLinearMove& m : mod.linear) {
      if ((m.position_m - want.translation()).norm() > 1e-6) continue;
      found = true;
      EXPECT_LT(Eigen::AngleAxisd(Mat3(m.orientation.toRotationMatrix().transpose() * want.linear())).angle(), 1e-6);
      EXPECT_EQ(m.zone, "fine");
      const nlohmann::json& cf = legs[k]["confdata"];
      for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(m.confdata[c], cf[c].get<int>());
      // cf1, cf4, cf6 by hand: the quadrants of joints 1, 4 and 6.
      EXPECT_EQ(m.confdata[0], static_cast<int>(std::floor(q[0] / (kPi / 2))));
      EXPECT_EQ(m.confdata[2], static_cast<int>(std::floor(q[5] / (kPi / 2))));
    }
    EXPECT_TRUE(found);
  }
  const std::string module_text = test::slurp(dir + "/program.mod");
  EXPECT_NE(module_text.find("MoveL p_2_pick, v_apfstar, fine, t_apfstar;"), std::string::npos) << module_text;
  EXPECT_NE(module_text.find("PERS tooldata t_apfstar := [TRUE,[[0.0000,0.0000,100.0000],"), std::string::npos);
  // export of the report makes the same trajectory, stopping at the same targets.
  const auto again = run_apfstar("export " + dir + "/report.json --format trajectory-json --out " + dir + "/t.json");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(test::slurp(dir + "/t.json"), test::slurp(dir + "/trajectory.json"));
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

/// fk --tcp and ik --tcp speak of the TCP: ik's every solution puts the TCP where fk said it was,
/// by the FK written here.
TEST(CliTask, FkAndIkSpeakOfTheTcp) {
  const Robot robot = irb120();
  Frame tcp;
  tcp.origin_m = Vec3(0.01, -0.02, 0.12);
  tcp.rotation = Eigen::AngleAxisd(0.3, Vec3(1, 1, 0).normalized()).toRotationMatrix();
  const Eigen::Quaterniond tq(tcp.rotation);
  std::ostringstream tcp_arg;
  tcp_arg.precision(17);
  tcp_arg << "0.01,-0.02,0.12," << tq.w() << "," << tq.x() << "," << tq.y() << "," << tq.z();
  const auto fk = run_apfstar("fk --joints-deg 10,20,30,40,50,60 --json --tcp " + tcp_arg.str());
  ASSERT_EQ(fk.status, 0) << fk.err;
  const auto f = nlohmann::json::parse(fk.out);
  const Joints q = Joints(10, 20, 30, 40, 50, 60) * (kPi / 180.0);
  const Eigen::Isometry3d want = dh_tcp(robot, q, tcp);
  Vec3 p;
  for (int i = 0; i < 3; ++i) p[i] = f["tcp_position"][static_cast<std::size_t>(i)].get<double>();
  EXPECT_LT((p - want.translation()).norm(), 1e-9);
  const auto& w = f["tcp_quaternion_wxyz"];
  const Eigen::Quaterniond got(w[0].get<double>(), w[1].get<double>(), w[2].get<double>(), w[3].get<double>());
  EXPECT_LT(Eigen::AngleAxisd(Mat3(got.toRotationMatrix().transpose() * want.linear())).angle(), 1e-9);
  std::ostringstream ik_args;
  ik_args.precision(17);
  ik_args << "ik --json --tcp " << tcp_arg.str() << " --position " << p.x() << "," << p.y() << "," << p.z()
          << " --quaternion " << got.w() << "," << got.x() << "," << got.y() << "," << got.z();
  const auto ik = run_apfstar(ik_args.str());
  ASSERT_EQ(ik.status, 0) << ik.err;
  const auto sols = nlohmann::json::parse(ik.out)["solutions"];
  ASSERT_FALSE(sols.empty());
  for (const auto& s : sols) {
    const Eigen::Isometry3d at = dh_tcp(robot, joints_of(s), tcp);
    EXPECT_LT((at.translation() - want.translation()).norm(), 1e-9);
    EXPECT_LT(Eigen::AngleAxisd(Mat3(at.linear().transpose() * want.linear())).angle(), 1e-9);
  }
  // A position alone: the TCP reaches it.
  std::ostringstream pos_args;
  pos_args.precision(17);
  pos_args << "ik --json --tcp 0,0,0.1 --position 0.35,0.1,0.3";
  const auto ikp = run_apfstar(pos_args.str());
  ASSERT_EQ(ikp.status, 0) << ikp.err;
  Frame down;
  down.origin_m = Vec3(0, 0, 0.1);
  // The parsed answer is kept: a range over a temporary's member would outlive the temporary.
  const nlohmann::json position_answer = nlohmann::json::parse(ikp.out);
  for (const auto& s : position_answer["solutions"]) {
    EXPECT_LT((dh_tcp(robot, joints_of(s), down).translation() - Vec3(0.35, 0.1, 0.3)).norm(), 1e-9);
  }
}

/// A single `goal` with a TCP is a task of one target: its TCP is placed, and check agrees.
TEST(CliTask, ASingleGoalWithATcpPlacesTheTcp) {
  const std::string dir = test::temp_dir("task_single_goal_tcp");
  const std::string scenario = dir + "/s.yaml";
  {
    std::ofstream f(scenario);
    f << "start: {joints_deg: [0, 0, 0, 0, 90, 0]}\n"
         "tool: {length: 0.08, radius: 0.015, offset: 0.02, tcp: {position: [0, 0, 0.1]}}\n"
         "goal: {position: [0.3, 0.2, 0.3], orientation: [0, 1, 0, 0]}\n";
  }
  const auto r = run_apfstar("plan " + scenario + " --no-view --export rapid --out " + dir + "/out");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto report = nlohmann::json::parse(test::slurp(dir + "/out/report.json"));
  ASSERT_EQ(report["legs"].size(), 1u);
  Frame tcp;
  tcp.origin_m = Vec3(0, 0, 0.1);
  const Eigen::Isometry3d at = dh_tcp(irb120(), joints_of(report["path"].back()), tcp);
  EXPECT_LT((at.translation() - Vec3(0.3, 0.2, 0.3)).norm(), 1e-6);
  EXPECT_LT((at.linear().col(2) - Vec3(0, 0, -1)).norm(), 1e-6) << "the tool points down";
  // The report's goal is reached in the scenario's own terms (export and view judge it so).
  const auto ex = run_apfstar("export " + dir + "/out/report.json --format rapid --out " + dir + "/again.mod");
  EXPECT_EQ(ex.status, 0) << ex.out << ex.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace apfstar
