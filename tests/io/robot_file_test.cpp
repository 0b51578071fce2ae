// The robot file format: the shipped IRB120 file equals the built-in model; bad files are named.
#include "apfstar/io/robot_file.hpp"

#include <gtest/gtest.h>

#include "apfstar/core/error.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

void expect_same_robot(const Robot& a, const Robot& b) {
  for (int i = 0; i < kDof; ++i) {
    const DhJoint &x = a.joints[i], &y = b.joints[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_NEAR(x.d_m, y.d_m, 1e-15);
    EXPECT_NEAR(x.a_m, y.a_m, 1e-15);
    EXPECT_NEAR(x.alpha_rad, y.alpha_rad, 1e-15);
    EXPECT_NEAR(x.offset_rad, y.offset_rad, 1e-15);
    EXPECT_NEAR(x.min_rad, y.min_rad, 1e-15);
    EXPECT_NEAR(x.max_rad, y.max_rad, 1e-15);
    EXPECT_DOUBLE_EQ(x.max_velocity_rad_s, y.max_velocity_rad_s);
    EXPECT_DOUBLE_EQ(x.max_acceleration_rad_s2, y.max_acceleration_rad_s2);
  }
  ASSERT_EQ(a.capsules.size(), b.capsules.size());
  for (std::size_t i = 0; i < a.capsules.size(); ++i) {
    EXPECT_EQ(a.capsules[i].name, b.capsules[i].name);
    EXPECT_EQ(a.capsules[i].frame, b.capsules[i].frame);
    EXPECT_EQ(a.capsules[i].start_m, b.capsules[i].start_m);
    EXPECT_EQ(a.capsules[i].end_m, b.capsules[i].end_m);
    EXPECT_EQ(a.capsules[i].radius_m, b.capsules[i].radius_m);
  }
  EXPECT_EQ(a.self_collision_pairs, b.self_collision_pairs);
  EXPECT_EQ(a.base_column.end_m, b.base_column.end_m);
  EXPECT_EQ(a.base_column.radius_m, b.base_column.radius_m);
}

TEST(RobotFile, ShippedIrb120FileEqualsTheBuiltInModel) {
  expect_same_robot(load_robot_file(test::source_path("robots/irb120.yaml")), irb120());
  expect_same_robot(load_robot("irb120"), irb120());
}

std::string error_of(const std::string& text) {
  try {
    (void)parse_robot_text(text, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kJoint = "{d: 0, a: 0.1, alpha_deg: 0, limits_deg: [-90, 90]}";

std::string six_joints(const std::string& first) {
  std::string s = "joints:\n  - " + first + "\n";
  for (int i = 0; i < 5; ++i) s += std::string("  - ") + kJoint + "\n";
  return s;
}

TEST(RobotFile, BadFilesNameTheFileTheKeyAndTheLine) {
  EXPECT_NE(error_of("joints: [1, 2").find("bad.yaml: not valid YAML"), std::string::npos);
  EXPECT_EQ(error_of("name: x\n"), "bad.yaml: (top level) (line 1): missing required key 'joints'");
  EXPECT_NE(error_of("joints: [{d: 0}]\n").find("expected 6 joints, got 1"), std::string::npos);
  const std::string nan_d = error_of(six_joints("{d: .nan, a: 0, alpha_deg: 0, limits_deg: [-1, 1]}"));
  EXPECT_NE(nan_d.find("joints[0].d (line 2): '.nan' is not a finite number"), std::string::npos) << nan_d;
  const std::string typo = error_of(six_joints("{d: 0, a: 0, alpah_deg: 0, limits_deg: [-1, 1]}"));
  EXPECT_NE(typo.find("unknown key 'alpah_deg'"), std::string::npos) << typo;
  const std::string inverted = error_of(six_joints("{d: 0, a: 0, alpha_deg: 0, limits_deg: [1, -1]}"));
  EXPECT_NE(inverted.find("joints[0].limits_deg (line 2): the lower limit must be below"), std::string::npos)
      << inverted;
  const std::string radius =
      error_of(six_joints(kJoint) + "capsules:\n  - {frame: 2, from: [0,0,0], to: [1,0,0], radius: 0}\n");
  EXPECT_NE(radius.find("capsules[0].radius (line 9): must be greater than 0"), std::string::npos) << radius;
  const std::string pair = error_of(six_joints(kJoint) +
                                    "capsules:\n  - {name: a, frame: 2, from: [0,0,0], to: [1,0,0], "
                                    "radius: 0.1}\nself_collision: [[a, b]]\n");
  EXPECT_NE(pair.find("no capsule is named 'b'"), std::string::npos) << pair;
  EXPECT_NE(error_of(six_joints("{d: 0, a: 0, alpha_deg: 0, alpha: 0, limits_deg: [-1, 1]}")).find("not both"),
            std::string::npos);
}

TEST(RobotFile, MissingFileIsAnInputError) {
  try {
    (void)load_robot("/nonexistent/robot.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/robot.yaml: cannot open the file for reading");
  }
}

}  // namespace
}  // namespace apfstar

namespace apfstar {
namespace {

// Found by fuzz/robot_fuzz: a mapping key that is itself a list made yaml-cpp throw past the
// field checks and abort the process.
TEST(RobotFile, RegressionFuzzListAsAMappingKeyIsAnInputError) {
  EXPECT_THROW((void)parse_robot_text("base_column: {from: [0, 0, 0], to: ,[0 0, 0.29], radius: 0.09}\n", "k.yaml"),
               InputError);
  try {
    (void)parse_robot_text("{[1, 2]: 3}\n", "k.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a key must be a plain name"), std::string::npos) << e.what();
  }
}

// Issue #14: a key given twice kept its first value, where other YAML tools take the last.
TEST(RobotFile, DuplicateKeyIsAnErrorNotTheFirstValueWinning) {
  const std::string e = error_of(six_joints("{d: 0, a: 0.1, a: 0.5, alpha_deg: 0, limits_deg: [-90, 90]}"));
  EXPECT_EQ(e, "bad.yaml: joints[0].a (line 2): the key 'a' is given twice (first on line 2); give each key once");
}

// Issue #14: max_acceleration_deg_s2: 1e-300 was accepted, and `plan` then hung on an endless
// trajectory; the rates have a documented range (docs/file-formats.md).
TEST(RobotFile, AbsurdRatesAreRefusedWithTheirRange) {
  const std::string slow =
      error_of(six_joints("{d: 0, a: 0.1, alpha_deg: 0, limits_deg: [-90, 90], max_acceleration_deg_s2: 1e-300}"));
  EXPECT_EQ(slow,
            "bad.yaml: joints[0].max_acceleration_deg_s2 (line 2): must be between 0.572958 and 57295.8 deg/s^2, "
            "got 1e-300");
  const std::string fast =
      error_of(six_joints("{d: 0, a: 0.1, alpha_deg: 0, limits_deg: [-90, 90], max_velocity: 1e9}"));
  EXPECT_EQ(fast, "bad.yaml: joints[0].max_velocity (line 2): must be between 0.01 and 100 rad/s, got 1e+09");
  // The ends of the range are accepted.
  EXPECT_EQ(error_of(six_joints("{d: 0, a: 0.1, alpha_deg: 0, limits_deg: [-90, 90], max_velocity: 100, "
                                "max_acceleration: 0.01}")),
            "(no error)");
}

// Issue #14: a length of 1e160 m made squared distances overflow, switching collision checks off.
TEST(RobotFile, LengthsBeyondARobotCellAreRefused) {
  EXPECT_EQ(error_of(six_joints("{d: 1e160, a: 0.1, alpha_deg: 0, limits_deg: [-90, 90]}")),
            "bad.yaml: joints[0].d (line 2): 1e+160 m is beyond the bound of 1000 m on coordinates and lengths (a "
            "robot cell; docs/file-formats.md)");
  const std::string cap =
      error_of(six_joints(kJoint) + "capsules:\n  - {frame: 2, from: [0, 0, 0], to: [-2e3, 0, 0], radius: 0.1}\n");
  EXPECT_NE(cap.find("capsules[0].to[0] (line 9): -2000 m is beyond the bound of 1000 m"), std::string::npos) << cap;
}

}  // namespace
}  // namespace apfstar
