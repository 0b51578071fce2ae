// PlanBudget: the iteration count, and a time budget overrun by about one iteration at most,
// whether iterations are cheap or slow.
#include "apfstar/planning/budget.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace apfstar {
namespace {

TEST(PlanBudget, CountsIterationsUpToTheLimit) {
  PlanBudget b(100, 60.0);
  int n = 0;
  while (b.spend()) ++n;
  EXPECT_EQ(n, 100);
  EXPECT_EQ(b.iterations(), 100);
  EXPECT_TRUE(b.exhausted());
  EXPECT_FALSE(b.time_spent());
  EXPECT_FALSE(b.spend());
  EXPECT_EQ(b.iterations(), 100);
}

/// Slow iterations (4 ms each): the clock is read at every one of them, so a 40 ms budget ends
/// after about 10 iterations, not after a stride of 32 (128 ms).
TEST(PlanBudget, SlowIterationsStopWithinAboutOneIterationOfTheTimeLimit) {
  PlanBudget b(1'000'000'000, 0.04);
  int n = 0;
  while (b.spend()) {
    ++n;
    std::this_thread::sleep_for(std::chrono::milliseconds(4));
  }
  EXPECT_TRUE(b.time_spent());
  EXPECT_LE(n, 12);  // 10 iterations fill 40 ms; sleeping may take a little longer, never shorter
  EXPECT_GE(n, 2);
}

/// Cheap iterations: the stride grows to kClockEvery and the budget still ends on time.
TEST(PlanBudget, CheapIterationsEndOnTime) {
  PlanBudget b(std::int64_t{1} << 62, 0.02);
  std::int64_t n = 0;
  while (b.spend()) ++n;
  EXPECT_TRUE(b.time_spent());
  EXPECT_GT(n, PlanBudget::kClockEvery);
  EXPECT_GE(b.elapsed_s(), 0.02);
}

}  // namespace
}  // namespace apfstar
