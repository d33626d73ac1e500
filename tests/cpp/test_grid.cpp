#include "hapf/grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hapf {
namespace {

TEST(GridMap, NormalisesOccupancyAndCountsFreeCells) {
  OccupancyArray occ = OccupancyArray::Zero(3, 4);
  occ(0, 1) = 7;
  occ(2, 3) = 255;
  const GridMap grid(occ);
  EXPECT_EQ(grid.rows(), 3);
  EXPECT_EQ(grid.cols(), 4);
  EXPECT_EQ(grid.size(), 12);
  EXPECT_EQ(grid.occupancy()(0, 1), 1);
  EXPECT_EQ(grid.occupancy()(2, 3), 1);
  EXPECT_EQ(grid.free_count(), 10);
}

TEST(GridMap, BoundsAndFreeChecks) {
  OccupancyArray occ = OccupancyArray::Zero(2, 3);
  occ(1, 2) = 1;
  const GridMap grid(occ);
  EXPECT_TRUE(grid.in_bounds({0, 0}));
  EXPECT_TRUE(grid.in_bounds({1, 2}));
  EXPECT_FALSE(grid.in_bounds({2, 0}));
  EXPECT_FALSE(grid.in_bounds({0, 3}));
  EXPECT_FALSE(grid.in_bounds({-1, 0}));
  EXPECT_TRUE(grid.is_free({0, 0}));
  EXPECT_FALSE(grid.is_free({1, 2}));
  EXPECT_FALSE(grid.is_free({5, 5}));
}

TEST(GridMap, WorldConversionIsTheRosMapFrame) {
  const GridMap grid(OccupancyArray::Zero(4, 5), 0.5, -1.0, 2.0);
  const WorldPoint p = grid.cell_to_world({1, 3});
  EXPECT_DOUBLE_EQ(p.x, -1.0 + 3.5 * 0.5);
  EXPECT_DOUBLE_EQ(p.y, 2.0 + 2.5 * 0.5);  // row 1 of 4 is 2.5 cells above the bottom edge
  EXPECT_EQ(grid.world_to_cell(p), (Cell{1, 3}));
  // The origin corner belongs to the bottom row's first cell; the far edges are off the grid.
  EXPECT_EQ(grid.world_to_cell({-1.0, 2.0}), (Cell{3, 0}));
  EXPECT_EQ(grid.world_to_cell({-1.0, 2.0 + 4 * 0.5 - 1e-9}), (Cell{0, 0}));
  EXPECT_THROW(grid.world_to_cell({-1.0, 2.0 + 4 * 0.5}), std::out_of_range);
  EXPECT_THROW(grid.world_to_cell({-1.0, 1.99}), std::out_of_range);
  EXPECT_THROW(grid.world_to_cell({-1.0 + 5 * 0.5, 2.0}), std::out_of_range);
  EXPECT_THROW(grid.world_to_cell({-1.01, 2.0}), std::out_of_range);
  EXPECT_THROW(grid.world_to_cell({1e300, 2.0}), std::out_of_range);
  EXPECT_THROW(grid.world_to_cell({std::nan(""), 2.0}), std::invalid_argument);
  EXPECT_THROW(grid.cell_to_world({4, 0}), std::out_of_range);
}

TEST(GridFrame, EdgeDistanceCountsCellsToTheNearestSide) {
  // 4 rows x 5 cols of 0.5 m from (-1, 2): x in [-1, 1.5], y in [2, 4].
  const GridFrame g{4, 5, 0.5, -1.0, 2.0};
  EXPECT_DOUBLE_EQ(g.edge_distance(-0.5, 3.0), 1.0);   // 0.5 m from the left side
  EXPECT_DOUBLE_EQ(g.edge_distance(0.25, 3.75), 0.5);  // 0.25 m below the top
  EXPECT_DOUBLE_EQ(g.edge_distance(0.25, 3.0), 2.0);   // the middle: 1 m from the bottom and top
  EXPECT_DOUBLE_EQ(g.edge_distance(2.0, 3.0), -1.0);   // 0.5 m off the right side
  // A read within the grid: the distance field, and no more than the edge.
  FieldArray distance = FieldArray::Constant(4, 5, 9.0);
  EXPECT_DOUBLE_EQ(distance_within_grid(distance, g, -0.5, 3.0), 1.0);
  distance(1, 2) = 0.5;
  EXPECT_DOUBLE_EQ(distance_within_grid(distance, g, 0.25, 3.25), 0.5);  // cell (1, 2)
}

TEST(GridMap, RejectsBadConstruction) {
  EXPECT_THROW(GridMap(OccupancyArray(0, 3)), std::invalid_argument);
  EXPECT_THROW(GridMap(OccupancyArray::Zero(2, 2), 0.0), std::invalid_argument);
  EXPECT_THROW(GridMap(OccupancyArray::Zero(2, 2), -1.0), std::invalid_argument);
  EXPECT_THROW(GridMap(OccupancyArray::Zero(2, 2), std::nan("")), std::invalid_argument);
  EXPECT_THROW(GridMap(OccupancyArray::Zero(2, 2), 1.0, std::numeric_limits<double>::infinity()),
               std::invalid_argument);
}

TEST(Grid, RequireInBoundsNamesTheArgument) {
  try {
    require_in_bounds(3, 4, {3, 0}, "goal");
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_EQ(std::string(e.what()), "goal (3, 0) is off the 3 x 4 grid");
  }
}

}  // namespace
}  // namespace hapf
