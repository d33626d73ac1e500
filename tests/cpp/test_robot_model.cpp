#include "hapf/robot_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace hapf {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(RobotModel, ArcMatchesTheClosedForm) {
  // A quarter circle of radius 1: v = 1, w = 1 for pi/2 s from the origin facing +x.
  const Pose2 p = integrate_arc({0.0, 0.0, 0.0}, {1.0, 1.0}, kPi / 2);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 1.0, 1e-12);
  EXPECT_NEAR(p.yaw, kPi / 2, 1e-12);
  // Random arcs against x + v/w (sin(yaw + wt) - sin yaw), y - v/w (cos(yaw + wt) - cos yaw).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int k = 0; k < 200; ++k) {
    const Pose2 s{u(rng), u(rng), u(rng)};
    const double v = u(rng), w = u(rng) + (k % 2 ? 0.5 : -0.5), t = 0.1 + 0.5 * (u(rng) + 2.0);
    const Pose2 e = integrate_arc(s, {v, w}, t);
    EXPECT_NEAR(e.x, s.x + v / w * (std::sin(s.yaw + w * t) - std::sin(s.yaw)), 1e-9);
    EXPECT_NEAR(e.y, s.y - v / w * (std::cos(s.yaw + w * t) - std::cos(s.yaw)), 1e-9);
    EXPECT_NEAR(std::remainder(e.yaw - (s.yaw + w * t), 2 * kPi), 0.0, 1e-9);
  }
  // A straight line when w = 0, and the limit w -> 0 is continuous.
  const Pose2 line = integrate_arc({1.0, 2.0, kPi / 4}, {2.0, 0.0}, 1.5);
  EXPECT_NEAR(line.x, 1.0 + 3.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(line.y, 2.0 + 3.0 / std::sqrt(2.0), 1e-12);
  const Pose2 tiny = integrate_arc({1.0, 2.0, kPi / 4}, {2.0, 1e-9}, 1.5);
  EXPECT_NEAR(tiny.x, line.x, 1e-8);
  EXPECT_NEAR(tiny.y, line.y, 1e-8);
}

TEST(RobotModel, ReachableSpeedUsesAccelAwayFromZeroAndDecelTowardIt) {
  EXPECT_DOUBLE_EQ(reachable_speed(0.0, 1.0, 0.1, 2.0, 5.0), 0.2);    // speeding up: accel
  EXPECT_DOUBLE_EQ(reachable_speed(1.0, 0.0, 0.1, 2.0, 5.0), 0.5);    // slowing: decel
  EXPECT_DOUBLE_EQ(reachable_speed(1.0, 0.9, 0.1, 2.0, 5.0), 0.9);    // within reach
  EXPECT_DOUBLE_EQ(reachable_speed(-1.0, 0.0, 0.1, 2.0, 5.0), -0.5);  // reversing, slowing
  // Across zero: 0.2 at 5 m/s^2 takes 0.04 s, then 0.06 s at 2 m/s^2 the other way.
  EXPECT_NEAR(reachable_speed(0.2, -1.0, 0.1, 2.0, 5.0), -0.12, 1e-12);
}

TEST(RobotModel, EveryCommandIsClippedToTheDynamicWindow) {
  DiffDriveLimits lim;
  lim.max_speed = 0.5;
  lim.min_speed = -0.2;
  lim.max_angular_speed = 1.5;
  lim.max_accel = 1.0;
  lim.max_decel = 2.0;
  lim.max_angular_accel = 3.0;
  const double dt = 0.1;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  RobotState s;
  for (int k = 0; k < 5000; ++k) {
    const RobotState next = step_diff_drive(s, {u(rng), u(rng)}, dt, lim);
    EXPECT_LE(std::abs(next.velocity.v - s.velocity.v), 2.0 * dt + 1e-12);
    EXPECT_LE(std::abs(next.velocity.w - s.velocity.w), 3.0 * dt + 1e-12);
    EXPECT_LE(next.velocity.v, 0.5);
    EXPECT_GE(next.velocity.v, -0.2);
    EXPECT_LE(std::abs(next.velocity.w), 1.5);
    s = next;
  }
}

TEST(RobotModel, BadInputIsRefusedByName) {
  DiffDriveLimits lim;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(clip_to_window({}, {nan, 0.0}, 0.1, lim), std::invalid_argument);
  EXPECT_THROW(clip_to_window({}, {0.0, 0.0}, 0.0, lim), std::invalid_argument);
  lim.max_accel = 0.0;
  try {
    lim.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_accel"), std::string::npos);
  }
  lim = {};
  lim.min_speed = 0.1;
  EXPECT_THROW(lim.validate(), std::invalid_argument);
}

TEST(RobotModel, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(0.25), 0.25, 1e-15);
}

}  // namespace
}  // namespace hapf
