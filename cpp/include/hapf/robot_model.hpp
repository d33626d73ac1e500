// A robot's motion model: the holonomic disc and the differential drive (a unicycle),
// its limits, the dynamic window a command is clipped to, and the exact motion on arcs.
//
// Reference: D. Fox, W. Burgard and S. Thrun, "The Dynamic Window Approach to Collision
// Avoidance", IEEE Robotics & Automation Magazine 4(1), 1997 (the window of velocities
// reachable within one control interval); Nav2's KinematicParameters (dwb_plugins) for
// the names and the separate deceleration limit.
#pragma once

#include "hapf/params.hpp"

namespace hapf {

/// A pose in the ROS map frame: metres and radians (yaw counter-clockwise from +x).
struct Pose2 {
  double x = 0.0;    ///< Metres.
  double y = 0.0;    ///< Metres.
  double yaw = 0.0;  ///< Radians.
};

/// A velocity command in the robot frame: forward speed (m/s) and turn rate (rad/s).
struct Twist2 {
  double v = 0.0;  ///< m/s along the heading.
  double w = 0.0;  ///< rad/s, counter-clockwise.
};

/// A unicycle's state: its pose and the velocity it moves at.
struct RobotState {
  Pose2 pose;  ///< Where it is.
  Twist2 velocity;  ///< How it moves now.
};

namespace rules {
/// Finite and <= 0 (a reverse speed limit; 0: no reversing).
inline const Rule finite_non_positive{
    "finite and <= 0 (negative allows reversing)",
    [](double v) { return std::isfinite(v) && v <= 0.0; }, {}};
}  // namespace rules

// The limits of a differential drive, X(type, name, default, rule, doc). The defaults are
// the TurtleBot3 Burger's (ROBOTIS e-Manual, "Specifications": 0.22 m/s, 2.84 rad/s; its
// Nav2 parameter file, burger.yaml: decel 2.5 m/s^2, angular accel 3.2 rad/s^2).
#define HAPF_DIFF_DRIVE_LIMITS(X)                                                            \
  X(double, max_speed, 0.22, rules::finite_positive, "Largest forward speed, m/s.")          \
  X(double, min_speed, 0.0, rules::finite_non_positive,                                     \
    "Smallest speed, m/s: negative allows reversing, 0 forbids it.")                        \
  X(double, max_angular_speed, 2.84, rules::finite_positive, "Largest turn rate, rad/s.")   \
  X(double, max_accel, 2.5, rules::finite_positive,                                        \
    "Largest rate at which the speed grows in magnitude, m/s^2.")                          \
  X(double, max_decel, 2.5, rules::finite_positive,                                        \
    "Largest rate at which the speed shrinks in magnitude, m/s^2.")                        \
  X(double, max_angular_accel, 3.2, rules::finite_positive,                                \
    "Largest change of the turn rate, rad/s^2.")

/// The limits of a differential drive (m/s, rad/s and their rates).
struct DiffDriveLimits {
  HAPF_DECLARE_PARAMS(DiffDriveLimits, HAPF_DIFF_DRIVE_LIMITS)

  /// Throws std::invalid_argument naming the first limit out of range.
  void validate() const { validate_params(*this); }
};

/// The speed reached from `v` toward `target` within `dt` seconds, |v| growing at most at
/// `accel` and shrinking at most at `decel` (a target across zero first slows to zero).
double reachable_speed(double v, double target, double dt, double accel, double decel);

/// The command nearest `command` in the dynamic window of `state` for a step of `dt`
/// seconds: within the limits and reachable at the accelerations. Throws
/// std::invalid_argument on a non-finite command or state, or dt <= 0.
Twist2 clip_to_window(const RobotState& state, const Twist2& command, double dt,
                      const DiffDriveLimits& limits);

/// The pose after moving at constant (v, w) for `t` seconds from `pose`: exactly on the
/// arc of radius v / w (a straight line when w = 0), in the numerically stable form
/// chord = v t sinc(w t / 2) along the mean heading yaw + w t / 2.
Pose2 integrate_arc(const Pose2& pose, const Twist2& velocity, double t);

/// One step of the differential drive: the command clipped to the window, then the arc.
RobotState step_diff_drive(const RobotState& state, const Twist2& command, double dt,
                           const DiffDriveLimits& limits);

/// The angle wrapped to [-pi, pi).
double wrap_angle(double angle);

}  // namespace hapf
