#include "hapf/budget.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace hapf {
namespace {

TEST(Budget, StepsStopAtTheLimitAndZeroAllowsNone) {
  const Budget three = Budget::steps(3, 0.0);
  for (std::int64_t w = 0; w < 3; ++w) EXPECT_FALSE(three.exhausted(w)) << w;
  EXPECT_EQ(three.exhausted(3), PlanStatus::MAX_ITERATIONS);
  EXPECT_EQ(Budget::steps(0, 0.0).exhausted(0), PlanStatus::MAX_ITERATIONS);
}

TEST(Budget, ExpansionsStopAtTheLimitAndZeroIsUnlimited) {
  const Budget five = Budget::expansions(5, 0.0);
  EXPECT_FALSE(five.exhausted(4));
  EXPECT_EQ(five.exhausted(5), PlanStatus::EXPANSION_LIMIT);
  EXPECT_FALSE(Budget::expansions(0, 0.0).exhausted(std::int64_t{1} << 60));
}

// A clock the test moves by hand.
struct FakeClock {
  std::chrono::steady_clock::time_point t{};
  Clock clock() {
    return [this] { return t; };
  }
  void advance(double seconds) {
    t += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(seconds));
  }
};

TEST(Budget, TheTimeLimitFollowsTheClockAndIsReadEveryPeriodOnly) {
  FakeClock fake;
  const Budget timed = Budget::expansions(0, 2.0, fake.clock());
  EXPECT_FALSE(timed.exhausted(0));
  EXPECT_DOUBLE_EQ(*timed.seconds_left(), 2.0);
  fake.advance(1.5);
  EXPECT_FALSE(timed.exhausted(1024));
  EXPECT_DOUBLE_EQ(*timed.seconds_left(), 0.5);
  fake.advance(0.5);
  EXPECT_FALSE(timed.exhausted(2048));  // at the deadline, not past it
  fake.advance(1e-6);
  EXPECT_EQ(timed.exhausted(0), PlanStatus::TIME_LIMIT);
  EXPECT_EQ(timed.exhausted(2048), PlanStatus::TIME_LIMIT);
  EXPECT_FALSE(timed.exhausted(1));  // between two readings of the clock
  EXPECT_FALSE(timed.exhausted(1023));
  EXPECT_DOUBLE_EQ(*timed.seconds_left(), 0.0);
  FakeClock other;
  const Budget steps = Budget::steps(1000, 1.0, other.clock());
  other.advance(2.0);
  EXPECT_EQ(steps.exhausted(64), PlanStatus::TIME_LIMIT);
  EXPECT_FALSE(steps.exhausted(65));
  EXPECT_EQ(steps.exhausted(1000), PlanStatus::MAX_ITERATIONS);
  // The work limit is checked before the clock; no time limit reads no clock.
  EXPECT_EQ(Budget::steps(0, 1.0, other.clock()).exhausted(0), PlanStatus::MAX_ITERATIONS);
  const Budget untimed = Budget::steps(10, 0.0, other.clock());
  other.advance(1e9);
  EXPECT_FALSE(untimed.exhausted(0));
  EXPECT_FALSE(untimed.seconds_left());
}

TEST(Budget, TheSteadyClockIsTheDefault) {
  // An hour's limit is not spent at once; a limit already past (a nanosecond, then a
  // wait on the real clock) is.
  EXPECT_FALSE(Budget::steps(10, 3600.0).exhausted(0));
  const Budget gone = Budget::expansions(0, 1e-9);
  std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(gone.exhausted(0), PlanStatus::TIME_LIMIT);
}

}  // namespace
}  // namespace hapf
