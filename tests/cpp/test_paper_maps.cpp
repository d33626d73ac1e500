#include "hapf/paper_maps.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hapf {
namespace {

TEST(PaperMap, Map1Geometry) {
  const PaperMap m = paper_map(1);
  EXPECT_EQ(m.number, 1);
  EXPECT_EQ(m.grid.rows(), 400);
  EXPECT_EQ(m.grid.cols(), 600);
  EXPECT_EQ(m.start, (Cell{350, 50}));
  EXPECT_EQ(m.goal, (Cell{50, 350}));
  EXPECT_TRUE(m.grid.is_free(m.start));
  EXPECT_TRUE(m.grid.is_free(m.goal));
  const auto& o = m.grid.occupancy();
  // Rectangle rows 299-399 x cols 99-249, inclusive.
  EXPECT_EQ(o(299, 99), 1);
  EXPECT_EQ(o(399, 249), 1);
  EXPECT_EQ(o(298, 99), 0);
  EXPECT_EQ(o(350, 98), 0);
  EXPECT_EQ(o(350, 250), 0);
  // Rectangle rows 149-199 x cols 399-499.
  EXPECT_EQ(o(149, 399), 1);
  EXPECT_EQ(o(199, 499), 1);
  EXPECT_EQ(o(148, 450), 0);
  EXPECT_EQ(o(170, 500), 0);
  // Disc centre (49, 199) radius 50: strict inequality, so (49, 249) is outside.
  EXPECT_EQ(o(49, 199), 1);
  EXPECT_EQ(o(49, 248), 1);
  EXPECT_EQ(o(49, 249), 0);
  EXPECT_EQ(o(0, 199), 1);  // 49^2 < 50^2
  // Disc centre (299, 399) radius 100.
  EXPECT_EQ(o(299, 498), 1);
  EXPECT_EQ(o(299, 499), 0);
  EXPECT_EQ(o(399, 399), 0);  // 100^2 is not < 100^2
  EXPECT_EQ(o(398, 399), 1);
}

TEST(PaperMap, Map1ObstacleCountIsTheUnionOfTheShapes) {
  // Count by brute force over the shape definitions, independently of add_* helpers.
  Index want = 0;
  for (Index r = 0; r < 400; ++r) {
    for (Index c = 0; c < 600; ++c) {
      const bool rect1 = r >= 299 && r <= 399 && c >= 99 && c <= 249;
      const bool rect2 = r >= 149 && r <= 199 && c >= 399 && c <= 499;
      const bool disc1 = (r - 49) * (r - 49) + (c - 199) * (c - 199) < 50 * 50;
      const bool disc2 = (r - 299) * (r - 299) + (c - 399) * (c - 399) < 100 * 100;
      want += (rect1 || rect2 || disc1 || disc2) ? 1 : 0;
    }
  }
  const PaperMap m = paper_map(1);
  EXPECT_EQ(m.grid.size() - m.grid.free_count(), want);
}

TEST(PaperMap, UnknownNumberThrows) {
  EXPECT_THROW(paper_map(0), std::invalid_argument);
  EXPECT_NO_THROW(paper_map(2));
  EXPECT_THROW(paper_map(7), std::invalid_argument);
}

TEST(Shapes, ClippedToTheGrid) {
  OccupancyArray occ = OccupancyArray::Zero(4, 4);
  add_rectangle(occ, -5, 1, 3, 10);
  EXPECT_EQ(occ.cast<int>().sum(), 2);
  add_disc(occ, 0, 0, 2);  // (0,0) (0,1) (1,0) (1,1)
  EXPECT_EQ(occ.cast<int>().sum(), 6);
  add_rectangle(occ, 9, 12, 0, 1);  // entirely off: no effect
  EXPECT_EQ(occ.cast<int>().sum(), 6);
}

}  // namespace
}  // namespace hapf
