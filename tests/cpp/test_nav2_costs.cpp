#include "hapf/nav2_costs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hapf {
namespace {

TEST(Nav2Costs, HandComputedValues) {
  // Distances 0, 1, 2, 3, 4, 12 cells at 0.05 m: 0, 0.05, ..., 0.6 m; inscribed 0.1 m.
  FieldArray d(1, 6);
  d << 0.0, 1.0, 2.0, 3.0, 4.0, 12.0;
  const CostArray c = nav2_inflation(d, 0.05, 0.1);
  EXPECT_EQ(c(0, 0), 254);
  EXPECT_EQ(c(0, 1), 253);
  EXPECT_EQ(c(0, 2), 253);  // 0.1 m <= 0.1 m: inscribed
  EXPECT_EQ(c(0, 3), static_cast<int>(252.0 * std::exp(-10.0 * (0.15 - 0.1))));  // 152
  EXPECT_EQ(c(0, 3), 152);
  EXPECT_EQ(c(0, 4), static_cast<int>(252.0 * std::exp(-10.0 * (0.2 - 0.1))));  // 228 * ... = 92
  EXPECT_EQ(c(0, 4), 92);
  EXPECT_EQ(c(0, 5), 0);  // 0.6 m > 0.55 m: beyond the inflation radius
  const double inf = std::numeric_limits<double>::infinity();
  FieldArray far(1, 1);
  far << inf;  // no obstacle at all
  EXPECT_EQ(nav2_inflation(far, 0.05, 0.1, inf)(0, 0), 0);
}

TEST(Nav2Costs, BadParametersAreNamed) {
  const FieldArray d = FieldArray::Ones(2, 2);
  EXPECT_THROW(nav2_inflation(d, 0.0, 0.1), std::invalid_argument);
  EXPECT_THROW(nav2_inflation(d, 0.05, -0.1), std::invalid_argument);
  EXPECT_THROW(nav2_inflation(d, 0.05, 0.1, -1.0), std::invalid_argument);
  EXPECT_THROW(nav2_inflation(d, 0.05, 0.1, 0.55, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace hapf
