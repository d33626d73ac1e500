// Regulated Pure Pursuit as Nav2's controller of that name runs it.
//
// Reference: S. Macenski, S. Singh, F. Martin and J. Gines, "Regulated Pure Pursuit for
// Robot Path Tracking", Autonomous Robots 47, 2023; R. C. Coulter, "Implementation of
// the Pure Pursuit Path Tracking Algorithm", CMU-RI-TR-92-01, 1992; Nav2's
// nav2_regulated_pure_pursuit_controller (its names and defaults).
//
// One control step:
// 1. The lookahead: lookahead_dist, or |v| * lookahead_time within [min, max] when
//    use_velocity_scaled_lookahead_dist.
// 2. The carrot: where the plan, from the point nearest the robot on, first leaves the
//    lookahead circle (interpolated on that segment), or the plan's end.
// 3. Rotate to heading: when the carrot lies more than rotate_to_heading_min_angle off
//    the heading, turn on the spot at rotate_to_heading_angular_vel.
// 4. Otherwise pure pursuit: the arc through the carrot has curvature 2 y / (x^2 + y^2)
//    in the robot frame, and the speed is regulated (regulated_linear_velocity):
//    - by curvature: times r / regulated_linear_scaling_min_radius on a tighter turn
//      radius r;
//    - by proximity: times cost_scaling_gain * d / cost_scaling_dist when the nearest
//      obstacle is d < cost_scaling_dist metres away (Nav2 recovers d from the inflation
//      cost; here it is read from the distance field);
//    - the least of the two, at least regulated_linear_scaling_min_speed;
//    - near the plan's end, times (arc left) / approach_velocity_scaling_dist, at least
//      min_approach_linear_velocity.
//    w = v * curvature.
// 5. Collision detection: the arc of the command over max_allowed_time_to_collision_
//    up_to_carrot seconds (at most to the carrot); if the footprint meets an obstacle on
//    it, the command brakes and the status is COLLISION.
#pragma once

#include "hapf/local_costmap.hpp"
#include "hapf/local_plan.hpp"
#include "hapf/params.hpp"

namespace hapf {

// RPP's parameters, X(type, name, default, rule, doc): Nav2's names and defaults.
#define HAPF_RPP_PARAMS(X)                                                                       \
  X(double, desired_linear_vel, 0.5, rules::finite_positive,                                    \
    "The speed sought, m/s (within the robot's limits).")                                       \
  X(double, lookahead_dist, 0.6, rules::finite_positive, "The lookahead, metres.")              \
  X(double, min_lookahead_dist, 0.3, rules::finite_positive,                                    \
    "The velocity-scaled lookahead's least, metres.")                                           \
  X(double, max_lookahead_dist, 0.9, rules::finite_positive,                                    \
    "The velocity-scaled lookahead's most, metres.")                                            \
  X(double, lookahead_time, 1.5, rules::finite_positive,                                        \
    "Seconds of the current speed that the scaled lookahead covers.")                           \
  X(bool, use_velocity_scaled_lookahead_dist, false, rules::any,                                \
    "Scale the lookahead with the speed.")                                                      \
  X(double, min_approach_linear_velocity, 0.05, rules::finite_non_negative,                     \
    "The least speed when approaching the goal, m/s.")                                          \
  X(double, approach_velocity_scaling_dist, 0.6, rules::finite_non_negative,                    \
    "Metres of plan left below which the speed falls toward the goal.")                         \
  X(bool, use_regulated_linear_velocity_scaling, true, rules::any,                              \
    "Slow on tight curvature.")                                                                 \
  X(double, regulated_linear_scaling_min_radius, 0.9, rules::finite_positive,                   \
    "Turn radius below which the speed is regulated, metres.")                                  \
  X(double, regulated_linear_scaling_min_speed, 0.25, rules::finite_non_negative,               \
    "The least regulated speed, m/s.")                                                          \
  X(bool, use_cost_regulated_linear_velocity_scaling, true, rules::any,                         \
    "Slow near obstacles.")                                                                     \
  X(double, cost_scaling_dist, 0.3, rules::finite_positive,                                     \
    "Obstacle distance below which the speed is regulated, metres.")                            \
  X(double, cost_scaling_gain, 1.0, rules::finite_positive,                                     \
    "Gain of the proximity regulation (at most 1).")                                            \
  X(bool, use_rotate_to_heading, true, rules::any,                                              \
    "Turn on the spot toward a carrot far off the heading.")                                    \
  X(double, rotate_to_heading_min_angle, 0.785, rules::finite_non_negative,                     \
    "Radians off the heading beyond which the robot turns on the spot.")                        \
  X(double, rotate_to_heading_angular_vel, 1.8, rules::finite_positive,                         \
    "The turn rate on the spot, rad/s.")                                                        \
  X(bool, use_collision_detection, true, rules::any, "Check the arc ahead for collisions.")     \
  X(double, max_allowed_time_to_collision_up_to_carrot, 1.0, rules::finite_positive,            \
    "Seconds of the arc ahead that are checked.")

/// RPP's parameters.
struct RppParams {
  HAPF_DECLARE_PARAMS(RppParams, HAPF_RPP_PARAMS)

  /// Throws std::invalid_argument naming the first parameter out of range (and when
  /// min_lookahead_dist exceeds max_lookahead_dist).
  void validate() const;
};

/// The regulated speed (step 4 of the file's comment) for a path of `curvature` (1/m),
/// the nearest obstacle `obstacle_distance` metres away and `remaining` metres of plan
/// left, before the dynamic window and the limits. std::invalid_argument on NaN.
double regulated_linear_velocity(const RppParams& params, double curvature,
                                 double obstacle_distance, double remaining);

/// One control step of RPP; std::invalid_argument on bad params or a bad problem.
LocalPlan rpp_compute(const RppParams& params, const LocalCostmap& costmap,
                      const LocalProblem& problem);

}  // namespace hapf
