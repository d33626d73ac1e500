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

TEST(Budget, TheClockIsReadEveryPeriodOnly) {
  const Budget timed = Budget::expansions(0, 1e-9);
  std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(timed.exhausted(0), PlanStatus::TIME_LIMIT);
  EXPECT_EQ(timed.exhausted(2048), PlanStatus::TIME_LIMIT);
  EXPECT_FALSE(timed.exhausted(1));     // between two readings of the clock
  EXPECT_FALSE(timed.exhausted(1023));
  const Budget steps = Budget::steps(1000, 1e-9);
  std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(steps.exhausted(64), PlanStatus::TIME_LIMIT);
  EXPECT_FALSE(steps.exhausted(65));
  // The work limit is checked before the clock.
  EXPECT_EQ(Budget::steps(0, 1e-9).exhausted(0), PlanStatus::MAX_ITERATIONS);
  EXPECT_FALSE(Budget::steps(10, 3600.0).exhausted(0));
}

}  // namespace
}  // namespace hapf
