// The hybrid's complete fallback (planning/connect_search.hpp): a bidirectional search over the
// certified motion check, judged by the test fixtures' independent RRT-Connect oracle and a
// dense re-check; and apf-astar falling back to it after its failed escapes.
#include "apfstar/planning/connect_search.hpp"

#include <gtest/gtest.h>

#include <random>

#include "apfstar/planning/planner.hpp"
#include "apfstar/registry/planners.hpp"
#include "planning/planning_fixtures.hpp"

namespace apfstar {
namespace {

TEST(ConnectSearch, SolvesEverySeededHardSceneTheOracleSolvesWithACertifiedPath) {
  std::mt19937_64 rng(1717);
  test::SceneOptions o;
  o.on_path_fraction = 1.0;  // every sphere on the straight motion: the scenes need planning
  int solvable = 0;
  for (int trial = 0; trial < 40 && solvable < 15; ++trial) {
    const Problem p = test::random_scene(rng, o);
    if (check_segment(*p.model, p.start, p.goal).collision_free) continue;
    if (!test::rrt_connect(p, 7, 4000)) continue;
    ++solvable;
    std::mt19937_64 search_rng(static_cast<std::uint64_t>(trial));
    PlanBudget budget(200000, 60.0);
    std::vector<Joints> path = {p.start};
    ASSERT_TRUE(connect_search(*p.model, p.start, p.goal, {}, search_rng, budget, path)) << trial;
    EXPECT_EQ(path.front(), p.start);
    EXPECT_EQ(path.back(), p.goal);
    EXPECT_TRUE(check_path(*p.model, path).collision_free) << trial;
    EXPECT_EQ(test::dense_recheck(*p.model, path), -1) << trial;
    for (std::size_t k = 1; k < path.size(); ++k) {
      EXPECT_LE((path[k] - path[k - 1]).norm(), ConnectSearchSettings{}.step_rad + 1e-12);
    }
  }
  EXPECT_GE(solvable, 10) << "the draw must give hard, solvable scenes";
}

TEST(ConnectSearch, ReturnsFalseAtTheBudgetAndLeavesThePathAloneWhenBoxedIn) {
  const Joints q = Joints::Constant(0.3);
  const Problem cage = test::boxed_in(q, {});
  std::mt19937_64 rng(3);
  PlanBudget budget(2000, 60.0);
  std::vector<Joints> path = {q};
  EXPECT_FALSE(connect_search(*cage.model, q, cage.goal, {}, rng, budget, path));
  EXPECT_EQ(path.size(), 1u);
  EXPECT_TRUE(budget.exhausted());
}

TEST(ConnectSearch, TheHybridFallsBackAfterItsFailedEscapesAndSolvesWhatItFailedWithout) {
  // Seeded hard scenes with a small escape budget, so that escapes fail: every scene solved
  // without the fallback is solved with it, and at least one more is solved only with it.
  std::mt19937_64 rng(99);
  test::SceneOptions o;
  o.on_path_fraction = 1.0;
  o.min_spheres = 4;
  o.max_spheres = 6;
  PlannerSettings s;
  s.name = "apf-astar";
  s.budget.max_iterations = 20000;
  s.astar.max_expansions = 200;
  int only_with = 0, without_only = 0, fell_back = 0;
  for (int trial = 0; trial < 30; ++trial) {
    Problem p = test::random_scene(rng, o, s);
    if (check_segment(*p.model, p.start, p.goal).collision_free) continue;
    p.settings.escape.fallback_after_failed_escapes = 0;
    const PlanResult without = plan(p);
    p.settings.escape.fallback_after_failed_escapes = 2;
    const PlanResult with = plan(p);
    if (with.success()) {
      EXPECT_EQ(with.path.back(), p.goal);
      EXPECT_TRUE(check_path(*p.model, with.path).collision_free) << trial;
      EXPECT_EQ(test::dense_recheck(*p.model, with.path), -1) << trial;
    }
    if (with.message.find("bidirectional fallback") != std::string::npos) ++fell_back;
    only_with += with.success() && !without.success();
    without_only += without.success() && !with.success();
  }
  EXPECT_EQ(without_only, 0);
  EXPECT_GE(fell_back, 1);
  EXPECT_GE(only_with, 1);
}

}  // namespace
}  // namespace apfstar
