#include "hapf/plan_status.hpp"

#include "hapf/apf_planner.hpp"
#include "hapf/grid_graph.hpp"
#include "hapf/hybrid.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

namespace hapf {
namespace {

// Every named enum: each value has one distinct name, and the name maps back to it.
template <typename E>
void expect_round_trip(std::size_t count) {
  std::set<std::string> seen;
  for (const auto& [value, name] : EnumNames<E>::names) {
    EXPECT_STREQ(to_string(value), name);
    EXPECT_EQ(from_string<E>(name), value);
    seen.insert(name);
  }
  EXPECT_EQ(seen.size(), count);
}

TEST(EnumNames, EveryEnumRoundTrips) {
  expect_round_trip<PlanStatus>(12);
  expect_round_trip<CostModel>(3);
  expect_round_trip<GradientSampling>(2);
  expect_round_trip<HybridPotential>(2);
}

TEST(EnumNames, AnUnknownNameListsTheChoices) {
  try {
    from_string<CostModel>("euclid");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "cost_model must be 'additive', 'length_weighted' or 'trapezoid', got 'euclid'");
  }
  EXPECT_THROW(from_string<PlanStatus>("reached"), std::invalid_argument);  // names are exact
  EXPECT_THROW(from_string<GradientSampling>(""), std::invalid_argument);
}

TEST(PlanStatus, NamesAreThePythonNames) {
  EXPECT_STREQ(to_string(PlanStatus::REACHED), "REACHED");
  EXPECT_STREQ(to_string(PlanStatus::EXPANSION_LIMIT), "EXPANSION_LIMIT");
  EXPECT_STREQ(to_string(GradientSampling::BILINEAR), "bilinear");
  EXPECT_STREQ(to_string(HybridPotential::REPULSIVE), "repulsive");
}

}  // namespace
}  // namespace hapf
