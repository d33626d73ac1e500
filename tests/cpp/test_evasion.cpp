#include "hapf/evasion.hpp"

#include "hapf/distance_transform.hpp"
#include "local_test_maps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hapf {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A 10 m square at 0.05 m a cell, centred on the origin.
const GridFrame kFrame{200, 200, 0.05, -5.0, -5.0};

DiffDriveLimits limits() {
  DiffDriveLimits l;
  l.max_speed = 1.0;
  return l;
}

TEST(MoverGap, HandMadeGapsWithAndWithoutPatience) {
  // The robot stands at the origin; a mover 3 m off walks at it at 1 m/s. Edges 1 m
  // apart after 1 s and touching after 2 s.
  const std::vector<Vec2> points{{0.0, 0.0}, {0.0, 0.0}};
  const std::vector<MovingDisc> movers{{3.0, 0.0, -1.0, 0.0, 0.5}};
  EXPECT_DOUBLE_EQ(mover_gap(points, 1.0, 0.5, movers, 0.0), 0.0);
  // Patience 0.1 m/s adds 0.1 and 0.2: the least is 0.2 at 2 s.
  EXPECT_DOUBLE_EQ(mover_gap(points, 1.0, 0.5, movers, 0.1), 0.2);
  // A robot moving away at the mover's speed keeps its 2 m.
  EXPECT_DOUBLE_EQ(mover_gap({{-1.0, 0.0}, {-2.0, 0.0}}, 1.0, 0.5, movers, 0.0), 2.0);
  EXPECT_EQ(mover_gap(points, 1.0, 0.5, {}, 0.0), std::numeric_limits<double>::infinity());
  // Spread 0.1 m/s grows the mover's radius by 0.1 and 0.2: the gaps 0.9 and -0.2.
  EXPECT_NEAR(mover_gap(points, 1.0, 0.5, movers, 0.0, 0.1), -0.2, 1e-12);
  // Patience as large as the spread cancels it.
  EXPECT_NEAR(mover_gap(points, 1.0, 0.5, movers, 0.1, 0.1), 0.0, 1e-12);
}

TEST(EvadeMovers, TheCommandStandsWithNoMoverNearOrMoving) {
  const FieldArray d = distance_transform(test_maps::empty(200, 200));
  const RobotState s{{0.0, 0.0, 0.0}, {0.5, 0.0}};
  const Twist2 ask{0.5, 0.1};
  const EvasionParams p;
  for (const std::vector<MovingDisc>& movers :
       {std::vector<MovingDisc>{},
        // Walking the same way 3 m ahead, and standing (slower than min_mover_speed) in the way.
        std::vector<MovingDisc>{{3.0, 0.0, 1.0, 0.0, 0.3}},
        std::vector<MovingDisc>{{1.0, 0.1, 0.1, 0.0, 0.3}}}) {
    const EvadedCommand out = evade_movers(d, kFrame, 6.0, s, ask, 0.1, limits(), 0.3, movers, p);
    EXPECT_FALSE(out.evaded);
    const Twist2 clipped = clip_to_window(s, ask, 0.1, limits());
    EXPECT_DOUBLE_EQ(out.command.v, clipped.v);
    EXPECT_DOUBLE_EQ(out.command.w, clipped.w);
    EXPECT_EQ(out.points.size(), 20u);  // 2 s of 0.1 s
  }
}

TEST(EvadeMovers, SwervesFromAHeadOnWalkerAwayFromAWall) {
  // A wall for y > 0.6 m (rows 0..87); the robot drives +x at 0.5 m/s and a walker comes
  // at it along the same line at 1 m/s. Going on, or braking (no reversing), the walker
  // reaches the robot within the horizon; the way out is a swerve to -y.
  OccupancyArray occ = test_maps::empty(200, 200);
  occ.topRows(88).setOnes();
  const FieldArray d = distance_transform(occ);
  const RobotState s{{0.0, 0.0, 0.0}, {0.5, 0.0}};
  const std::vector<MovingDisc> walker{{2.5, 0.0, -1.0, 0.0, 0.3}};
  const double threshold = 0.3 / 0.05;  // the robot's radius in cells
  const EvasionParams p;
  const EvadedCommand ahead = evade_movers(d, kFrame, threshold, s, {0.5, 0.0}, 0.1, limits(), 0.3, {}, p);
  const double straight_gap = mover_gap(ahead.points, 0.1, 0.3, walker, 0.0);
  ASSERT_LT(straight_gap, 0.0);
  const EvadedCommand out = evade_movers(d, kFrame, threshold, s, {0.5, 0.0}, 0.1, limits(), 0.3, walker, p);
  ASSERT_TRUE(out.evaded);
  EXPECT_LT(out.command.w, 0.0);
  EXPECT_LT(out.heading, 0.0);
  // Its gap is the gap of its own roll-out, wider than going on.
  EXPECT_DOUBLE_EQ(out.gap, mover_gap(out.points, 0.1, 0.3, walker, p.patience, p.spread));
  EXPECT_GT(out.gap, straight_gap + 0.3);
  // Its first step is in the window, and its centre keeps out of the configuration space
  // over the horizon.
  const Twist2 clipped = clip_to_window(s, out.command, 0.1, limits());
  EXPECT_DOUBLE_EQ(clipped.v, out.command.v);
  EXPECT_DOUBLE_EQ(clipped.w, out.command.w);
  for (int k = 0; k < 20; ++k) {
    const Cell c = kFrame.cell_of(out.points[static_cast<size_t>(k)].x, out.points[static_cast<size_t>(k)].y);
    EXPECT_GT(d(c.row, c.col), threshold) << "step " << k;
  }
}

TEST(EvadeMovers, TheGridsEdgeIsAWall) {
  // As the wall test, with no wall but the grid's edge 0.6 m to the robot's left (the
  // world's truth takes the edge for a wall): the swerve is to the right, inside the grid.
  const GridFrame frame{200, 200, 0.05, -5.0, -9.4};  // y in [-9.4, 0.6]
  const FieldArray d = distance_transform(test_maps::empty(200, 200));
  const RobotState s{{0.0, 0.0, 0.0}, {0.5, 0.0}};
  const std::vector<MovingDisc> walker{{2.5, 0.0, -1.0, 0.0, 0.3}};
  const double threshold = 0.3 / 0.05;
  const EvadedCommand out = evade_movers(d, frame, threshold, s, {0.5, 0.0}, 0.1, limits(), 0.3,
                                         walker, EvasionParams{});
  ASSERT_TRUE(out.evaded);
  EXPECT_LT(out.heading, 0.0);
  for (const Vec2& p : out.points) EXPECT_GT(frame.edge_distance(p.x, p.y), threshold);
}

TEST(EvadeMovers, APreferredHeadingBreaksASymmetricTie) {
  // Open ground: swerving left and right are mirror images with equal gaps; the last
  // evasion's heading decides, so that the robot does not dither between them.
  const FieldArray d = distance_transform(test_maps::empty(200, 200));
  const RobotState s{{0.0, 0.0, 0.0}, {0.5, 0.0}};
  const std::vector<MovingDisc> walker{{2.5, 0.0, -1.0, 0.0, 0.3}};
  const EvasionParams p;
  const EvadedCommand right = evade_movers(d, kFrame, 6.0, s, {0.5, 0.0}, 0.1, limits(), 0.3, walker, p, -0.5 * kPi);
  const EvadedCommand left = evade_movers(d, kFrame, 6.0, s, {0.5, 0.0}, 0.1, limits(), 0.3, walker, p, 0.5 * kPi);
  ASSERT_TRUE(right.evaded);
  ASSERT_TRUE(left.evaded);
  EXPECT_LT(right.heading, 0.0);
  EXPECT_GT(left.heading, 0.0);
  EXPECT_NEAR(left.heading, -right.heading, 1e-12);
  EXPECT_NEAR(left.command.w, -right.command.w, 1e-12);
  EXPECT_NEAR(left.gap, right.gap, 1e-9);
}

TEST(EvadeMovers, MisuseIsRefused) {
  const FieldArray d = distance_transform(test_maps::empty(200, 200));
  const FieldArray small = distance_transform(test_maps::empty(10, 10));
  const RobotState s{{0.0, 0.0, 0.0}, {0.0, 0.0}};
  const std::vector<MovingDisc> ok{{2.0, 0.0, -1.0, 0.0, 0.3}};
  EXPECT_THROW(evade_movers(small, kFrame, 6.0, s, {0.5, 0.0}, 0.1, limits(), 0.3, ok), std::invalid_argument);
  EXPECT_THROW(evade_movers(d, kFrame, 6.0, s, {0.5, 0.0}, 0.0, limits(), 0.3, ok), std::invalid_argument);
  EXPECT_THROW(evade_movers(d, kFrame, 6.0, s, {0.5, 0.0}, 0.1, limits(), -1.0, ok), std::invalid_argument);
  EXPECT_THROW(evade_movers(d, kFrame, 6.0, s, {0.5, 0.0}, 0.1, limits(), 0.3,
                            {{std::nan(""), 0.0, 0.0, 0.0, 0.3}}),
               std::invalid_argument);
  EvasionParams p;
  p.headings = 1;
  EXPECT_THROW(evade_movers(d, kFrame, 6.0, s, {0.5, 0.0}, 0.1, limits(), 0.3, ok, p), std::invalid_argument);
  p = EvasionParams{};
  p.horizon = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace hapf
