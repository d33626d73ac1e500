#include "hapf/reachability.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hapf {
namespace {

TEST(Reachability, WallsAndTheCornerRule) {
  // . # .
  // # . .      (0, 0) touches (1, 1) only diagonally, past two obstacles.
  // . . #
  OccupancyArray occ(3, 3);
  occ << 0, 1, 0, 1, 0, 0, 0, 0, 1;
  const OccupancyArray strict = reachable_cells(occ, {0, 0});
  EXPECT_EQ(strict.cast<int>().sum(), 1);  // only the start
  const OccupancyArray cutting = reachable_cells(occ, {0, 0}, 8, true);
  EXPECT_EQ(cutting.cast<int>().sum(), 6);  // every free cell
  const OccupancyArray four = reachable_cells(occ, {1, 1}, 4);
  EXPECT_EQ(four.cast<int>().sum(), 5);  // all but (0, 0)
  EXPECT_EQ(four(0, 0), 0);
  EXPECT_EQ(reachable_cells(occ, {0, 1}).cast<int>().sum(), 0);  // an obstacle start
  EXPECT_THROW(reachable_cells(occ, {3, 0}), std::out_of_range);
  EXPECT_THROW(reachable_cells(occ, {0, 0}, 6), std::invalid_argument);
}

}  // namespace
}  // namespace hapf
