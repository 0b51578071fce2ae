// Closed-form IK: round trips through forward kinematics, the exact solution sets, the
// position-only rule (the paper's Table 3) and the unreachable-position messages.
#include "apfstar/kinematics/inverse.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>

#include "apfstar/kinematics/inverse_numeric.hpp"
#include "test_support.hpp"

// Counting allocator, to check that ClosedFormIk::solve allocates nothing. Not under
// AddressSanitizer, which provides its own operator new (the test is skipped there).
#if defined(__SANITIZE_ADDRESS__)
#define APFSTAR_COUNT_ALLOCATIONS 0
#else
#define APFSTAR_COUNT_ALLOCATIONS 1
#endif
namespace {
std::atomic<long> g_allocations{0};
}  // namespace
#if APFSTAR_COUNT_ALLOCATIONS
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace apfstar {
namespace {

double rotation_error(const Mat3& a, const Mat3& b) { return (a - b).norm(); }

/// Largest |difference| over the joints: the test's notion of "the same configuration".
double joint_distance_inf(const Joints& a, const Joints& b) { return (a - b).cwiseAbs().maxCoeff(); }

/// The IRB120's elbow angle offset phi = atan2(-sin(alpha3) d4, a3): beta = q3 + phi.
double elbow_beta(const Robot& r, const Joints& q) {
  const double phi = std::atan2(-std::sin(r.joints[2].alpha_rad) * r.joints[3].d_m, r.joints[2].a_m);
  return q[2] + r.joints[2].offset_rad + phi;
}

/// How many of q + 2 pi k lie within joint i's limits (an independent count of the copies).
int copies_in_limits(const Robot& r, int i, double q) {
  int n = 0;
  for (int k = -5; k <= 5; ++k) {
    const double v = q + 2 * kPi * k;
    if (v >= r.joints[i].min_rad && v <= r.joints[i].max_rad) ++n;
  }
  return n;
}

struct RoundTripStats {
  int cases = 0, wrist_singular = 0, shoulder_singular = 0, elbow_singular = 0;
  double worst_recovery = 0, worst_position = 0, worst_rotation = 0;
};

/// FK -> closed-form IK -> the original is among the solutions, every solution reproduces the
/// pose. Configurations near a singularity (|sin q5| < 1e-5, |sin beta| < 1e-5, or the wrist
/// centre within 1e-5 m of joint 1's axis) are counted and only checked for the pose: there the
/// input's rounding (1e-16) is amplified by 1/|sin| (measured: |sin beta| = 1.9e-6 recovers q3
/// to 2.9e-10 rad), and exactly at them a joint is set by convention.
void round_trip(const Robot& robot, int cases, std::uint64_t seed, RoundTripStats& st) {
  const ForwardKinematics fk(robot);
  const auto ik = ClosedFormIk::create(robot);
  ASSERT_TRUE(ik.has_value());
  std::mt19937_64 rng(seed);
  IkSolutionSet set;
  FrameSet frames;
  for (int t = 0; t < cases; ++t) {
    const Joints q = test::random_joints(robot, rng);
    fk.frames(q, frames);
    const Frame pose = frames[kDof];
    ik->solve(pose, set);
    ++st.cases;
    EXPECT_FALSE(set.truncated);
    ASSERT_GT(set.count, 0) << "case " << t;
    for (int k = 0; k < set.count; ++k) {
      const Joints& s = set.solutions[k];
      ASSERT_TRUE(robot.within_limits(s)) << "case " << t;
      const Frame f = fk.flange(s);
      const double ep = (f.origin_m - pose.origin_m).norm();
      const double er = rotation_error(f.rotation, pose.rotation);
      st.worst_position = std::max(st.worst_position, ep);
      st.worst_rotation = std::max(st.worst_rotation, er);
      ASSERT_LT(ep, 1e-9) << "case " << t << " solution " << k;
      ASSERT_LT(er, 1e-9) << "case " << t << " solution " << k;
    }
    const double s5 = std::fabs(std::sin(q[4] + robot.joints[4].offset_rad));
    const Vec3 wc = frames[4].origin_m;
    const double rho = std::hypot(wc.x(), wc.y());
    const double sb = std::fabs(std::sin(elbow_beta(robot, q)));
    const bool wrist = s5 < 1e-5, shoulder = rho < 1e-5, elbow = sb < 1e-5;
    st.wrist_singular += wrist;
    st.shoulder_singular += shoulder;
    st.elbow_singular += elbow;
    if (wrist || shoulder || elbow) continue;
    double best = 1e9;
    for (int k = 0; k < set.count; ++k) {
      best = std::min(best, joint_distance_inf(set.solutions[k], q));
    }
    st.worst_recovery = std::max(st.worst_recovery, best);
    ASSERT_LT(best, 1e-9) << "case " << t << ": the original is not among " << set.count << " solutions";
  }
}

void report(const char* name, const RoundTripStats& st) {
  std::printf(
      "[ %s ] %d cases; near-singular (skipped for recovery): wrist %d, shoulder %d, elbow %d; "
      "worst recovery %.3g rad, worst FK error %.3g m, %.3g (rotation)\n",
      name, st.cases, st.wrist_singular, st.shoulder_singular, st.elbow_singular, st.worst_recovery, st.worst_position,
      st.worst_rotation);
  ::testing::Test::RecordProperty("cases", st.cases);
  ::testing::Test::RecordProperty("wrist_singular", st.wrist_singular);
  ::testing::Test::RecordProperty("shoulder_singular", st.shoulder_singular);
  ::testing::Test::RecordProperty("elbow_singular", st.elbow_singular);
}

TEST(ClosedFormIk, FastAtan2MatchesTheStandardLibrary) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> e(-40, 40);
  double worst_ulp = 0;
  for (int i = 0; i < test::scaled(1000000); ++i) {
    const double y = std::ldexp(u(rng), e(rng)), x = std::ldexp(u(rng), i % 2 ? e(rng) : 0);
    const double a = ik_detail::atan2_fast(y, x), b = std::atan2(y, x);
    const double ulp = std::nextafter(std::fabs(b), 10.0) - std::fabs(b);
    if (b != 0) worst_ulp = std::max(worst_ulp, std::fabs(a - b) / ulp);
    ASSERT_LE(std::fabs(a - b), 4 * ulp) << "atan2(" << y << ", " << x << ")";
  }
  std::printf("[ atan2 ] worst %.1f ulp\n", worst_ulp);
  const double specials[][2] = {{0, 1}, {0, -1},  {-0.0, -1}, {1, 0},  {-1, 0},      {0, 0},
                                {1, 1}, {-1, -1}, {1, -1},    {-1, 1}, {1e-300, -1}, {3, 1e-300}};
  for (const auto& s : specials) {
    EXPECT_NEAR(ik_detail::atan2_fast(s[0], s[1]), std::atan2(s[0], s[1]), 1e-15) << s[0] << ", " << s[1];
  }
  EXPECT_TRUE(std::isnan(ik_detail::atan2_fast(std::nan(""), 1.0)));
  EXPECT_NEAR(ik_detail::atan2_fast(INFINITY, 1.0), kPi / 2, 1e-15);
}

TEST(ClosedFormIk, Irb120HasAClosedForm) { EXPECT_TRUE(ClosedFormIk::create(irb120())); }

TEST(ClosedFormIk, RejectsRobotsWithoutTheStructure) {
  {
    Robot r = irb120();
    r.joints[3].a_m = 0.01;  // a4 != 0: no spherical wrist
    EXPECT_FALSE(ClosedFormIk::create(r));
  }
  {
    Robot r = irb120();
    r.joints[4].d_m = 0.01;  // d5 != 0
    EXPECT_FALSE(ClosedFormIk::create(r));
  }
  {
    Robot r = irb120();
    r.joints[1].alpha_rad = deg_to_rad(10);  // axes 2 and 3 not parallel
    EXPECT_FALSE(ClosedFormIk::create(r));
  }
  {
    Robot r = irb120();
    r.joints[0].alpha_rad = deg_to_rad(60);  // axes 1 and 2 not orthogonal
    EXPECT_FALSE(ClosedFormIk::create(r));
  }
  {
    Robot r = irb120();
    r.joints[1].a_m = 0.0;  // no upper arm
    EXPECT_FALSE(ClosedFormIk::create(r));
  }
}

TEST(ClosedFormIk, HomeIsAmongTheSolutions) {
  const Robot r = irb120();
  const ForwardKinematics fk(r);
  IkSolutionSet set;
  ClosedFormIk::create(r)->solve(fk.flange(Joints::Zero()), set);
  ASSERT_GT(set.count, 0);
  bool found = false;
  for (int k = 0; k < set.count; ++k) found |= set.solutions[k].norm() < 1e-12;
  EXPECT_TRUE(found);
}

TEST(ClosedFormIk, RoundTripsOnRandomConfigurations) {
  RoundTripStats st;
  round_trip(irb120(), test::scaled(100000), 20240601, st);
  report("irb120", st);
  // Uniform sampling essentially never lands within 1e-6 of a singularity; many would mean
  // the classification (or the sampling) is broken.
  EXPECT_LT(st.wrist_singular + st.shoulder_singular + st.elbow_singular, st.cases / 1000 + 1);
}

TEST(ClosedFormIk, RoundTripsWithOffsetsAndAnotherSignPattern) {
  // The generalisations the closed form allows: a1 != 0, a lateral shoulder offset (d2 + d3),
  // other alpha signs, and an arbitrary flange row (a6, alpha6).
  Robot r = irb120();
  r.joints[0].a_m = 0.05;
  r.joints[0].alpha_rad = deg_to_rad(90);
  r.joints[1].d_m = 0.03;
  r.joints[2].d_m = -0.01;
  r.joints[2].alpha_rad = deg_to_rad(90);
  r.joints[3].alpha_rad = deg_to_rad(-90);
  r.joints[4].alpha_rad = deg_to_rad(90);
  r.joints[5].a_m = 0.02;
  r.joints[5].alpha_rad = deg_to_rad(30);
  r.joints[2].offset_rad = deg_to_rad(20);
  RoundTripStats st;
  round_trip(r, test::scaled(20000), 7, st);
  report("offset robot", st);
}

TEST(ClosedFormIk, SingularConfigurationsFollowTheConvention) {
  const Robot r = irb120();
  const ForwardKinematics fk(r);
  const auto ik = ClosedFormIk::create(r);
  IkSolutionSet set;
  std::mt19937_64 rng(99);
  for (int t = 0; t < test::scaled(2000); ++t) {
    Joints q = test::random_joints(r, rng);
    q[4] = 0.0;  // wrist singularity: axes 4 and 6 aligned
    const Frame pose = fk.flange(q);
    const double q4_ref = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
    ik->solve(pose, set, 0.0, q4_ref);
    ASSERT_GT(set.count, 0);
    bool found_arm = false;
    for (int k = 0; k < set.count; ++k) {
      const Joints& s = set.solutions[k];
      const Frame f = fk.flange(s);
      EXPECT_LT((f.origin_m - pose.origin_m).norm(), 1e-9);
      EXPECT_LT(rotation_error(f.rotation, pose.rotation), 1e-9);
      // The original arm branch meets the singularity (the other arm branches do not): there
      // q4 is the convention's value, q5 exactly 0, and q4 + q6 carries the rotation about the
      // aligned axes 4 and 6.
      if ((s.head<3>() - q.head<3>()).cwiseAbs().maxCoeff() < 1e-9) {
        found_arm = true;
        EXPECT_NEAR(s[3], q4_ref, 1e-15);
        EXPECT_EQ(s[4], 0.0);
        EXPECT_NEAR(std::remainder(s[3] + s[5] - q[3] - q[5], 2 * kPi), 0.0, 1e-9);
      }
    }
    EXPECT_TRUE(found_arm);
  }
  // Wrist centre on joint 1's axis: q1 takes the convention's value (or its +-pi partner).
  // With q3 = 0 the shoulder-to-wrist vector in frame 1 is e^{i theta2} (a2 + a3 + i d4); it is
  // vertical (above the shoulder) for theta2 = -90 deg - atan2(d4, a2 + a3), i.e.
  // q2 = -atan2(0.302, 0.34).
  Joints q = Joints::Zero();
  q[1] = -std::atan2(0.302, 0.34);
  FrameSet f = fk.frames(q);
  ASSERT_LT(std::hypot(f[4].origin_m.x(), f[4].origin_m.y()), 1e-12);
  ik->solve(f[kDof], set, 0.4, 0.0);
  ASSERT_GT(set.count, 0);
  for (int k = 0; k < set.count; ++k) {
    const Joints& s = set.solutions[k];
    EXPECT_TRUE(std::fabs(s[0] - 0.4) < 1e-12 || std::fabs(std::fabs(s[0] - 0.4) - kPi) < 1e-12);
    const Frame g = fk.flange(s);
    EXPECT_LT((g.origin_m - f[kDof].origin_m).norm(), 1e-9);
    EXPECT_LT(rotation_error(g.rotation, f[kDof].rotation), 1e-9);
  }
}

// A pose where all 8 branches are within the limits: q = (-130, 20, -70, 40, 50, 10) deg. The
// exact set is derived independently: numeric IK from many random seeds finds the branches, and
// each branch's 2 pi copies of q6 are counted by hand; the closed form must return exactly that.
TEST(ClosedFormIk, GenericPoseHasEightBranchesTimesTheirCopies) {
  const Robot r = irb120();
  const ForwardKinematics fk(r);
  const auto ik = ClosedFormIk::create(r);
  Joints q;
  q << deg_to_rad(-130), deg_to_rad(20), deg_to_rad(-70), deg_to_rad(40), deg_to_rad(50), deg_to_rad(10);
  const Frame pose = fk.flange(q);
  IkSolutionSet set;
  ik->solve(pose, set);

  // Distinct branches (q6 modulo 2 pi) found by numeric IK.
  std::vector<Joints> branches;
  std::mt19937_64 rng(5);
  NumericIkSettings settings;
  settings.max_iterations = 400;
  for (int t = 0; t < 600 && branches.size() < 8; ++t) {
    const auto s = solve_numeric(r, pose, test::random_joints(r, rng), settings);
    if (!s) continue;
    Joints b = *s;
    b[5] = std::remainder(b[5], 2 * kPi);
    bool known = false;
    for (const Joints& k : branches) known |= joint_distance_inf(k, b) < 1e-6;
    if (!known) branches.push_back(b);
  }
  ASSERT_EQ(branches.size(), 8u) << "numeric IK should find all eight branches";
  int expected = 0;
  for (const Joints& b : branches) {
    for (int i = 0; i < 5; ++i) EXPECT_EQ(copies_in_limits(r, i, b[i]), 1);
    expected += copies_in_limits(r, 5, b[5]);
  }
  EXPECT_EQ(expected, 20);  // four branches with 3 copies of q6, four with 2
  ASSERT_EQ(set.count, expected);
  // Every closed-form solution is a copy of a numeric branch, and all are distinct.
  for (int k = 0; k < set.count; ++k) {
    Joints s = set.solutions[k];
    s[5] = std::remainder(s[5], 2 * kPi);
    int matches = 0;
    for (const Joints& b : branches) matches += joint_distance_inf(b, s) < 1e-6;
    EXPECT_EQ(matches, 1) << "solution " << k;
    for (int m = 0; m < k; ++m) {
      EXPECT_GT(joint_distance_inf(set.solutions[k], set.solutions[m]), 1e-3);
    }
  }
}

TEST(ClosedFormIk, PosesOutOfReachHaveNoSolutions) {
  const Robot r = irb120();
  const auto ik = ClosedFormIk::create(r);
  IkSolutionSet set;
  for (const Vec3& p : {Vec3(1.0, 0, 0.3), Vec3(0, 0, 1.3), Vec3(0.5, 0.5, 0.0)}) {
    ik->solve(Frame{Mat3::Identity(), p}, set);
    EXPECT_EQ(set.count, 0);
  }
  // Not a number: nothing, rather than garbage.
  ik->solve(Frame{Mat3::Identity(), Vec3(std::nan(""), 0, 0)}, set);
  EXPECT_EQ(set.count, 0);
}

TEST(ClosedFormIk, PosesOutsideTheJointLimitsHaveNoSolutions) {
  // Directly behind the base (azimuth 180 deg) with the tool pointing back: joint 1 would need
  // +-180 deg (limit 165) and the overhead branch cannot point the flange there.
  const Robot r = irb120();
  const auto ik = ClosedFormIk::create(r);
  Mat3 rot;
  rot.col(2) = -Vec3::UnitX();
  rot.col(0) = Vec3::UnitZ();
  rot.col(1) = rot.col(2).cross(rot.col(0));
  IkSolutionSet set;
  ik->solve(Frame{rot, Vec3(-0.45, 0, 0.3)}, set);
  EXPECT_EQ(set.count, 0);
}

TEST(ClosedFormIk, SolveAllocatesNothing) {
  if (!APFSTAR_COUNT_ALLOCATIONS) GTEST_SKIP() << "operator new belongs to AddressSanitizer";
  const Robot r = irb120();
  const ForwardKinematics fk(r);
  const auto ik = ClosedFormIk::create(r);
  std::mt19937_64 rng(3);
  std::vector<Frame> poses;
  for (int i = 0; i < 100; ++i) poses.push_back(fk.flange(test::random_joints(r, rng)));
  IkSolutionSet set;
  int total = 0;
  const long before = g_allocations.load();
  for (const Frame& p : poses) {
    ik->solve(p, set);
    total += set.count;
  }
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_GT(total, 0);
}

// ---------------------------------------------------------------------------------------------
// solve_pose and solve_position

TEST(SolvePose, ClosestToTheReferenceComesFirst) {
  const Robot r = irb120();
  const ForwardKinematics fk(r);
  std::mt19937_64 rng(11);
  for (int t = 0; t < test::scaled(2000); ++t) {
    const Joints q = test::random_joints(r, rng);
    const Joints ref = test::random_joints(r, rng);
    const std::vector<Joints> sols = solve_pose(r, fk.flange(q), ref);
    ASSERT_FALSE(sols.empty());
    for (const Joints& s : sols) EXPECT_LE((sols[0] - ref).norm(), (s - ref).norm());
    for (std::size_t k = 1; k < sols.size(); ++k) {
      EXPECT_LE((sols[k - 1] - ref).norm(), (sols[k] - ref).norm());
    }
  }
}

TEST(SolvePose, NumericFallbackForRobotsWithoutAClosedForm) {
  Robot r = irb120();
  r.joints[3].a_m = 0.01;  // breaks the spherical wrist
  ASSERT_FALSE(ClosedFormIk::create(r));
  const ForwardKinematics fk(r);
  std::mt19937_64 rng(12);
  for (int t = 0; t < test::scaled(50); ++t) {
    const Joints q = test::random_joints(r, rng);
    Joints ref = q;
    for (int i = 0; i < kDof; ++i) ref[i] += std::uniform_real_distribution<double>(-0.1, 0.1)(rng);
    ref = ref.cwiseMax(r.lower_limits()).cwiseMin(r.upper_limits());
    const Frame pose = fk.flange(q);
    const std::vector<Joints> sols = solve_pose(r, pose, ref);
    ASSERT_EQ(sols.size(), 1u);
    const Frame f = fk.flange(sols[0]);
    EXPECT_LT((f.origin_m - pose.origin_m).norm(), 1e-9);
    EXPECT_LT(rotation_error(f.rotation, pose.rotation), 1e-9);
  }
}

void expect_valid_position_solutions(const Robot& r, const Vec3& p, const std::vector<Joints>& s) {
  const ForwardKinematics fk(r);
  for (const Joints& q : s) {
    EXPECT_TRUE(r.within_limits(q));
    EXPECT_LT((fk.flange_position(q) - p).norm(), 1e-9);
  }
}

// The paper's Table 3: start (0, 0.346, 0.46), goals (0.09, -+0.335, 0.297), reference home.
TEST(SolvePosition, PaperTable3Positions) {
  const Robot r = irb120();
  const ForwardKinematics fk(r);
  const Mat3 home_rotation = fk.flange(Joints::Zero()).rotation;  // tool along +x
  const Vec3 points[] = {Vec3(0, 0.346, 0.46), Vec3(0.09, -0.335, 0.297), Vec3(0.09, 0.335, 0.297)};
  // For each point: is the home orientation reachable there? (Closed form with that orientation.)
  const auto ik = ClosedFormIk::create(r);
  for (const Vec3& p : points) {
    SCOPED_TRACE(testing::Message() << "point " << p.transpose());
    const std::vector<Joints> s = solve_position(r, p, Joints::Zero());
    ASSERT_FALSE(s.empty());
    expect_valid_position_solutions(r, p, s);
    IkSolutionSet set;
    ik->solve(Frame{home_rotation, p}, set, 0.0, 0.0);
    // All three points admit the home orientation (the tool pointing along +x), so the first
    // solution keeps it: case 1 of the rule applies to each.
    EXPECT_GT(set.count, 0);
    EXPECT_LT(rotation_error(fk.flange(s[0]).rotation, home_rotation), 1e-9);
    // And it is the closest of those closed-form solutions to home.
    for (int k = 0; k < set.count; ++k) {
      EXPECT_LE(s[0].norm(), set.solutions[k].norm() + 1e-12);
    }
  }
}

TEST(SolvePosition, PreferredSolutionIsTheClosest) {
  const Robot r = irb120();
  const ForwardKinematics fk(r);
  const auto ik = ClosedFormIk::create(r);
  std::mt19937_64 rng(13);
  int case1 = 0, fallback = 0;
  for (int t = 0; t < test::scaled(3000); ++t) {
    const Vec3 p = fk.flange_position(test::random_joints(r, rng));
    const Joints ref = test::random_joints(r, rng);
    const std::vector<Joints> s = solve_position(r, p, ref);
    ASSERT_FALSE(s.empty()) << "a position reached by a configuration within the limits";
    expect_valid_position_solutions(r, p, s);
    // Brute force: against all returned solutions...
    for (const Joints& q : s) EXPECT_LE((s[0] - ref).norm(), (q - ref).norm() + 1e-12);
    // ...and, when the reference orientation is reachable, against the full closed-form set.
    IkSolutionSet set;
    ik->solve(Frame{fk.flange(ref).rotation, p}, set, ref[0], ref[3]);
    if (set.count > 0) {
      ++case1;
      EXPECT_LT(rotation_error(fk.flange(s[0]).rotation, fk.flange(ref).rotation), 1e-9);
      for (int k = 0; k < set.count; ++k) {
        EXPECT_LE((s[0] - ref).norm(), (set.solutions[k] - ref).norm() + 1e-12);
      }
      EXPECT_EQ(static_cast<int>(s.size()), set.count);
    } else {
      ++fallback;
    }
  }
  std::printf("[ solve_position ] reference orientation kept in %d cases, fallback in %d\n", case1, fallback);
  EXPECT_GT(case1, 0);
  EXPECT_GT(fallback, 0);
}

TEST(SolvePosition, ReferenceItselfIsReturnedForItsOwnPosition) {
  const Robot r = irb120();
  const ForwardKinematics fk(r);
  std::mt19937_64 rng(14);
  for (int t = 0; t < test::scaled(1000); ++t) {
    const Joints ref = test::random_joints(r, rng);
    if (std::fabs(std::sin(ref[4])) < 1e-3) continue;
    const std::vector<Joints> s = solve_position(r, fk.flange_position(ref), ref);
    ASSERT_FALSE(s.empty());
    EXPECT_LT((s[0] - ref).norm(), 1e-9);
  }
}

TEST(SolvePosition, UnreachablePositionsGiveNothing) {
  const Robot r = irb120();
  EXPECT_TRUE(solve_position(r, Vec3(0.9, 0.2, 0.3), Joints::Zero()).empty());
  EXPECT_TRUE(solve_position(r, Vec3(0, 0, 1.0), Joints::Zero()).empty());
  EXPECT_TRUE(solve_position(r, Vec3(std::nan(""), 0, 0), Joints::Zero()).empty());
}

TEST(SolvePosition, NumericFallbackForRobotsWithoutAClosedForm) {
  Robot r = irb120();
  r.joints[3].a_m = 0.01;
  const ForwardKinematics fk(r);
  std::mt19937_64 rng(15);
  for (int t = 0; t < test::scaled(50); ++t) {
    const Vec3 p = fk.flange_position(test::random_joints(r, rng));
    const Joints ref = test::random_joints(r, rng);
    const std::vector<Joints> s = solve_position(r, p, ref);
    expect_valid_position_solutions(r, p, s);
  }
}

TEST(DescribeUnreachable, NamesTheNumbers) {
  const Robot r = irb120();
  const std::string far = describe_unreachable(r, Vec3(0.9, 0.2, 0.3));
  // |(0.9, 0.2, 0.3 - 0.29)| = 0.922; reach 0.27 + sqrt(0.07^2 + 0.302^2) + 0.072 = 0.652.
  EXPECT_NE(far.find("(0.900, 0.200, 0.300)"), std::string::npos) << far;
  EXPECT_NE(far.find("0.922 m from the shoulder"), std::string::npos) << far;
  EXPECT_NE(far.find("beyond the arm's reach of 0.652 m"), std::string::npos) << far;

  const std::string up = describe_unreachable(r, Vec3(0, 0, 1.0));
  EXPECT_NE(up.find("0.710 m from the shoulder"), std::string::npos) << up;

  // Behind the base, low and close: within the reach sphere but no configuration in limits.
  const Vec3 behind(-0.25, 0.0, -0.2);
  ASSERT_TRUE(solve_position(r, behind, Joints::Zero()).empty());
  const std::string limits = describe_unreachable(r, behind);
  EXPECT_NE(limits.find("outside the joint limits"), std::string::npos) << limits;
  EXPECT_NE(limits.find("0.550 m from the shoulder"), std::string::npos) << limits;

  const std::string ok = describe_unreachable(r, Vec3(0.374, 0, 0.63));
  EXPECT_NE(ok.find("reachable"), std::string::npos) << ok;

  // A robot with an inner void: a long forearm and a short upper arm, a1 = 0.
  Robot v = irb120();
  v.joints[1].a_m = 0.1;
  v.joints[5].d_m = 0.01;
  const std::string inner = describe_unreachable(v, Vec3(0.05, 0, 0.29));
  EXPECT_NE(inner.find("inside the inner void"), std::string::npos) << inner;
  EXPECT_NE(inner.find("0.050 m from the shoulder"), std::string::npos) << inner;
}

}  // namespace
}  // namespace apfstar
