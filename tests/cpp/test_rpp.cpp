#include "hapf/rpp.hpp"

#include "hapf/distance_transform.hpp"
#include "local_test_maps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace hapf {
namespace {

TEST(Rpp, RegulatedSpeedOnHandMadeCurvaturesAndProximities) {
  RppParams p;  // desired 0.5, min radius 0.9, min speed 0.25, cost dist 0.3, approach 0.6
  // Straight, far from anything, far from the end: the desired speed.
  EXPECT_DOUBLE_EQ(regulated_linear_velocity(p, 0.0, 5.0, 10.0), 0.5);
  // A turn radius of 0.45 m: half the speed.
  EXPECT_DOUBLE_EQ(regulated_linear_velocity(p, 1.0 / 0.45, 5.0, 10.0), 0.25);
  // An obstacle 0.15 m away: half the speed (gain 1).
  EXPECT_DOUBLE_EQ(regulated_linear_velocity(p, 0.0, 0.15, 10.0), 0.25);
  // Both: the least of the two, floored at the minimum speed.
  p.regulated_linear_scaling_min_speed = 0.0;
  EXPECT_DOUBLE_EQ(regulated_linear_velocity(p, 1.0 / 0.3, 0.24, 10.0), 0.5 * 0.3 / 0.9);
  EXPECT_DOUBLE_EQ(regulated_linear_velocity(p, 1.0 / 0.6, 0.06, 10.0), 0.5 * 0.06 / 0.3);
  p.regulated_linear_scaling_min_speed = 0.25;
  EXPECT_DOUBLE_EQ(regulated_linear_velocity(p, 1.0 / 0.3, 0.06, 10.0), 0.25);
  // The approach: 0.3 m left of 0.6 halves it; 0.01 m left gives the approach minimum.
  EXPECT_DOUBLE_EQ(regulated_linear_velocity(p, 0.0, 5.0, 0.3), 0.25);
  EXPECT_DOUBLE_EQ(regulated_linear_velocity(p, 0.0, 5.0, 0.01), 0.05);
  // Regulation off: the desired speed.
  p.use_regulated_linear_velocity_scaling = false;
  p.use_cost_regulated_linear_velocity_scaling = false;
  EXPECT_DOUBLE_EQ(regulated_linear_velocity(p, 1.0 / 0.1, 0.01, 10.0), 0.5);
  EXPECT_THROW(regulated_linear_velocity(p, std::nan(""), 1.0, 1.0), std::invalid_argument);
}

TEST(Rpp, PursuesTheCarrotAndTurnsOnTheSpotWhenItIsBehind) {
  const FieldArray d = distance_transform(test_maps::empty(60, 60));
  const LocalCostmap map(d, GridFrame{60, 60, 0.05, 0.0, 0.0}, Footprint::disc(0.105));
  RppParams p;
  LocalProblem problem;
  problem.limits.max_speed = 1.0;
  problem.limits.max_accel = problem.limits.max_decel = 100.0;
  problem.limits.max_angular_accel = 100.0;
  // A straight plan along +x: full desired speed, no turn.
  problem.state = {{0.5, 1.5, 0.0}, {0.5, 0.0}};
  for (int i = 0; i <= 40; ++i) problem.path.push_back({0.5 + 0.05 * i, 1.5});
  problem.goal = problem.path.back();
  LocalPlan plan = rpp_compute(p, map, problem);
  EXPECT_EQ(plan.status, PlanStatus::REACHED);
  EXPECT_DOUBLE_EQ(plan.command.v, 0.5);
  EXPECT_NEAR(plan.command.w, 0.0, 1e-12);
  // The carrot 0.6 m ahead and 0.1 m left (a plan offset sideways): w = v * 2 y / L^2.
  problem.path.clear();
  for (int i = 0; i <= 40; ++i) problem.path.push_back({0.5 + 0.05 * i, 1.6});
  plan = rpp_compute(p, map, problem);
  const double x = std::sqrt(0.36 - 0.01), curvature = 2.0 * 0.1 / 0.36;
  EXPECT_NEAR(plan.command.w, plan.command.v * curvature, 1e-9);
  (void)x;
  // Behind the robot: turn on the spot at rotate_to_heading_angular_vel.
  problem.state.pose.yaw = 3.0;
  problem.state.velocity = {0.0, 0.0};
  plan = rpp_compute(p, map, problem);
  EXPECT_EQ(plan.command.v, 0.0);
  EXPECT_DOUBLE_EQ(std::abs(plan.command.w), 1.8);
}

TEST(Rpp, BrakesBeforeACollisionAhead) {
  OccupancyArray occ = test_maps::empty(60, 60);
  for (Index i = 0; i < 60; ++i) occ(i, 20) = 1;  // a wall at x = 1.0 m
  const FieldArray d = distance_transform(occ);
  const LocalCostmap map(d, GridFrame{60, 60, 0.05, 0.0, 0.0}, Footprint::disc(0.105));
  LocalProblem problem;
  // At 0.22 m/s the next second reaches x = 0.97 m, within the footprint of the wall.
  problem.state = {{0.75, 1.5, 0.0}, {0.22, 0.0}};
  for (int i = 0; i <= 40; ++i) problem.path.push_back({0.75 + 0.05 * i, 1.5});
  problem.goal = problem.path.back();
  const LocalPlan plan = rpp_compute(RppParams{}, map, problem);
  EXPECT_EQ(plan.status, PlanStatus::COLLISION);
  EXPECT_LT(plan.command.v, 0.22);
}

TEST(Rpp, BadParametersThrowNamingThem) {
  const FieldArray d = distance_transform(test_maps::empty(10, 10));
  const LocalCostmap map(d, GridFrame{10, 10, 0.1, 0, 0}, Footprint::disc(0.1));
  LocalProblem problem;
  problem.path = {{0.5, 0.5}};
  RppParams p;
  p.lookahead_dist = 0.0;
  try {
    rpp_compute(p, map, problem);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lookahead_dist"), std::string::npos);
  }
  p = RppParams{};
  p.min_lookahead_dist = 2.0;
  EXPECT_THROW(rpp_compute(p, map, problem), std::invalid_argument);
}

}  // namespace
}  // namespace hapf
