#include "hapf/robot_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hapf {
namespace {

constexpr double kPi = 3.14159265358979323846;

void require_finite(double value, const char* name) {
  if (!std::isfinite(value)) throw_invalid(name, "finite", value);
}

// sin(x) / x, with its Taylor series near 0 where the quotient loses digits.
double sinc(double x) {
  if (std::abs(x) < 1e-4) return 1.0 - x * x / 6.0;
  return std::sin(x) / x;
}

// Moves `v` toward `target` at `rate` for at most `t` seconds.
double approach(double v, double target, double rate, double t) {
  const double reach = rate * t;
  return target > v ? std::min(target, v + reach) : std::max(target, v - reach);
}

}  // namespace

double wrap_angle(double angle) {
  const double two_pi = 2.0 * kPi;
  double a = std::fmod(angle + kPi, two_pi);
  if (a < 0.0) a += two_pi;
  return a - kPi;
}

double reachable_speed(double v, double target, double dt, double accel, double decel) {
  // 1. Toward zero first (|v| shrinks, at decel) when the target lies on zero's side.
  const bool slowing = (v > 0.0 && target < v) || (v < 0.0 && target > v);
  if (!slowing) return approach(v, target, accel, dt);
  const bool crosses = (v > 0.0 && target < 0.0) || (v < 0.0 && target > 0.0);
  if (!crosses) return approach(v, target, decel, dt);
  // 2. Across zero: slow to a stop, then speed up the other way in the time left.
  const double stop_time = std::abs(v) / decel;
  if (dt <= stop_time) return approach(v, 0.0, decel, dt);
  return approach(0.0, target, accel, dt - stop_time);
}

Twist2 clip_to_window(const RobotState& state, const Twist2& command, double dt,
                      const DiffDriveLimits& limits) {
  require_finite(command.v, "command.v");
  require_finite(command.w, "command.w");
  require_finite(state.velocity.v, "state.v");
  require_finite(state.velocity.w, "state.w");
  if (!(std::isfinite(dt) && dt > 0.0)) throw_invalid("dt", "finite and > 0", dt);
  // The target within the limits, then the part of the way to it reachable within dt.
  const double v_target = std::clamp(command.v, limits.min_speed, limits.max_speed);
  const double w_target =
      std::clamp(command.w, -limits.max_angular_speed, limits.max_angular_speed);
  Twist2 out;
  out.v = reachable_speed(state.velocity.v, v_target, dt, limits.max_accel, limits.max_decel);
  out.w = approach(state.velocity.w, w_target, limits.max_angular_accel, dt);
  // A state that was already outside the limits (set by hand) is brought back within them.
  out.v = std::clamp(out.v, limits.min_speed, limits.max_speed);
  out.w = std::clamp(out.w, -limits.max_angular_speed, limits.max_angular_speed);
  return out;
}

Pose2 integrate_arc(const Pose2& pose, const Twist2& velocity, double t) {
  const double turn = velocity.w * t;
  const double chord = velocity.v * t * sinc(0.5 * turn);
  const double mean_heading = pose.yaw + 0.5 * turn;
  return {pose.x + chord * std::cos(mean_heading), pose.y + chord * std::sin(mean_heading),
          wrap_angle(pose.yaw + turn)};
}

RobotState step_diff_drive(const RobotState& state, const Twist2& command, double dt,
                           const DiffDriveLimits& limits) {
  const Twist2 applied = clip_to_window(state, command, dt, limits);
  return {integrate_arc(state.pose, applied, dt), applied};
}

}  // namespace hapf
