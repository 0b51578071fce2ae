// Joint-space lattice A* (Eqs. 22-23): optimality against Dijkstra on small lattices, the
// weighted bound, termination, budgets, and `astar` as a planner.
#include "apfstar/planning/astar.hpp"

#include <gtest/gtest.h>

#include "apfstar/planning/planner.hpp"
#include "apfstar/registry/planners.hpp"
#include "planning/planning_fixtures.hpp"

namespace apfstar {
namespace {

constexpr double kMu = deg_to_rad(0.5);

Joints deg(double a, double b, double c, double d, double e, double f) {
  Joints q;
  q << a, b, c, d, e, f;
  return q * (kPi / 180.0);
}

AStarSettings lattice(std::array<bool, kDof> active, double weight) {
  AStarSettings s;
  s.step_rad = kMu;
  s.weight = weight;
  s.active = active;
  s.max_expansions = 2'000'000;
  s.connect = {0, 0.0};  // no analytic expansion: the pure lattice search
  return s;
}

struct Search {
  AStarOutcome outcome;
  std::vector<Joints> path;  ///< from first
};

Search run(const CollisionModel& model, const Joints& from, const Joints& to, const AStarSettings& s) {
  PlanBudget budget(100'000'000, 1e9);
  JointAStar astar(model);
  Search r;
  r.path.push_back(from);
  r.outcome = astar.search(from, to, s, budget, r.path);
  return r;
}

double joint_length(const std::vector<Joints>& path) {
  double l = 0;
  for (std::size_t k = 1; k < path.size(); ++k) l += (path[k] - path[k - 1]).norm();
  return l;
}

/// A small scene: a small sphere cutting `cut_m` into the wrist where it passes halfway between
/// `from` and `to`, beside the flange's way (perpendicular to it), so that both ends are clear
/// and the straight motion collides.
struct SmallScene {
  std::shared_ptr<CollisionModel> model;
  Joints from, to;
};

SmallScene small_scene(const Joints& from, const Joints& to, double cut_m = 0.01) {
  const Robot robot = irb120();
  const ForwardKinematics fk(robot);
  const Vec3 mid = fk.flange_position(Joints(0.5 * (from + to)));
  const Vec3 way = fk.flange_position(to) - fk.flange_position(from);
  for (const Vec3& axis : {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, 1, 0)}) {
    const Vec3 n = way.cross(axis);
    if (n.norm() < 1e-6) continue;
    for (const double side : {1.0, -1.0}) {
      for (const double r : {0.02, 0.03, 0.05}) {
        const Sphere s{mid + side * (0.045 + r - cut_m) * n.normalized(), r};
        auto model = std::make_shared<CollisionModel>(robot, std::vector<Sphere>{s});
        if (model->clearance_m(from) > 0.005 && model->clearance_m(to) > 0.005 &&
            !check_segment(*model, from, to).collision_free) {
          return {model, from, to};
        }
      }
    }
  }
  ADD_FAILURE() << "no small scene";
  return {std::make_shared<CollisionModel>(robot, std::vector<Sphere>{}), from, to};
}

TEST(JointAStar, PlainAStarFindsDijkstrasOptimalCostOnATwoJointLattice) {
  // Joint 1 alone goes from start to target, so the lattice's only shortest path is the
  // straight one, which collides: the optimum detours through joint 2.
  const SmallScene sc = small_scene(deg(0, 0, 0, 0, 30, 0), deg(30, 0, 0, 0, 30, 0));
  ASSERT_GT(sc.model->clearance_m(sc.from), 0.0);
  ASSERT_GT(sc.model->clearance_m(sc.to), 0.0);
  ASSERT_FALSE(check_segment(*sc.model, sc.from, sc.to).collision_free);
  const std::array<bool, kDof> two{true, true, false, false, false, false};
  const Search dijkstra = run(*sc.model, sc.from, sc.to, lattice(two, 0.0));
  const Search astar = run(*sc.model, sc.from, sc.to, lattice(two, 1.0));
  ASSERT_EQ(dijkstra.outcome.status, AStarOutcome::Status::kReached);
  ASSERT_EQ(astar.outcome.status, AStarOutcome::Status::kReached);
  EXPECT_NEAR(astar.outcome.cost_rad, dijkstra.outcome.cost_rad, 1e-12);
  EXPECT_GT(dijkstra.outcome.cost_rad, 60 * kMu * (1 + 1e-9));
  EXPECT_LE(astar.outcome.expansions, dijkstra.outcome.expansions);
  EXPECT_NEAR(joint_length(astar.path), astar.outcome.cost_rad, 1e-12);
  EXPECT_TRUE(check_path(*sc.model, astar.path).collision_free);
}

TEST(JointAStar, PlainAStarFindsDijkstrasOptimalCostOnAThreeJointLattice) {
  const SmallScene sc = small_scene(deg(0, 0, 0, 0, 30, 0), deg(8, 8, 8, 0, 30, 0));
  ASSERT_GT(sc.model->clearance_m(sc.from), 0.0);
  ASSERT_GT(sc.model->clearance_m(sc.to), 0.0);
  ASSERT_FALSE(check_segment(*sc.model, sc.from, sc.to).collision_free);
  const std::array<bool, kDof> three{true, true, true, false, false, false};
  const Search dijkstra = run(*sc.model, sc.from, sc.to, lattice(three, 0.0));
  const Search astar = run(*sc.model, sc.from, sc.to, lattice(three, 1.0));
  ASSERT_EQ(dijkstra.outcome.status, AStarOutcome::Status::kReached);
  ASSERT_EQ(astar.outcome.status, AStarOutcome::Status::kReached);
  EXPECT_NEAR(astar.outcome.cost_rad, dijkstra.outcome.cost_rad, 1e-12);
  // Weighted A*: never better than the optimum, never worse than w times it.
  for (const double w : {2.0, 3.0, 10.0}) {
    const Search weighted = run(*sc.model, sc.from, sc.to, lattice(three, w));
    ASSERT_EQ(weighted.outcome.status, AStarOutcome::Status::kReached) << w;
    EXPECT_GE(weighted.outcome.cost_rad, dijkstra.outcome.cost_rad - 1e-12) << w;
    EXPECT_LE(weighted.outcome.cost_rad, w * dijkstra.outcome.cost_rad + 1e-12) << w;
    EXPECT_TRUE(check_path(*sc.model, weighted.path).collision_free) << w;
  }
}

TEST(JointAStar, FullNeighbourhoodMatchesDijkstraAndUsesDiagonalMoves) {
  const Robot robot = irb120();
  const CollisionModel free(robot, {});
  const Joints from = deg(0, 0, 0, 0, 30, 0);
  const Joints to = from + kMu * (Joints() << 4, -6, 8, 0, 0, 0).finished();
  AStarSettings s = lattice({true, true, true, false, false, false}, 1.0);
  s.full_neighbourhood = true;
  const Search astar = run(free, from, to, s);
  s.weight = 0.0;
  const Search dijkstra = run(free, from, to, s);
  // Free-space optimum: 4 moves of 3 joints, 2 of 2 joints, 2 of 1 joint.
  const double optimum = (4 * std::sqrt(3.0) + 2 * std::sqrt(2.0) + 2) * kMu;
  EXPECT_NEAR(dijkstra.outcome.cost_rad, optimum, 1e-12);
  EXPECT_NEAR(astar.outcome.cost_rad, optimum, 1e-12);
}

TEST(JointAStar, AxisMovesInFreeSpaceCostTheL1DistanceLessTheLastDiagonalAndEndAtTheTarget) {
  const CollisionModel free(irb120(), {});
  const Joints from = deg(10, -20, 30, 40, -50, 60);
  const Joints to = from + kMu * (Joints() << 3, -2, 0, 5, 0, -1).finished();
  const Search r = run(free, from, to, lattice({true, true, true, true, true, true}, 1.0));
  ASSERT_EQ(r.outcome.status, AStarOutcome::Status::kReached);
  // The target is a neighbour of every node within one lattice step (a straight segment): the
  // optimum walks the L1 distance (11) less one step on each of the 4 moving joints, then joins
  // diagonally (2 = sqrt(4)).
  EXPECT_NEAR(r.outcome.cost_rad, (11 - 4 + 2) * kMu, 1e-12);
  EXPECT_EQ(r.path.back(), to);
  for (std::size_t k = 1; k + 1 < r.path.size(); ++k) EXPECT_NEAR((r.path[k] - r.path[k - 1]).norm(), kMu, 1e-12);
}

TEST(JointAStar, ATargetOffTheLatticeIsJoinedFromWithinOneStep) {
  const CollisionModel free(irb120(), {});
  const Joints from = Joints::Zero();
  const Joints to = kMu * (Joints() << 7.3, -2.6, 0.4, 0, 0, 0).finished();
  const Search r = run(free, from, to, lattice({true, true, true, true, true, true}, 1.0));
  ASSERT_EQ(r.outcome.status, AStarOutcome::Status::kReached);
  EXPECT_EQ(r.path.back(), to);
  const Joints last = r.path.back() - r.path[r.path.size() - 2];
  EXPECT_LE(last.cwiseAbs().maxCoeff(), kMu * (1 + 1e-9));
}

TEST(JointAStar, ExhaustsAnEnclosedLatticeAndReportsIt) {
  // Only joint 1 may move, and a sphere blocks its way: the one-dimensional lattice ends.
  const Robot robot = irb120();
  const Joints from = deg(0, 0, 0, 0, 0, 0);
  const Joints to = deg(40, 0, 0, 0, 0, 0);
  const ForwardKinematics fk(robot);
  const CollisionModel model(robot, {{fk.flange_position(deg(20, 0, 0, 0, 0, 0)), 0.05}});
  AStarSettings s = lattice({true, false, false, false, false, false}, 1.0);
  s.max_expansions = 100000;
  const Search r = run(model, from, to, s);
  EXPECT_EQ(r.outcome.status, AStarOutcome::Status::kExhausted);
  EXPECT_LT(r.outcome.expansions, 1000);  // the reachable interval of joint 1 only
  EXPECT_EQ(r.path.size(), 1u);           // nothing appended
}

TEST(JointAStar, RespectsItsExpansionLimitAndTheSharedBudget) {
  const SmallScene sc = small_scene(deg(0, 0, 0, 0, 30, 0), deg(30, 20, 0, 0, 30, 0));
  AStarSettings s = lattice({true, true, true, true, true, true}, 1.0);
  s.max_expansions = 5;
  Search r = run(*sc.model, sc.from, sc.to, s);
  EXPECT_EQ(r.outcome.status, AStarOutcome::Status::kExpansionLimit);
  EXPECT_EQ(r.outcome.expansions, 5);
  s.max_expansions = 1000;
  PlanBudget budget(3, 10.0);
  JointAStar astar(*sc.model);
  std::vector<Joints> path{sc.from};
  const AStarOutcome o = astar.search(sc.from, sc.to, s, budget, path);
  EXPECT_EQ(o.status, AStarOutcome::Status::kBudget);
  EXPECT_EQ(budget.iterations(), 3);
  // The partial path to the nearest node is certified and starts next to `from`.
  astar.append_path_to_nearest(path);
  EXPECT_TRUE(check_path(*sc.model, path).collision_free);
}

TEST(JointAStar, AnalyticExpansionEndsTheSearchAtOnceWhenTheStraightSegmentIsFree) {
  const CollisionModel free(irb120(), {});
  AStarSettings s = lattice({true, true, true, true, true, true}, 1.0);
  s.connect = {1, 0.0};
  const Search r = run(free, deg(0, 0, 0, 0, 0, 0), deg(50, 20, -30, 10, 0, 90), s);
  EXPECT_EQ(r.outcome.status, AStarOutcome::Status::kReached);
  EXPECT_EQ(r.outcome.expansions, 1);
  EXPECT_EQ(r.path.size(), 2u);
}

TEST(JointAStar, TheSameSearchGivesTheSamePath) {
  const SmallScene sc = small_scene(deg(0, 0, 0, 0, 30, 0), deg(30, 20, 0, 5, 30, 0));
  const AStarSettings s = lattice({true, true, true, true, true, true}, 10.0);
  const Search a = run(*sc.model, sc.from, sc.to, s);
  const Search b = run(*sc.model, sc.from, sc.to, s);
  ASSERT_EQ(a.outcome.status, AStarOutcome::Status::kReached);
  EXPECT_EQ(a.path, b.path);
  // One workspace reused for a second search gives the same path too.
  PlanBudget budget(1'000'000, 100.0);
  JointAStar astar(*sc.model);
  std::vector<Joints> p1{sc.from}, p2{sc.from};
  (void)astar.search(sc.from, sc.to, s, budget, p1);
  (void)astar.search(sc.from, sc.to, s, budget, p2);
  EXPECT_EQ(p1, a.path);
  EXPECT_EQ(p2, a.path);
}

TEST(AStarPlanner, EndsAtTheGoalConfigurationWithACertifiedPath) {
  const SmallScene sc = small_scene(deg(0, 0, 0, 0, 30, 0), deg(30, 20, 0, 0, 30, 0));
  PlannerSettings s;
  s.name = "astar";
  Problem p = apfstar::make_problem(sc.model, sc.from, sc.to, s);
  const PlanResult r = plan(p);
  EXPECT_EQ(r.status, PlanStatus::kReached) << r.message;
  EXPECT_EQ(r.path.front(), p.start);
  EXPECT_EQ(r.path.back(), p.goal);
  EXPECT_LT(test::target_error(p, r), 1e-9);
  EXPECT_TRUE(check_path(*p.model, r.path).collision_free);
  EXPECT_EQ(r.planner, "astar");
}

}  // namespace
}  // namespace apfstar
