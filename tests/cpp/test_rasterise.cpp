#include "hapf/rasterise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace hapf {
namespace {

TEST(Rasterise, TheBoundaryRuleDecidesCellsOnTheCircle) {
  // Radius 1 about (2, 2): the four cells at distance exactly 1 are in only when inclusive.
  const CellList in = disc_cells(2.0, 2.0, 1.0, 5, 5, Boundary::Inclusive);
  const CellList out = disc_cells(2.0, 2.0, 1.0, 5, 5, Boundary::Exclusive);
  ASSERT_EQ(in.rows(), 5);
  ASSERT_EQ(out.rows(), 1);
  EXPECT_EQ(out(0, 0), 2);
  EXPECT_EQ(out(0, 1), 2);
  // Row by row: (1, 2), (2, 1), (2, 2), (2, 3), (3, 2).
  const std::int64_t want[5][2] = {{1, 2}, {2, 1}, {2, 2}, {2, 3}, {3, 2}};
  for (Index k = 0; k < 5; ++k) {
    EXPECT_EQ(in(k, 0), want[k][0]);
    EXPECT_EQ(in(k, 1), want[k][1]);
  }
}

TEST(Rasterise, ClipsToTheGridAndFillsInPlace) {
  OccupancyArray occ = OccupancyArray::Zero(3, 3);
  fill_disc(occ, 0.0, 0.0, 1.5, Boundary::Exclusive);  // (0,0), (0,1), (1,0), (1,1)
  EXPECT_EQ(occ.cast<int>().sum(), 4);
  EXPECT_EQ(occ(1, 1), 1);
  EXPECT_EQ(occ(2, 0), 0);
  EXPECT_EQ(disc_cells(-5.0, -5.0, 1.0, 3, 3, Boundary::Inclusive).rows(), 0);
  EXPECT_THROW(disc_cells(1.0, 1.0, 0.0, 3, 3, Boundary::Inclusive), std::invalid_argument);
  EXPECT_THROW(fill_disc(occ, std::nan(""), 1.0, 1.0, Boundary::Inclusive), std::invalid_argument);
}

}  // namespace
}  // namespace hapf
