#include "hapf/footprint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace hapf {
namespace {

constexpr double kPi = 3.14159265358979323846;

Footprint unit_square() { return Footprint::polygon({{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}); }

TEST(Footprint, PolygonsMustBeSimpleAndHoldTheCentre) {
  EXPECT_THROW(Footprint::polygon({{0, 0}, {1, 0}}), std::invalid_argument);
  // A bow tie: its edges cross.
  EXPECT_THROW(Footprint::polygon({{-1, -1}, {1, 1}, {1, -1}, {-1, 1}}), std::invalid_argument);
  // A square beside the centre.
  EXPECT_THROW(Footprint::polygon({{1, 1}, {2, 1}, {2, 2}, {1, 2}}), std::invalid_argument);
  // The centre on an edge is not strictly inside.
  EXPECT_THROW(Footprint::polygon({{0, -1}, {1, -1}, {1, 1}, {0, 1}}), std::invalid_argument);
  EXPECT_THROW(Footprint::disc(0.0), std::invalid_argument);
  const Footprint f = unit_square();
  EXPECT_NEAR(f.radius(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(f.inscribed_radius(), 0.5, 1e-15);
}

TEST(Footprint, ClearanceToABoxAtSeveralHeadings) {
  const Footprint f = unit_square();
  const Box box{2.0, 0.0, 1.0, 1.0};  // x from 1.5 to 2.5
  EXPECT_NEAR(footprint_clearance(f, {0, 0, 0}, box), 1.0, 1e-12);
  // At 45 degrees the corner reaches sqrt(1/2) along x.
  EXPECT_NEAR(footprint_clearance(f, {0, 0, kPi / 4}, box), 1.5 - std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(footprint_clearance(f, {0, 0, kPi / 2}, box), 1.0, 1e-12);
  // Moved to touch and to overlap.
  EXPECT_NEAR(footprint_clearance(f, {1.0, 0, 0}, box), 0.0, 1e-12);
  EXPECT_LT(footprint_clearance(f, {1.2, 0, 0}, box), 0.0);
  // A long thin robot turned: 2 x 0.2, its nose at 1 m forward.
  const Footprint thin = Footprint::polygon({{-1, -0.1}, {1, -0.1}, {1, 0.1}, {-1, 0.1}});
  EXPECT_LT(footprint_clearance(thin, {0.6, 0, 0}, box), 0.0);  // nose at x = 1.6
  EXPECT_NEAR(footprint_clearance(thin, {0.6, 0, kPi / 2}, box), 1.5 - 0.7, 1e-12);
}

TEST(Footprint, ClearanceToADisc) {
  const Footprint f = unit_square();
  EXPECT_NEAR(footprint_clearance(f, {0, 0, 0}, Disc{2.0, 0.0, 0.5}), 1.0, 1e-12);
  EXPECT_NEAR(footprint_clearance(f, {0, 0, kPi / 4}, Disc{2.0, 0.0, 0.5}), 1.5 - std::sqrt(0.5), 1e-12);
  // A disc off the corner: nearest the corner (0.5, 0.5).
  EXPECT_NEAR(footprint_clearance(f, {0, 0, 0}, Disc{1.5, 1.5, 0.1}), std::sqrt(2.0) - 0.1, 1e-12);
  EXPECT_LT(footprint_clearance(f, {0, 0, 0}, Disc{0.0, 0.0, 0.1}), -0.5);  // centre inside
  const Footprint d = Footprint::disc(0.3);
  EXPECT_NEAR(footprint_clearance(d, {0, 0, 1.0}, Disc{1.0, 0.0, 0.2}), 0.5, 1e-12);
  EXPECT_NEAR(footprint_clearance(d, {0, 0, 1.0}, Box{1.0, 0.0, 0.2, 4.0}), 0.6, 1e-12);
}

TEST(Footprint, ClearanceToGridCellsAndTheEdge) {
  // A 10 x 10 map of 0.1 m cells; one occupied cell at row 4, col 7: x in [0.7, 0.8], y in [0.5, 0.6].
  OccupancyArray occ = OccupancyArray::Zero(10, 10);
  occ(4, 7) = 1;
  const GridMap map(occ, 0.1);
  const Footprint f = Footprint::polygon({{-0.1, -0.1}, {0.1, -0.1}, {0.1, 0.1}, {-0.1, 0.1}});
  // At (0.5, 0.55) facing +x the front edge is at x = 0.6: 0.1 m from the cell.
  EXPECT_NEAR(footprint_clearance_to_grid(f, {0.5, 0.55, 0.0}, map, 1.0), 0.1, 1e-12);
  // Turned by 45 degrees the corner reaches x = 0.5 + 0.1414.
  EXPECT_NEAR(footprint_clearance_to_grid(f, {0.5, 0.55, kPi / 4}, map, 1.0), 0.2 - std::sqrt(0.02), 1e-12);
  // Near the map's lower edge (y = 0): the edge is the nearest wall.
  EXPECT_NEAR(footprint_clearance_to_grid(f, {0.3, 0.15, 0.0}, map, 1.0), 0.05, 1e-12);
  // Beyond reach: reach.
  EXPECT_DOUBLE_EQ(footprint_clearance_to_grid(f, {0.3, 0.5, 0.0}, map, 0.01), 0.01);
}

}  // namespace
}  // namespace hapf
