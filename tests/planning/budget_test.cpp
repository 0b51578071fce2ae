// PlanBudget: the iteration count, and a time budget overrun by about one iteration at most,
// whether iterations are cheap or slow. The time budget runs on a fake clock the tests move by
// hand, so each says exactly at which iteration the budget trips, however loaded the machine.
#include "apfstar/planning/budget.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace apfstar {
namespace {

/// A clock in whole microseconds that moves only when the test says so, and counts its reads.
struct FakeClock {
  std::int64_t now_us = 0;
  int reads = 0;
  BudgetClock clock() {
    return [this] {
      ++reads;
      return static_cast<double>(now_us) / 1e6;  // exact for whole milliseconds, as the limits below
    };
  }
};

TEST(PlanBudget, CountsIterationsUpToTheLimit) {
  FakeClock t;
  PlanBudget b(100, 60.0, t.clock());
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
/// at the first iteration that would start after 40 ms: the 11th ran from 40 to 44 ms, the 12th
/// is refused. A stride of 32 would have run 32 iterations (128 ms).
TEST(PlanBudget, SlowIterationsStopAtTheFirstIterationPastTheTimeLimit) {
  FakeClock t;
  PlanBudget b(1'000'000'000, 0.04, t.clock());
  int n = 0;
  while (b.spend()) {
    ++n;
    t.now_us += 4000;
  }
  EXPECT_EQ(n, 11);
  EXPECT_TRUE(b.time_spent());
  EXPECT_TRUE(b.exhausted());
  EXPECT_EQ(b.iterations(), 11);
  EXPECT_DOUBLE_EQ(b.elapsed_s(), 0.044);
  EXPECT_FALSE(b.spend());
  EXPECT_EQ(b.iterations(), 11);
}

/// Cheap iterations (1 us each): the stride between clock reads grows to kClockEvery, and the
/// budget still ends within one stride after the limit, never before it.
TEST(PlanBudget, CheapIterationsReadTheClockRarelyAndEndWithinOneStrideOfTheLimit) {
  FakeClock t;
  PlanBudget b(std::int64_t{1} << 62, 0.02, t.clock());
  std::int64_t n = 0;
  while (b.spend()) {
    ++n;
    t.now_us += 1;
  }
  EXPECT_TRUE(b.time_spent());
  EXPECT_GT(n, 20'000);  // 20 ms of 1 us iterations
  EXPECT_LE(n, 20'000 + PlanBudget::kClockEvery);
  // One read at the start, a few while the stride doubles, then one per kClockEvery iterations.
  EXPECT_LE(t.reads, 1 + 8 + n / PlanBudget::kClockEvery);
  EXPECT_GT(b.elapsed_s(), 0.02);
}

/// Iterations that turn slow after cheap ones: noticed at the next clock read (at most one
/// stride later), from then on the clock is read at every iteration, so the budget ends at the
/// first iteration past the limit.
TEST(PlanBudget, IterationsTurningSlowAreNoticedWithinOneStride) {
  FakeClock t;
  PlanBudget b(1'000'000'000, 5.0, t.clock());
  int n = 0;
  int reads_when_slow = 0;
  while (b.spend()) {
    ++n;
    if (n == 1000) reads_when_slow = t.reads;
    t.now_us += n <= 1000 ? 1 : 100'000;  // 1 ms in all, then 100 ms each
  }
  EXPECT_TRUE(b.time_spent());
  // 1 ms + 50 x 100 ms = 5.001 s after iteration 1050: the 1051st is refused.
  EXPECT_EQ(n, 1050);
  // Iterations 1001..1050 and the refused one: at most one stride without a read, then each.
  EXPECT_GE(t.reads - reads_when_slow, 51 - PlanBudget::kClockEvery);
}

/// out_of_time() reads the clock at once (for work between iterations), and from then on the
/// budget is spent.
TEST(PlanBudget, OutOfTimeReadsTheClockAtOnce) {
  FakeClock t;
  PlanBudget b(1'000'000'000, 0.01, t.clock());
  EXPECT_FALSE(b.out_of_time());
  EXPECT_TRUE(b.spend());
  t.now_us = 10'000;  // exactly the limit: not yet spent
  EXPECT_FALSE(b.out_of_time());
  t.now_us = 10'001;
  EXPECT_TRUE(b.out_of_time());
  EXPECT_TRUE(b.time_spent());
  EXPECT_FALSE(b.spend());
  EXPECT_EQ(b.iterations(), 1);
}

/// Without a clock argument the budget runs on steady_clock: a generous limit is not spent by a
/// few iterations (a behaviour, not a duration: nothing here depends on how fast they run).
TEST(PlanBudget, DefaultsToTheSteadyClock) {
  PlanBudget b(10, 3600.0);
  while (b.spend()) {
  }
  EXPECT_EQ(b.iterations(), 10);
  EXPECT_FALSE(b.time_spent());
  EXPECT_GE(b.elapsed_s(), 0.0);
}

}  // namespace
}  // namespace apfstar
