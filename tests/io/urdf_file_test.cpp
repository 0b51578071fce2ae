// URDF robot files: the shipped IRB120 and its collision YAML, the collision YAML lookup rule,
// fixed joints folded in, the defaults, and one clear InputError per kind of malformed file
// naming the file and the element.
#include "apfstar/io/urdf_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "apfstar/io/robot_file.hpp"
#include "apfstar/io/scenario_file.hpp"
#include "robot/urdf_fixtures.hpp"
#include "test_support.hpp"

namespace apfstar {
namespace {

using test::error_of;
using test::irb120_urdf_with;

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(UrdfFile, TheCollisionYamlIsLookedForBesideTheUrdf) {
  EXPECT_EQ(urdf_collision_file("robots/irb120.urdf"), "robots/irb120.collision.yaml");
  EXPECT_EQ(urdf_collision_file("/a/b.URDF"), "/a/b.collision.yaml");
  EXPECT_EQ(urdf_collision_file("arm"), "arm.collision.yaml");
}

TEST(UrdfFile, Irb120ReadsItsCapsulesFromTheUrdfAndTheRestFromTheYaml) {
  const Robot r = load_robot_file(test::irb120_urdf_path());  // the dispatch by suffix
  ASSERT_TRUE(r.chain.has_value());
  EXPECT_EQ(r.name, "irb120");
  ASSERT_EQ(r.capsules.size(), 3u);
  EXPECT_EQ(r.capsules[0].name, "upper_arm");
  EXPECT_EQ(r.capsules[0].frame, 2);
  EXPECT_NEAR((r.capsules[0].end_m - Vec3(0.27, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(r.capsules[2].name, "wrist");
  EXPECT_EQ(r.capsules[2].frame, 6);
  EXPECT_EQ(r.capsules[2].radius_m, 0.045);
  EXPECT_EQ(r.base_column.name, "base");
  EXPECT_NEAR((r.base_column.end_m - Vec3(0, 0, 0.29)).norm(), 0.0, 1e-15);
  ASSERT_EQ(r.self_collision_pairs.size(), 1u);
  EXPECT_EQ(r.self_collision_pairs[0], (std::array<int, 2>{0, 2}));
  EXPECT_NEAR(r.joints[5].max_acceleration_rad_s2, deg_to_rad(2000), 1e-12);
  // The fixed tool0 joint after joint 6 is folded in as the identity tip.
  EXPECT_TRUE(r.chain->tip.rotation.isIdentity(0.0));
  EXPECT_TRUE(r.chain->tip.origin_m.isZero(0.0));
}

TEST(UrdfFile, WithoutTheYamlTheDefaultsApply) {
  const Robot r = parse_urdf_text(test::slurp(test::irb120_urdf_path()), "irb120.urdf");
  // Self-collision: capsules two or more joints apart and apart at home: the YAML's one pair
  // (forearm and wrist touch at the wrist centre).
  ASSERT_EQ(r.self_collision_pairs.size(), 1u);
  EXPECT_EQ(r.self_collision_pairs[0], (std::array<int, 2>{0, 2}));
  for (const DhJoint& j : r.joints) EXPECT_NEAR(j.max_acceleration_rad_s2, deg_to_rad(720), 1e-12);
}

TEST(UrdfFile, FixedJointsAreFoldedAndCollisionElementsPlacedInTheirFrames) {
  const test::GeneralChain spec = test::general_chain();
  const Robot r = parse_urdf_text(test::general_chain_urdf(spec), "general.urdf");
  ASSERT_EQ(r.capsules.size(), spec.collisions.size() - 1);  // less the base
  const ForwardKinematics fk(r);
  const Joints q = (Joints() << 0.3, -0.4, 0.5, 1.1, -0.7, 2.0).finished();
  const FrameSet f = fk.frames(q);
  const auto links = test::general_chain_link_poses(spec, q);
  std::size_t moving = 0;
  for (const test::UrdfCollisionSpec& c : spec.collisions) {
    // The reference segment: the cylinder's axis in the root frame.
    const Eigen::Isometry3d place =
        links[static_cast<std::size_t>(c.joint)] * test::urdf_pose(c.xyz, c.rpy);
    const double half = c.length < 0 ? 0.0 : 0.5 * c.length;
    const Vec3 a = place * Vec3(0, 0, -half), b = place * Vec3(0, 0, half);
    const LinkCapsule& cap = c.joint == 0 ? r.base_column : r.capsules[moving++];
    EXPECT_EQ(cap.frame, test::general_chain_frame_of(spec, c.joint)) << cap.name;
    EXPECT_LT((f[cap.frame].apply(cap.start_m) - a).norm(), 1e-12) << cap.name;
    EXPECT_LT((f[cap.frame].apply(cap.end_m) - b).norm(), 1e-12) << cap.name;
    EXPECT_EQ(cap.radius_m, c.radius);
  }
}

TEST(UrdfFile, TheScenarioRobotKeyAcceptsAUrdfRelativeToTheScenario) {
  const std::string dir = test::temp_dir("urdf_scenario");
  std::filesystem::copy_file(test::irb120_urdf_path(), dir + "/arm.urdf");
  std::ofstream(dir + "/s.yaml") << "robot: arm.urdf\nstart: {joints_deg: [0, 0, 0, 0, 0, "
                                    "0]}\ngoal: {joints_deg: [30, 0, 0, 0, 0, 0]}\n";
  const Scenario s = load_scenario(dir + "/s.yaml");
  ASSERT_TRUE(s.robot.chain.has_value());
  EXPECT_EQ(s.robot.capsules.size(), 3u);
  // Without the collision YAML beside the copy: the default accelerations.
  EXPECT_NEAR(s.robot.joints[0].max_acceleration_rad_s2, deg_to_rad(720), 1e-12);
  // A broken URDF is reported through the scenario's robot key.
  std::ofstream(dir + "/arm.urdf") << "<robot name=\"x\"/>";
  const std::string e = error_of([&] { (void)load_scenario(dir + "/s.yaml"); });
  EXPECT_TRUE(contains(e, "robot") && contains(e, "arm.urdf")) << e;
}

struct Malformed {
  const char* label;
  std::string text;
  std::vector<std::string> expected;  ///< parts of the message, besides the file name
};

class UrdfMalformed : public ::testing::TestWithParam<Malformed> {};

TEST_P(UrdfMalformed, OneClearErrorNamingTheFileAndElement) {
  const Malformed& m = GetParam();
  ::testing::internal::CaptureStderr();
  const std::string e = error_of([&] { (void)parse_urdf_text(m.text, "bad.urdf"); });
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(e.rfind("bad.urdf: ", 0), 0u) << e;
  for (const std::string& part : m.expected)
    EXPECT_TRUE(contains(e, part)) << e << "\n(wanted: " << part << ")";
  // urdfdom's console_bridge messages are folded into ours, not printed as well.
  EXPECT_EQ(printed, "");
}

const std::string kJoint3 = R"(<joint name="joint_3" type="revolute">)";

INSTANTIATE_TEST_SUITE_P(
    Classes, UrdfMalformed,
    ::testing::Values(
        Malformed{"NotXml", "this is not XML", {"not a valid URDF"}},
        Malformed{"Empty", "", {"not a valid URDF"}},
        // TinyXML read past the end of a cut UTF-8 sequence (found by the fuzzer).
        Malformed{"CutUtf8", "<robot name=\"a\"><link name=\"\xf0\x9f", {"byte 29", "UTF-8"}},
        Malformed{"Latin1", "<robot name=\"caf\xe9\"/>", {"byte 17", "UTF-8"}},
        Malformed{"Nul", std::string("<robot name=\"a\"/>") + std::string(1, '\0'), {"byte 18", "NUL"}},
        // urdfdom logs what it cannot read through a printf format: "%n" crashed it (urdf_fuzz).
        Malformed{"PercentFormatInAnAttribute",
                  irb120_urdf_with(R"(<origin xyz="0.27 0 0")", R"(<origin xyz="0i%n%s 0 0")"),
                  {"byte ", "a '%' outside a comment"}},
        Malformed{"NoRobotElement", "<?xml version=\"1.0\"?><arm/>", {"not a valid URDF"}},
        Malformed{"UnknownParent",
                  irb120_urdf_with(R"(<parent link="link_2"/>)", R"(<parent link="link_9"/>)"),
                  {"not a valid URDF", "link_9"}},
        Malformed{"Cycle",
                  irb120_urdf_with(R"(<parent link="link_3"/>)", R"(<parent link="link_4"/>)"),
                  {"joint 'joint_4'", "link 'link_4' is its own ancestor"}},  // urdfdom leaked it
        Malformed{"LongCycle",
                  irb120_urdf_with(R"(<parent link="link_1"/>)", R"(<parent link="link_5"/>)"),
                  {"link 'link_2' is its own ancestor"}},
        Malformed{
            "TwoParents",
            irb120_urdf_with(R"(<child link="tool0"/>)", R"(<child link="link_3"/>)"),
            {"joint 'joint_6-tool0'", "link 'link_3' is already the child of joint 'joint_3'"}},
        Malformed{"MissingJoint",
                  irb120_urdf_with(R"(<parent link="link_4"/>)", R"(<parent link="link_3"/>)"),
                  {"link 'link_3'", "branches"}},
        Malformed{"FiveRevoluteJoints",
                  irb120_urdf_with(R"(<joint name="joint_6" type="revolute">)",
                                   R"(<joint name="joint_6" type="fixed">)"),
                  {"<robot>", "5 revolute joints", "base_link", "tool0"}},
        Malformed{"Prismatic",
                  irb120_urdf_with(kJoint3, R"(<joint name="joint_3" type="prismatic">)"),
                  {"joint 'joint_3'", "prismatic"}},
        Malformed{"Continuous",
                  irb120_urdf_with(kJoint3, R"(<joint name="joint_3" type="continuous">)"),
                  {"joint 'joint_3'", "continuous"}},
        Malformed{"Floating",
                  irb120_urdf_with(kJoint3, R"(<joint name="joint_3" type="floating">)"),
                  {"joint 'joint_3'", "floating"}},
        Malformed{"UnknownType",
                  irb120_urdf_with(kJoint3, R"(<joint name="joint_3" type="ball">)"),
                  {"not a valid URDF", "joint_3"}},
        Malformed{"BadNumber",
                  irb120_urdf_with(R"(<origin xyz="0.27 0 0")", R"(<origin xyz="0.27 zero 0")"),
                  {"not a valid URDF"}},
        Malformed{"NanOrigin",
                  irb120_urdf_with(R"(<origin xyz="0.27 0 0")", R"(<origin xyz="0.27 nan 0")"),
                  {"not a valid URDF", "joint [joint_3]", "[nan]"}},  // urdfdom's own check
        Malformed{"InfiniteRpy",
                  irb120_urdf_with(R"(<origin xyz="0.27 0 0" rpy="-1.5707963267948966 0 0"/>)",
                                   R"(<origin xyz="0.27 0 0" rpy="inf 0 0"/>)"),
                  {"not a valid URDF", "joint [joint_3]", "[inf]"}},
        Malformed{"FarOrigin",
                  irb120_urdf_with(R"(<origin xyz="0.27 0 0")", R"(<origin xyz="1e300 0 0")"),
                  {"joint 'joint_3' <origin>", "100 m"}},
        Malformed{"ZeroAxis",
                  irb120_urdf_with(R"(<axis xyz="0 0 1"/>
    <limit lower="-1.9198621771937625")",
                                   R"(<axis xyz="0 0 0"/>
    <limit lower="-1.9198621771937625")"),
                  {"joint 'joint_2' <axis>", "zero"}},
        Malformed{"LimitsReversed",
                  irb120_urdf_with(R"(lower="-1.9198621771937625" upper="1.9198621771937625")",
                                   R"(lower="1.9198621771937625" upper="-1.9198621771937625")"),
                  {"joint 'joint_2' <limit>", "lower must be below upper"}},
        Malformed{"NanLimit",
                  irb120_urdf_with(R"(lower="-1.9198621771937625" upper="1.9198621771937625")",
                                   R"(lower="nan" upper="1.9198621771937625")"),
                  {"not a valid URDF", "joint [joint_2]", "nan"}},
        Malformed{"OverflowingNumber",
                  irb120_urdf_with(R"(<origin xyz="0.27 0 0")", R"(<origin xyz="1e999 0 0")"),
                  {"joint"}},
        Malformed{"NoVelocity",
                  irb120_urdf_with(R"(upper="1.9198621771937625" velocity="4.363323129985824")",
                                   R"(upper="1.9198621771937625" velocity="0")"),
                  {"joint 'joint_2' <limit>", "velocity"}},
        // Issue #14: a velocity of 1e-300 rad/s was accepted and made the trajectory endless.
        Malformed{"AbsurdlySmallVelocityIsRefused",
                  irb120_urdf_with(R"(upper="1.9198621771937625" velocity="4.363323129985824")",
                                   R"(upper="1.9198621771937625" velocity="1e-300")"),
                  {"joint 'joint_2' <limit>", "velocity must be between 0.01 and 100 rad/s, got 1e-300"}},
        Malformed{"AbsurdlyLargeVelocityIsRefused",
                  irb120_urdf_with(R"(upper="1.9198621771937625" velocity="4.363323129985824")",
                                   R"(upper="1.9198621771937625" velocity="1e6")"),
                  {"joint 'joint_2' <limit>", "velocity must be between 0.01 and 100 rad/s"}},
        Malformed{"Branching",
                  irb120_urdf_with(R"(<link name="tool0"/>)", R"(<link name="tool0"/>
  <link name="camera"/>
  <joint name="camera_mount" type="fixed"><parent link="link_3"/><child link="camera"/></joint>)"),
                  {"link 'link_3'", "branches", "camera_mount"}},
        Malformed{
            "MeshCollision",
            irb120_urdf_with(R"(<geometry><cylinder radius="0.055" length="0.302"/></geometry>)",
                             R"(<geometry><mesh filename="forearm.stl"/></geometry>)"),
            {"link 'link_3' <collision>", "mesh", "collision YAML"}},
        Malformed{"NegativeRadius",
                  irb120_urdf_with(R"(<cylinder radius="0.055" length="0.302"/>)",
                                   R"(<cylinder radius="-0.055" length="0.302"/>)"),
                  {"link 'link_3' <collision>", "radius"}},
        Malformed{"TwoBaseShapes",
                  irb120_urdf_with(R"(<link name="base_link">)", R"(<link name="base_link">
    <collision><geometry><sphere radius="0.1"/></geometry></collision>)"),
                  {"link 'base_link'", "one column"}}),
    [](const ::testing::TestParamInfo<Malformed>& p) { return std::string(p.param.label); });

TEST(UrdfFile, CollisionYamlErrorsNameTheYamlFileAndKey) {
  const std::string xml = test::slurp(test::irb120_urdf_path());
  EXPECT_TRUE(contains(
      error_of([&] { (void)parse_urdf_text(xml, "a.urdf", "capsulez: []\n", "a.collision.yaml"); }),
      "a.collision.yaml"));
  const std::string pairs = error_of([&] {
    (void)parse_urdf_text(xml, "a.urdf", "self_collision: [[upper_arm, elbow]]\n",
                          "a.collision.yaml");
  });
  EXPECT_TRUE(contains(pairs, "a.collision.yaml") && contains(pairs, "elbow")) << pairs;
  const std::string acc = error_of([&] {
    (void)parse_urdf_text(xml, "a.urdf", "max_acceleration_deg_s2: [1, 2, 3]\n",
                          "a.collision.yaml");
  });
  EXPECT_TRUE(contains(acc, "a.collision.yaml") && contains(acc, "max_acceleration_deg_s2")) << acc;
  const std::string negative = error_of([&] {
    (void)parse_urdf_text(xml, "a.urdf", "max_acceleration: [1, 2, 3, 4, 5, -6]\n",
                          "a.collision.yaml");
  });
  EXPECT_TRUE(contains(negative, "positive")) << negative;
}

TEST(UrdfFile, YamlCapsulesReplaceTheUrdfsCollisionElements) {
  // A mesh in the URDF is fine once the YAML gives the capsules.
  const std::string xml =
      irb120_urdf_with(R"(<geometry><cylinder radius="0.055" length="0.302"/></geometry>)",
                       R"(<geometry><mesh filename="forearm.stl"/></geometry>)");
  const Robot r = parse_urdf_text(
      xml, "a.urdf",
      "capsules:\n  - {name: arm, frame: 3, from: [0, 0, 0], to: [0, 0, 0.3], radius: 0.05}\n",
      "a.collision.yaml");
  ASSERT_EQ(r.capsules.size(), 1u);
  EXPECT_EQ(r.capsules[0].name, "arm");
  EXPECT_EQ(r.base_column.radius_m, 0.09);  // still the URDF's base cylinder
}

TEST(UrdfFile, APercentInACommentIsAccepted) {
  const std::string text = test::irb120_urdf_with("<robot ", "<!-- 100 % IRB120 -->\n<robot ");
  const Robot r = parse_urdf_text(text, "comment.urdf");
  EXPECT_EQ(r.capsules.size(), load_urdf_file(test::irb120_urdf_path()).capsules.size());
}

TEST(UrdfFile, AMissingFileIsAnInputError) {
  EXPECT_TRUE(contains(error_of([] { (void)load_robot_file("/nonexistent/arm.urdf"); }),
                       "/nonexistent/arm.urdf"));
}

// Issue #14: a duplicate key in the collision YAML kept its first value silently, and an
// absurd acceleration there was accepted.
TEST(UrdfFile, DuplicateKeyInTheCollisionYamlIsAnError) {
  const std::string xml = test::slurp(test::irb120_urdf_path());
  const std::string e = error_of([&] {
    (void)parse_urdf_text(xml, "a.urdf",
                          "max_acceleration: [1, 2, 3, 4, 5, 6]\nmax_acceleration: [9, 9, 9, 9, 9, 9]\n",
                          "a.collision.yaml");
  });
  EXPECT_TRUE(contains(e, "a.collision.yaml: max_acceleration (line 2): the key 'max_acceleration' is given twice "
                          "(first on line 1)"))
      << e;
}

TEST(UrdfFile, AbsurdAccelerationInTheCollisionYamlIsRefused) {
  const std::string xml = test::slurp(test::irb120_urdf_path());
  const std::string e = error_of([&] {
    (void)parse_urdf_text(xml, "a.urdf", "max_acceleration: [1, 2, 3, 4, 5, 1e-300]\n", "a.collision.yaml");
  });
  EXPECT_TRUE(contains(e, "a.collision.yaml: max_acceleration[5] (line 1): must be between 0.01 and 1000 rad/s^2, "
                          "got 1e-300"))
      << e;
}

}  // namespace
}  // namespace apfstar
