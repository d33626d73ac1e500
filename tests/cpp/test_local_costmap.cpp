#include "hapf/local_costmap.hpp"

#include "hapf/distance_transform.hpp"
#include "local_test_maps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace hapf {
namespace {

TEST(LocalCostmap, CostsAreNav2sInflation) {
  OccupancyArray occ = test_maps::empty(20, 20);
  occ(10, 10) = 1;
  const FieldArray d = distance_transform(occ);
  const GridFrame frame{20, 20, 0.1, 0.0, 0.0};
  LocalCostmapParams params;
  params.inflation_radius = 0.55;
  params.cost_scaling_factor = 3.0;
  const LocalCostmap map(d, frame, Footprint::disc(0.2), params);
  EXPECT_EQ(map.cost_of_distance(0.0), 254.0);
  EXPECT_EQ(map.cost_of_distance(0.2), 253.0);
  EXPECT_DOUBLE_EQ(map.cost_of_distance(0.3), 252.0 * std::exp(-3.0 * 0.1));
  EXPECT_EQ(map.cost_of_distance(0.56), 0.0);
  // The cell (10, 13) is 3 cells = 0.3 m from the obstacle.
  const WorldPoint c = frame.centre(10, 13);
  EXPECT_DOUBLE_EQ(map.obstacle_distance(c.x, c.y), 0.3);
  EXPECT_DOUBLE_EQ(map.cost({c.x, c.y, 0.0}), 252.0 * std::exp(-3.0 * 0.1));
  // Off the map is on an obstacle.
  EXPECT_EQ(map.obstacle_distance(-0.05, 1.0), 0.0);
  EXPECT_TRUE(map.in_collision({-0.05, 1.0, 0.0}));
}

TEST(LocalCostmap, DiscCollidesWithinItsRadiusPlusTheMargin) {
  const OccupancyArray occ = test_maps::random_blobs(30, 30, 12, 5);
  const FieldArray d = distance_transform(occ);
  const GridFrame frame{30, 30, 0.05, 1.0, -2.0};
  const LocalCostmap map(d, frame, Footprint::disc(0.12));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> x(1.0, 2.5), y(-2.0, -0.5), yaw(-3.0, 3.0);
  for (int k = 0; k < 2000; ++k) {
    const Pose2 p{x(rng), y(rng), yaw(rng)};
    const Cell c = frame.cell_of(p.x, p.y);
    EXPECT_EQ(map.in_collision(p), d(c.row, c.col) <= 0.12 / 0.05 + 1.0);
  }
}

TEST(LocalCostmap, PolygonCollisionIsConservativeAndTight) {
  // Against the exact clearance of the true polygon to the occupied squares: an overlap
  // is always a collision, and a clearance beyond 1.5 cells + a diagonal never is.
  const Footprint fp = Footprint::polygon({{-0.205, -0.155}, {-0.205, 0.155}, {0.077, 0.155}, {0.077, -0.155}});
  for (unsigned seed = 0; seed < 4; ++seed) {
    const OccupancyArray occ = test_maps::random_blobs(40, 40, 15, seed);
    const FieldArray d = distance_transform(occ);
    const GridMap grid(occ, 0.05, 0.0, 0.0);
    const LocalCostmap map(d, grid.frame(), fp);
    std::mt19937 rng(seed + 10);
    std::uniform_real_distribution<double> xy(0.3, 1.7), yaw(-3.2, 3.2);
    int overlaps = 0, frees = 0;
    for (int k = 0; k < 3000; ++k) {
      const Pose2 p{xy(rng), xy(rng), yaw(rng)};
      const double clearance = footprint_clearance_to_grid(fp, p, grid, 1.0);
      if (clearance < 0.0) {
        ++overlaps;
        EXPECT_TRUE(map.in_collision(p)) << p.x << " " << p.y << " " << p.yaw;
      } else if (clearance > (1.5 + 0.75) * 0.05) {
        ++frees;
        EXPECT_FALSE(map.in_collision(p)) << p.x << " " << p.y << " " << p.yaw;
      }
    }
    EXPECT_GT(overlaps, 50);
    EXPECT_GT(frees, 50);
  }
}

TEST(LocalCostmap, BadInputThrows) {
  const FieldArray d = FieldArray::Zero(5, 6);
  EXPECT_THROW(LocalCostmap(d, GridFrame{6, 5, 0.1, 0, 0}, Footprint::disc(0.1)), std::invalid_argument);
  LocalCostmapParams bad;
  bad.cost_scaling_factor = 0.0;
  try {
    LocalCostmap(d, GridFrame{5, 6, 0.1, 0, 0}, Footprint::disc(0.1), bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cost_scaling_factor"), std::string::npos);
  }
}

}  // namespace
}  // namespace hapf

namespace hapf {
namespace {

TEST(LocalCostmap, FreeMotionIsFree) {
  // Any motion that moves every point of the footprint less than free_motion stays free.
  const Footprint fp = Footprint::polygon({{-0.21, -0.165}, {-0.21, 0.165}, {0.21, 0.165}, {0.21, -0.165}});
  const OccupancyArray occ = test_maps::random_blobs(80, 80, 30, 9);
  const FieldArray d = distance_transform(occ);
  const LocalCostmap map(d, GridFrame{80, 80, 0.05, 0.0, 0.0}, fp);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> xy(0.5, 3.5), yaw(-3.2, 3.2), unit(0.0, 1.0);
  int moved = 0;
  for (int k = 0; k < 3000; ++k) {
    const Pose2 p{xy(rng), xy(rng), yaw(rng)};
    const double budget = map.free_motion(p);
    if (budget <= 0.0) continue;
    EXPECT_FALSE(map.in_collision(p));
    // Split the budget between travel and turn: v + |w| R = budget, for one second.
    const double share = unit(rng), sign = unit(rng) < 0.5 ? -1.0 : 1.0;
    const Twist2 motion{0.999 * budget * share, sign * 0.999 * budget * (1.0 - share) / fp.radius()};
    for (int j = 1; j <= 20; ++j) {
      const Pose2 q = integrate_arc(p, motion, j / 20.0);
      EXPECT_FALSE(map.in_collision(q)) << budget << " " << share;
    }
    ++moved;
  }
  EXPECT_GT(moved, 500);
}

}  // namespace
}  // namespace hapf

namespace hapf {
namespace {

TEST(LocalCostmap, SlackDecidesCollisionAsInCollisionDoes) {
  const Footprint fp = Footprint::polygon({{-0.205, -0.155}, {-0.205, 0.155}, {0.077, 0.155}, {0.077, -0.155}});
  for (const Footprint& f : {fp, Footprint::disc(0.12)}) {
    const OccupancyArray occ = test_maps::random_blobs(40, 40, 20, 4);
    const FieldArray d = distance_transform(occ);
    const LocalCostmap map(d, GridFrame{40, 40, 0.05, 0.0, 0.0}, f);
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> xy(0.0, 2.0), yaw(-3.2, 3.2);
    int hits = 0;
    for (int k = 0; k < 4000; ++k) {
      const Pose2 p{xy(rng), xy(rng), yaw(rng)};
      EXPECT_EQ(map.slack(p) <= 0.0, map.in_collision(p));
      hits += map.in_collision(p) ? 1 : 0;
    }
    EXPECT_GT(hits, 200);
    EXPECT_LT(hits, 3800);
  }
}

}  // namespace
}  // namespace hapf
