#include "hapf/configuration_space.hpp"
#include "hapf/motion_guard.hpp"
#include "hapf/obstacle_motion.hpp"
#include "hapf/repulsion.hpp"
#include "hapf/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace hapf {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Scene, ASweepFindsACornerThatHitsMidStep) {
  // A wall cell at x in [0.9, 1.0], y in [0.9, 1.0] of a 2 x 2 m grid of 0.1 m cells. A
  // 0.8 x 0.2 robot at (0.5, 0.5) facing +x turns a quarter turn in place: its nose
  // sweeps through the cell at 45 degrees, yet neither end pose comes nearer than 0.3 m.
  OccupancyArray occ = OccupancyArray::Zero(20, 20);
  occ(10, 9) = 1;
  Scene scene(GridMap(occ, 0.1));
  const Footprint thin = Footprint::polygon({{-0.1, -0.1}, {0.7, -0.1}, {0.7, 0.1}, {-0.1, 0.1}});
  const Pose2 start{0.5, 0.5, 0.0};
  EXPECT_NEAR(scene.clearance(thin, start, 1.0), 0.3, 1e-12);
  EXPECT_GT(scene.clearance(thin, start, 1.0), 0.0);
  const Pose2 end = integrate_arc(start, {0.0, kPi / 2}, 1.0);
  EXPECT_GT(scene.clearance(thin, end, 1.0), 0.0);
  EXPECT_LT(scene.swept_clearance(thin, start, {0.0, kPi / 2}, 1.0, 1.0, 0.025), 0.0);
}

TEST(Scene, ShapesMovingIntoAStandingRobotAreFound) {
  Scene scene(GridMap(OccupancyArray::Zero(40, 40), 0.1));
  const Footprint disc = Footprint::disc(0.2);
  // A disc passes straight through the robot: both its ends are clear of it.
  scene.set_shapes({{3.0, 2.0, 0.1}}, {});
  EXPECT_GT(scene.clearance(disc, {2.0, 2.0, 0.0}, 1.0), 0.0);
  EXPECT_LT(scene.shapes_swept_clearance(disc, {2.0, 2.0, 0.0}, {{1.0, 2.0, 0.1}}, {}, 1.0, 0.025), 0.0);
  EXPECT_THROW(scene.shapes_swept_clearance(disc, {2.0, 2.0, 0.0}, {}, {}, 1.0, 0.025), std::invalid_argument);
}

TEST(Scene, TheRobotAndTheShapesAreCheckedAtCommonInstants) {
  Scene scene(GridMap(OccupancyArray::Zero(40, 40), 0.1));
  const Footprint disc = Footprint::disc(0.1);
  // The robot drives from (1, 2) to (2, 2) in 1 s while a disc of 0.1 m walks from
  // (1.5, 0.5) to (1.5, 2.0): it arrives where the robot was half a second before. The
  // closest they come: |(1 + u, 2) - (1.5, 0.5 + 1.5 u)| at u = 5.5 / 6.5.
  scene.set_shapes({{1.5, 2.0, 0.1}}, {});
  const std::vector<Disc> before = {{1.5, 0.5, 0.1}};
  const double u = 5.5 / 6.5;
  const double closest = std::hypot(u - 0.5, 1.5 - 1.5 * u) - 0.2;
  EXPECT_NEAR(scene.joint_swept_clearance(disc, {1.0, 2.0, 0.0}, {1.0, 0.0}, 1.0, before, {}, 1.0, 0.001),
              closest, 2e-3);
  EXPECT_GT(closest, 0.2);
  // Against where the disc ends, the drive would seem to hit it.
  EXPECT_LT(scene.swept_clearance(disc, {1.0, 2.0, 0.0}, {1.0, 0.0}, 1.0, 1.0, 0.001), 0.0);
  // A disc that walks into the robot's way as it gets there is found.
  scene.set_shapes({{2.0, 2.0, 0.1}}, {});
  EXPECT_LT(scene.joint_swept_clearance(disc, {1.0, 2.0, 0.0}, {1.0, 0.0}, 1.0, {{2.0, 3.0, 0.1}}, {}, 1.0, 0.01),
            0.0);
  EXPECT_THROW(scene.joint_swept_clearance(disc, {1.0, 2.0, 0.0}, {1.0, 0.0}, 1.0, {}, {}, 1.0, 0.01),
               std::invalid_argument);
}

TEST(ObstacleMotion, PatrolsLinearMotionAndBounces) {
  OccupancyArray occ = OccupancyArray::Zero(10, 20);
  for (Index r = 0; r < 10; ++r) occ(r, 19) = 1;  // a wall at x in [1.9, 2.0]
  const GridMap grid(occ, 0.1);
  MovingObstacle patrol;
  patrol.type = MotionType::Patrol;
  patrol.radius = 0.05;
  patrol.x = 0.2;
  patrol.y = 0.5;
  patrol.speed = 1.0;
  patrol.waypoints = {{0.2, 0.5}, {0.5, 0.5}};
  MovingObstacle walker;
  walker.type = MotionType::Linear;
  walker.radius = 0.1;
  walker.x = 1.5;
  walker.y = 0.5;
  walker.vx = 1.0;
  FieldArray distance(10, 20);
  for (Index r = 0; r < 10; ++r) for (Index c = 0; c < 20; ++c) distance(r, c) = std::abs(19.0 - c);
  ObstacleMotion motion(grid, distance, {patrol, walker});
  motion.step(0.1, {});
  // At the first waypoint already: it is reached at once, the leg moves on.
  EXPECT_EQ(motion.obstacles()[0].leg, 1);
  motion.step(0.1, {});
  EXPECT_NEAR(motion.obstacles()[0].x, 0.3, 1e-12);
  // The walker nears the wall until a step would reach it, then turns back.
  double last = motion.obstacles()[1].x;
  bool turned = false;
  for (int k = 0; k < 10; ++k) {
    motion.step(0.1, {});
    const double x = motion.obstacles()[1].x;
    EXPECT_LE(x + 0.1, 1.9 + 1e-9);  // never into the wall
    turned = turned || x < last;
    last = x;
  }
  EXPECT_TRUE(turned);
  EXPECT_LT(motion.obstacles()[1].vx, 0.0);
  EXPECT_THROW(motion.step(0.1, {0.3}), std::invalid_argument);  // no random walk takes a turn
}

TEST(ObstacleMotion, AReplayIsInterpolatedAndPresentOnlyWithinItsTrack) {
  const GridMap grid(OccupancyArray::Zero(10, 20), 0.1);
  MovingObstacle ped;
  ped.type = MotionType::Replay;
  ped.radius = 0.3;
  // Appears at t = 0.2 s at (0, 0), walks to (1, 2) by t = 0.6 s, then to (1, 0) by 1.0 s.
  ped.track = {{0.2, 0.0, 0.0}, {0.6, 1.0, 2.0}, {1.0, 1.0, 0.0}};
  MovingObstacle wall;  // static, always there
  wall.radius = 0.1;
  ObstacleMotion motion(grid, FieldArray::Constant(10, 20, 100.0), {ped, wall});
  std::vector<Disc> discs;
  std::vector<Box> boxes;
  // Before its first sample it is absent, waiting where it will appear.
  EXPECT_FALSE(motion.obstacles()[0].present);
  EXPECT_DOUBLE_EQ(motion.obstacles()[0].x, 0.0);
  motion.shapes(discs, boxes);
  ASSERT_EQ(discs.size(), 1U);
  EXPECT_DOUBLE_EQ(discs[0].radius, 0.1);
  const double expected[][3] = {{0.2, 0.0, 0.0}, {0.4, 0.5, 1.0}, {0.6, 1.0, 2.0}, {0.8, 1.0, 1.0}, {1.0, 1.0, 0.0}};
  for (const auto& [t, x, y] : expected) {
    motion.step(0.2, {});
    ASSERT_NEAR(motion.time(), t, 1e-12);
    EXPECT_TRUE(motion.obstacles()[0].present) << t;
    EXPECT_NEAR(motion.obstacles()[0].x, x, 1e-9) << t;
    EXPECT_NEAR(motion.obstacles()[0].y, y, 1e-9) << t;
    // Within the last segment, its velocity: (0, -2) / 0.4 s.
    if (std::abs(t - 0.8) < 1e-9) EXPECT_NEAR(motion.obstacles()[0].vy, -5.0, 1e-9);
  }
  motion.shapes(discs, boxes);
  EXPECT_EQ(discs.size(), 2U);
  // After its last sample it has left: no shape, no speed, where it left.
  motion.step(0.2, {});
  EXPECT_FALSE(motion.obstacles()[0].present);
  EXPECT_DOUBLE_EQ(motion.obstacles()[0].vy, 0.0);
  EXPECT_DOUBLE_EQ(motion.obstacles()[0].x, 1.0);
  motion.shapes(discs, boxes);
  EXPECT_EQ(discs.size(), 1U);
  // Bad tracks are refused by name.
  MovingObstacle bad = ped;
  bad.track = {{0.5, 0.0, 0.0}, {0.5, 1.0, 0.0}};
  EXPECT_THROW(ObstacleMotion(grid, FieldArray::Constant(10, 20, 100.0), {bad}), std::invalid_argument);
  bad.track.clear();
  EXPECT_THROW(ObstacleMotion(grid, FieldArray::Constant(10, 20, 100.0), {bad}), std::invalid_argument);
  bad.track = {{0.0, std::nan(""), 0.0}};
  EXPECT_THROW(ObstacleMotion(grid, FieldArray::Constant(10, 20, 100.0), {bad}), std::invalid_argument);
}

TEST(ObstacleMotion, AScriptedObstacleMovesOnlyWhereItsCallerPutsIt) {
  const GridMap grid(OccupancyArray::Zero(10, 20), 0.1);
  MovingObstacle walker;
  walker.type = MotionType::Scripted;
  walker.radius = 0.3;
  walker.x = 1.0;
  walker.vx = 5.0;  // a step does not move it: its caller does
  walker.present = false;
  MovingObstacle rock;
  rock.radius = 0.1;
  ObstacleMotion motion(grid, FieldArray::Constant(10, 20, 100.0), {walker, rock});
  motion.step(0.1, {});
  EXPECT_DOUBLE_EQ(motion.obstacles()[0].x, 1.0);
  std::vector<Disc> discs;
  std::vector<Box> boxes;
  motion.shapes(discs, boxes);
  EXPECT_EQ(discs.size(), 1U);  // absent until its caller says
  motion.set_scripted(0, 1.5, 0.5, 1.0, 0.0, true);
  motion.shapes(discs, boxes);
  ASSERT_EQ(discs.size(), 2U);
  EXPECT_DOUBLE_EQ(discs[0].x, 1.5);
  EXPECT_DOUBLE_EQ(discs[0].y, 0.5);
  EXPECT_THROW(motion.set_scripted(1, 0.0, 0.0, 0.0, 0.0, true), std::invalid_argument);  // not scripted
  EXPECT_THROW(motion.set_scripted(2, 0.0, 0.0, 0.0, 0.0, true), std::out_of_range);
  EXPECT_THROW(motion.set_scripted(0, std::nan(""), 0.0, 0.0, 0.0, true), std::invalid_argument);
  EXPECT_DOUBLE_EQ(motion.obstacles()[0].x, 1.5);  // nothing half-applied
}

TEST(ConfigurationSpace, FollowsTheThresholdInABox) {
  FieldArray d(3, 4);
  d << 0, 1, 2, 3, 1, 1.5, 2.5, 3.5, 2, 2.2, 3, 4;
  OccupancyArray cs = configuration_space(d, 2.0);
  EXPECT_EQ(cs.sum(), 6);
  d(0, 3) = 1.0;  // nearer now
  d(2, 0) = 5.0;  // farther
  CellList on, off;
  follow_configuration_space(d, 2.0, {0, 0, 3, 4}, cs, on, off);
  ASSERT_EQ(on.rows(), 1);
  ASSERT_EQ(off.rows(), 1);
  EXPECT_EQ(on(0, 0), 0);
  EXPECT_EQ(on(0, 1), 3);
  EXPECT_EQ(off(0, 0), 2);
  EXPECT_EQ(off(0, 1), 0);
  EXPECT_TRUE((cs == configuration_space(d, 2.0)).all());
  EXPECT_THROW(follow_configuration_space(d, 2.0, {0, 0, 4, 4}, cs, on, off), std::invalid_argument);
}

TEST(MotionGuard, BrakesBeforeAWallAndGoesWhenClear) {
  // A wall across x = 2 m of a 0.1 m grid from x = -2 m; the configuration space within
  // 3 cells of it (and of the grid's edge, a wall too, 3.2 m behind the last robot).
  OccupancyArray occ = OccupancyArray::Zero(20, 60);
  for (Index r = 0; r < 20; ++r) occ(r, 40) = 1;
  const FieldArray d = [&] {
    FieldArray f(20, 60);
    for (Index r = 0; r < 20; ++r) for (Index c = 0; c < 60; ++c) f(r, c) = std::abs(40.0 - c);
    return f;
  }();
  const GridFrame frame{20, 60, 0.1, -2.0, 0.0};
  DiffDriveLimits lim;
  lim.max_speed = 1.0;
  lim.max_accel = 10.0;
  lim.max_decel = 1.0;
  // Far from the wall: the command as asked (within the window).
  const GuardedCommand free = guard_command(d, frame, 3.0, {{0.3, 1.0, 0.0}, {1.0, 0.0}}, {1.0, 0.0}, 0.1, lim);
  EXPECT_DOUBLE_EQ(free.command.v, 1.0);
  // The configuration space starts at x = 1.7 m (3 cells before the wall's cell). From
  // x = 0.6 at 0.5 m/s, 1 m/s would be predicted to x = 1.8 (1.2 s at it), so the guard
  // takes half of it, predicted no farther than 0.95.
  const GuardedCommand near = guard_command(d, frame, 3.0, {{0.6, 1.0, 0.0}, {0.5, 0.0}}, {1.0, 0.0}, 0.1, lim);
  EXPECT_DOUBLE_EQ(near.command.v, 0.5);
  for (const Vec2& p : near.points) EXPECT_LT(p.x, 1.7);
  // Too late to stop (1 m/s at 1.2 m, 1 m/s^2): the slowest the window reaches.
  const GuardedCommand late = guard_command(d, frame, 3.0, {{1.2, 1.0, 0.0}, {1.0, 0.0}}, {1.0, 0.0}, 0.1, lim);
  EXPECT_DOUBLE_EQ(late.command.v, 0.9);
  // Facing away from it, full speed again.
  const GuardedCommand away = guard_command(d, frame, 3.0, {{1.2, 1.0, kPi}, {1.0, 0.0}}, {1.0, 0.0}, 0.1, lim);
  EXPECT_DOUBLE_EQ(away.command.v, 1.0);
}

TEST(MotionGuard, EscapesAMoverThatCameCloseInsteadOfTurningOnTheSpot) {
  // An open 4 x 4 m grid; a mover 0.3 m to the robot's left (its edge 0.15 m from the
  // centre). Asked to turn on the spot, the guard drives away from it instead.
  const FieldArray d = FieldArray::Constant(40, 40, 100.0);
  const GridFrame frame{40, 40, 0.1, 0.0, 0.0};
  DiffDriveLimits lim;
  lim.max_speed = 0.5;
  lim.max_accel = 5.0;
  lim.max_decel = 2.5;
  lim.max_angular_speed = 2.0;
  lim.max_angular_accel = 10.0;
  const std::vector<Disc> movers{{2.0, 2.3, 0.15}};
  const GuardedCommand g = guard_command(d, frame, 3.0, {{2.0, 2.0, 0.0}, {0.0, 0.0}}, {0.0, 2.0},
                                         0.1, lim, nullptr, 10, 0.3, 0.6, &movers);
  ASSERT_FALSE(g.points.empty());
  const double before = std::hypot(2.0 - 2.0, 2.0 - 2.3);
  const Vec2 last = g.points.back();
  EXPECT_GT(std::hypot(last.x - 2.0, last.y - 2.3), before);
  EXPECT_GT(std::abs(g.command.v), 0.0);
  // With no mover, the same request is granted as it is.
  const GuardedCommand free = guard_command(d, frame, 3.0, {{2.0, 2.0, 0.0}, {0.0, 0.0}}, {0.0, 2.0}, 0.1, lim);
  EXPECT_DOUBLE_EQ(free.command.v, 0.0);
  EXPECT_DOUBLE_EQ(free.command.w, 1.0);  // the angular acceleration's reach in one step
}

TEST(Repulsion, CancelsBetweenJambsAndPushesOffALoneWall) {
  // Two walls 1 m apart (a door's jambs) along rows 0 and 20 of a 0.05 m grid.
  OccupancyArray occ = OccupancyArray::Zero(21, 40);
  occ.row(0).setOnes();
  occ.row(20).setOnes();
  const GridFrame frame{21, 40, 0.05, 0.0, 0.0};
  // Centred between them (row 10): no net push.
  const Vec2 mid = summed_repulsion(occ, frame, 1.025, 0.525, 0.1, 0.5, 0.8);
  EXPECT_NEAR(mid.x, 0.0, 1e-12);
  EXPECT_NEAR(mid.y, 0.0, 1e-12);
  // Nearer the lower wall (row 20): pushed up (toward row 0, negative row).
  const Vec2 low = summed_repulsion(occ, frame, 1.025, 0.225, 0.1, 0.5, 0.8);
  EXPECT_LT(low.x, 0.0);
  EXPECT_NEAR(low.y, 0.0, 1e-9);
  EXPECT_LE(std::hypot(low.x, low.y), 0.8);
  // Out of reach of both: nothing.
  const OccupancyArray none = OccupancyArray::Zero(21, 40);
  const Vec2 zero = summed_repulsion(none, frame, 1.0, 0.5, 0.1, 0.5, 0.8);
  EXPECT_EQ(zero.x, 0.0);
  EXPECT_EQ(zero.y, 0.0);
}

}  // namespace
}  // namespace hapf
