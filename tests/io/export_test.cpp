// Exports: the trajectory CSV and ROS JointTrajectory JSON round trips, the RAPID module's
// targets re-read from the text reproducing the certified decimation, and the readers' errors.
#include "apfstar/io/export.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "apfstar/core/error.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "apfstar/io/scenario_problem.hpp"
#include "apfstar/planning/planner.hpp"
#include "apfstar/registry/planners.hpp"
#include "apfstar/trajectory/shortening.hpp"
#include "test_support.hpp"
#include "trajectory/trajectory_fixtures.hpp"

namespace apfstar {
namespace {

using test::error_of;

/// A timed path of a seeded zig-zag case.
struct TimedCase {
  test::ZigZagCase c;
  TimedPath timed;
  std::vector<TrajectoryState> samples;
};

TimedCase timed_case(std::mt19937_64& rng, double rate_hz = 250) {
  TimedCase t{test::random_zigzag(rng), {}, {}};
  t.timed = plan_trajectory(*t.c.model, t.c.path);
  t.samples = t.timed.trajectory.sample(rate_hz);
  return t;
}

TEST(TrajectoryCsv, RoundTripsEveryNumberExactly) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < test::scaled(50); ++i) {
    const TimedCase t = timed_case(rng);
    const std::string csv = trajectory_csv(t.samples);
    EXPECT_EQ(csv.rfind("t,q1,q2,q3,q4,q5,q6,v1,v2,v3,v4,v5,v6,a1,a2,a3,a4,a5,a6\n", 0), 0u);
    EXPECT_EQ(csv.find("-0,"), std::string::npos);
    const std::vector<TrajectoryState> back = read_trajectory_csv(csv, "t.csv");
    ASSERT_EQ(back.size(), t.samples.size());
    for (std::size_t k = 0; k < back.size(); ++k) {
      EXPECT_EQ(back[k].time_s, t.samples[k].time_s);
      EXPECT_EQ(back[k].position_rad, t.samples[k].position_rad);
      EXPECT_EQ(back[k].velocity_rad_s, t.samples[k].velocity_rad_s);
      EXPECT_EQ(back[k].acceleration_rad_s2, t.samples[k].acceleration_rad_s2);
    }
  }
}

TEST(TrajectoryCsv, ReaderNamesTheLineAndColumn) {
  const std::string header = "t,q1,q2,q3,q4,q5,q6,v1,v2,v3,v4,v5,v6,a1,a2,a3,a4,a5,a6\n";
  const std::string row = "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n";
  EXPECT_EQ(error_of([] { (void)read_trajectory_csv("q1,q2\n", "t.csv"); }),
            "t.csv: line 1: expected the header "
            "'t,q1,q2,q3,q4,q5,q6,v1,v2,v3,v4,v5,v6,a1,a2,a3,a4,a5,a6'");
  EXPECT_EQ(error_of([&] { (void)read_trajectory_csv(header + "0,1,2\n", "t.csv"); }),
            "t.csv: line 2: expected 19 values, got 3");
  EXPECT_EQ(error_of([&] { (void)read_trajectory_csv(header + "0,0,0,0,0,0,0,0,x,0,0,0,0,0,0,0,0,0,0\n", "t.csv"); }),
            "t.csv: line 2, column v2: 'x' is not a finite number");
  EXPECT_EQ(error_of([&] { (void)read_trajectory_csv(header + row + row, "t.csv"); }),
            "t.csv: line 3, column t: times must increase");
  EXPECT_EQ(error_of([&] { (void)read_trajectory_csv(header, "t.csv"); }), "t.csv: no samples");
}

TEST(JointTrajectoryJson, RoundTripsWithNanosecondTimes) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < test::scaled(50); ++i) {
    const TimedCase t = timed_case(rng, i % 2 ? 250 : 1000);
    const nlohmann::json j = joint_trajectory_json(t.samples, t.c.model->robot());
    // The shape of trajectory_msgs/msg/JointTrajectory.
    ASSERT_TRUE(j.contains("header") && j["header"].contains("stamp") && j["header"].contains("frame_id"));
    ASSERT_EQ(j["joint_names"].size(), 6u);
    EXPECT_EQ(j["joint_names"][0], "joint_1");
    ASSERT_EQ(j["points"].size(), t.samples.size());
    for (const auto& p : j["points"]) {
      for (const char* key : {"positions", "velocities", "accelerations"}) EXPECT_EQ(p[key].size(), 6u);
      EXPECT_TRUE(p["effort"].empty());
      EXPECT_TRUE(p["time_from_start"]["sec"].is_number_integer());
      EXPECT_LT(p["time_from_start"]["nanosec"].get<std::int64_t>(), 1'000'000'000);
    }
    const JointTrajectoryFile back = read_joint_trajectory_json(j.dump(1), "t.json");
    EXPECT_EQ(back.joint_names.size(), 6u);
    EXPECT_EQ(back.joint_names[5], "joint_6");
    ASSERT_EQ(back.points.size(), t.samples.size());
    for (std::size_t k = 0; k < back.points.size(); ++k) {
      EXPECT_NEAR(back.points[k].time_s, t.samples[k].time_s, 0.5e-9 + 1e-15 * t.samples[k].time_s);
      EXPECT_EQ(back.points[k].position_rad, t.samples[k].position_rad);
      EXPECT_EQ(back.points[k].velocity_rad_s, t.samples[k].velocity_rad_s);
      EXPECT_EQ(back.points[k].acceleration_rad_s2, t.samples[k].acceleration_rad_s2);
    }
  }
}

TEST(JointTrajectoryJson, ReaderNamesTheKey) {
  EXPECT_EQ(error_of([] { (void)read_joint_trajectory_json("[", "t.json"); }).rfind("t.json: not JSON", 0), 0u);
  EXPECT_EQ(error_of([] { (void)read_joint_trajectory_json(R"({"joint_names": ["a"]})", "t.json"); }),
            "t.json: joint_names: expected 6 names");
  const std::string names = R"("joint_names": ["a","b","c","d","e","f"])";
  EXPECT_EQ(error_of([&] {
              (void)read_joint_trajectory_json(
                  "{" + names + R"(, "points": [{"positions": [0,0,0,0,0,0], "velocities": [0,0,0,0,0,0],
                  "accelerations": [0,0,0,0,0], "time_from_start": {"sec": 0, "nanosec": 0}}]})",
                  "t.json");
            }),
            "t.json: points[0].accelerations: expected 6 numbers");
  EXPECT_EQ(error_of([&] {
              (void)read_joint_trajectory_json(
                  "{" + names + R"(, "points": [{"positions": [0,0,0,0,0,0], "velocities": [0,0,0,0,0,0],
                  "accelerations": [0,0,0,0,0,0], "time_from_start": {"sec": 0, "nanosec": 1000000000}}]})",
                  "t.json");
            }),
            "t.json: points[0].time_from_start.nanosec: expected an integer in [0, 999999999]");
}

TEST(Rapid, TargetsReReadFromTheModuleReproduceTheCertifiedDecimation) {
  std::mt19937_64 rng(3);
  int decimated = 0;
  for (int i = 0; i < test::scaled(200); ++i) {
    const test::ZigZagCase c = test::random_zigzag(rng);
    // The path `plan` reports: shortened and smoothed (many waypoints on arcs) with the clearance
    // it kept, or the zig-zag (clearance 0).
    const ShortenedPath sp =
        shorten_path(*c.model, c.path, measure_path(*c.model, c.path, Vec3::Zero()), PlannerSettings{});
    const std::vector<Joints>& path = i % 2 ? c.path : sp.path;
    RapidSettings rs;
    rs.clearance_m = i % 2 ? 0.0 : sp.clearance_kept_m;
    const RapidProgram program = rapid_program(*c.model, path, rs);
    const std::string text = rapid_module(program);
    const RapidModuleFile back = read_rapid_module(text, "program.mod");
    EXPECT_EQ(back.module_name, "apfstar_path");
    ASSERT_EQ(back.targets_rad.size(), program.targets.size()) << text;
    for (std::size_t k = 0; k < program.targets.size(); ++k) {
      EXPECT_EQ(back.targets_rad[k], program.targets[k].joints_rad) << i << " target " << k;  // bit for bit
      EXPECT_EQ(back.zones[k], program.targets[k].zone);
      EXPECT_EQ(back.speeds[k], "v_apfstar");
      // Each target is a waypoint of the path, rounded to 0.0001 deg.
      const Joints& q = path[static_cast<std::size_t>(program.targets[k].waypoint)];
      EXPECT_LE((back.targets_rad[k] - q).cwiseAbs().maxCoeff(), deg_to_rad(0.5e-4) * (1 + 1e-9));
    }
    EXPECT_EQ(program.targets.front().waypoint, 0);
    EXPECT_EQ(program.targets.back().waypoint, static_cast<int>(path.size()) - 1);
    EXPECT_EQ(back.zones.front(), "fine");
    EXPECT_EQ(back.zones.back(), "fine");
    // The straight joint motions between the targets as read are certified, with the clearance.
    MotionCheckSettings keep;
    keep.margin_m = std::max(0.0, rs.clearance_m - 1e-4);  // the clearance less 0.1 mm
    EXPECT_TRUE(check_path(*c.model, back.targets_rad, keep).collision_free) << i;
    EXPECT_LE(program.targets.size(), path.size());
    decimated += program.targets.size() < path.size();
    // Greedy: no target could have been skipped (the motion from the previous target to the next
    // one is not certified).
    for (std::size_t k = 1; k + 1 < program.targets.size(); ++k) {
      MotionCheckSettings m = keep;
      m.margin_m += 2e-5;
      EXPECT_FALSE(check_segment(*c.model, back.targets_rad[k - 1], back.targets_rad[k + 1], m).collision_free);
    }
    if (HasFailure()) return;
  }
  EXPECT_GT(decimated, test::scaled(200) / 2);
}

TEST(Rapid, APathThatHugsItsKeptClearanceExports) {
  // Regression: Table 5's scene 6 keeps the raw path's 9.4 mm, and its shortcut touches that
  // margin; asking the rounded targets' motions for the same margin failed.
  const Problem p = resolve_problem(load_scenario(test::source_path("scenarios/paper-table5-06.yaml")));
  const PlanResult r = plan(p);
  ASSERT_TRUE(r.success());
  const ShortenedPath sp =
      shorten_path(*p.model, r.path, measure_path(*p.model, r.path, p.goal_position_m), p.settings);
  ASSERT_GT(sp.clearance_kept_m, 0.0);
  RapidSettings rs;
  rs.clearance_m = sp.clearance_kept_m;
  const RapidProgram program = rapid_program(*p.model, sp.path, rs);
  MotionCheckSettings keep;
  keep.margin_m = sp.clearance_kept_m - 1e-4;
  std::vector<Joints> targets;
  for (const RapidTarget& t : program.targets) targets.push_back(t.joints_rad);
  EXPECT_TRUE(check_path(*p.model, targets, keep).collision_free);
}

TEST(Rapid, ModuleIsReadableRapid) {
  const CollisionModel model(irb120(), {});
  const std::vector<Joints> path{Joints::Zero(), Joints::Constant(0.2),
                                 (Joints() << -0.5, 0.3, -0.2, 1.0, -1.0, 2.0).finished()};
  RapidSettings rs;
  rs.comments = {"hello"};
  rs.v_tcp_mm_s = 1234.2;
  const std::string text = rapid_module(rapid_program(model, path, rs));
  EXPECT_EQ(text.rfind("MODULE apfstar_path\n    ! hello\n", 0), 0u) << text;
  EXPECT_NE(text.find("CONST speeddata v_apfstar := [1235,500,5000,1000];"), std::string::npos) << text;
  EXPECT_NE(text.find("CONST jointtarget jt_0 := "
                      "[[0.0000,0.0000,0.0000,0.0000,0.0000,0.0000],[9E9,9E9,9E9,9E9,9E9,9E9]];"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("[[-28.6479,17.1887,-11.4592,57.2958,-57.2958,114.5916],[9E9,9E9,9E9,9E9,9E9,9E9]];"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("    PROC main()\n        MoveAbsJ jt_0\\NoEOffs, v_apfstar, fine, tool0;\n"), std::string::npos);
  EXPECT_NE(text.find("MoveAbsJ jt_1\\NoEOffs, v_apfstar, fine, tool0;\n    ENDPROC\nENDMODULE\n"),
            std::string::npos)
      << text;  // no obstacles: one straight motion from start to goal
  rs.zone = "z7";
  EXPECT_EQ(error_of([&] { (void)rapid_program(model, path, rs); }).rfind("rapid: unknown zone 'z7'", 0), 0u);
}

TEST(Rapid, ReaderChecksTheStructure) {
  const std::string t = "CONST jointtarget a := [[0,0,0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]];\n";
  const std::string s = "CONST speeddata v_apfstar := [1,500,5000,1000];\n";
  EXPECT_EQ(error_of([] { (void)read_rapid_module("PROC main()\n", "p.mod"); }),
            "p.mod: line 1: expected 'MODULE name'");
  EXPECT_EQ(error_of([&] { (void)read_rapid_module("MODULE m\n" + t + "PROC main()\nENDPROC\n", "p.mod"); }),
            "p.mod: no ENDMODULE");
  EXPECT_EQ(error_of([&] {
              (void)read_rapid_module("MODULE m\n" + s + "PROC main()\nMoveAbsJ b\\NoEOffs, v_apfstar, fine, tool0;\n",
                                      "p.mod");
            }),
            "p.mod: line 4: MoveAbsJ to 'b', which is not declared");
  EXPECT_EQ(
      error_of([&] {
        (void)read_rapid_module(
            "MODULE m\n" + s + t + "PROC main()\nMoveAbsJ a\\NoEOffs, v_apfstar, z10, tool0;\nENDPROC\nENDMODULE\n",
            "p.mod");
      }),
      "p.mod: the last MoveAbsJ must end at a 'fine' point");
  EXPECT_EQ(error_of([&] {
              (void)read_rapid_module("MODULE m\nCONST jointtarget a := [[0,0,0,0,0,0],[0,9E9,9E9,9E9,9E9,9E9]];\n",
                                      "p.mod");
            }),
            "p.mod: line 2: jointtarget a: external axes must be 9E9 (none)");
}

TEST(ExportFormats, ListsAreParsedStrictly) {
  EXPECT_EQ(parse_export_formats("rapid,trajectory-json", "--export"),
            (std::vector<ExportFormat>{ExportFormat::kRapid, ExportFormat::kTrajectoryJson}));
  EXPECT_EQ(error_of([] { (void)parse_export_formats("rapid,csv", "--export"); }),
            "--export: unknown format 'csv' (formats: rapid, trajectory-csv, trajectory-json)");
  EXPECT_EQ(error_of([] { (void)parse_export_formats("rapid,,", "--export"); }).rfind("--export: empty format", 0), 0u);
  EXPECT_EQ(error_of([] { (void)parse_export_formats("rapid,rapid", "--export"); }), "--export: 'rapid' given twice");
  EXPECT_STREQ(export_file_name(ExportFormat::kRapid), "program.mod");
  EXPECT_STREQ(export_file_name(ExportFormat::kTrajectoryCsv), "trajectory.csv");
  EXPECT_STREQ(export_file_name(ExportFormat::kTrajectoryJson), "trajectory.json");
}

std::string report_error(const std::string& json) {
  const std::string file = test::temp_dir("export_report") + "/r.json";
  std::ofstream(file) << json;
  return error_of([&] { (void)read_plan_report(file); });
}

// Issue #14: a report with "success": "yes" was reported as "success is false".
TEST(PlanReport, SuccessOfTheWrongTypeSaysSo) {
  EXPECT_NE(report_error(R"({"path": [[0,0,0,0,0,0]], "success": "yes"})")
                .find("r.json: success must be true or false, got a string"),
            std::string::npos);
  EXPECT_NE(report_error(R"({"path": [[0,0,0,0,0,0]], "success": 1})")
                .find("r.json: success must be true or false, got a number"),
            std::string::npos);
  EXPECT_NE(report_error(R"({"path": [[0,0,0,0,0,0]], "success": false})").find("r.json: success is false"),
            std::string::npos);
}

// Issue #14: nlohmann-json keeps the last of two equal keys, yaml-cpp the first: the report's
// "success" and its path could be read from different entries.
TEST(PlanReport, DuplicateKeyIsAnErrorNamingTheKeyAndItsLine) {
  EXPECT_NE(report_error("{\"path\": [[0,0,0,0,0,0]],\n \"success\": false,\n \"success\": true}")
                .find("r.json: success (line 3): the key 'success' is given twice (first on line 2)"),
            std::string::npos);
  EXPECT_NE(
      report_error("{\"path\": [[0,0,0,0,0,0]], \"success\": true,\n \"trajectory\": {\"speed_scale\": 1,\n"
                   "  \"speed_scale\": 0.5}}")
          .find("r.json: trajectory.speed_scale (line 3): the key 'speed_scale' is given twice (first on line 2)"),
      std::string::npos);
  EXPECT_EQ(error_of([] {
              (void)read_joint_trajectory_json(R"({"joint_names": [], "points": [{"positions": 1, "positions": 2}]})",
                                               "t.json");
            }),
            "t.json: points[0].positions (line 1): the key 'positions' is given twice (first on line 1); give each "
            "key once");
}

}  // namespace
}  // namespace apfstar
