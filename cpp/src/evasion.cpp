#include "hapf/evasion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hapf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The centre after each dt of `steps`, the velocity at every step the one of the window
// nearest `ask(pose)`; `first` receives the first step's velocity.
template <typename Ask>
std::vector<Vec2> roll_out(RobotState s, const Ask& ask, double dt, int steps,
                           const DiffDriveLimits& limits, Twist2& first) {
  std::vector<Vec2> points;
  points.reserve(static_cast<size_t>(steps));
  for (int k = 0; k < steps; ++k) {
    s.velocity = clip_to_window(s, ask(s.pose), dt, limits);
    if (k == 0) first = s.velocity;
    s.pose = integrate_arc(s.pose, s.velocity, dt);
    points.push_back({s.pose.x, s.pose.y});
  }
  return points;
}

}  // namespace

void EvasionParams::validate() const {
  validate_params(*this);
  if (speeds < 2 || headings < 2) {
    throw std::invalid_argument("speeds and headings must be >= 2, got " + std::to_string(speeds) +
                                " and " + std::to_string(headings));
  }
}

double mover_gap(const std::vector<Vec2>& points, double dt, double radius,
                 const std::vector<MovingDisc>& movers, double patience, double spread) {
  double gap = kInf;
  for (size_t k = 0; k < points.size(); ++k) {
    const double t = static_cast<double>(k + 1) * dt;
    for (const MovingDisc& m : movers) {
      const double d = std::hypot(points[k].x - (m.x + m.vx * t), points[k].y - (m.y + m.vy * t));
      gap = std::min(gap, d - (m.radius + spread * t) - radius + patience * t);
    }
  }
  return gap;
}

EvadedCommand evade_movers(const FieldView& distance, const GridFrame& frame, double threshold,
                           const RobotState& state, const Twist2& command, double dt,
                           const DiffDriveLimits& limits, double radius,
                           const std::vector<MovingDisc>& movers, const EvasionParams& params,
                           double preferred) {
  if (distance.rows() != frame.rows || distance.cols() != frame.cols) {
    throw std::invalid_argument("evade_movers: the distance's shape differs from the frame's");
  }
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("evade_movers: dt must be finite and > 0");
  }
  if (!(radius >= 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument("evade_movers: radius must be finite and >= 0");
  }
  params.validate();
  limits.validate();
  // 1. The movers that move.
  std::vector<MovingDisc> moving;
  for (const MovingDisc& m : movers) {
    if (!std::isfinite(m.x) || !std::isfinite(m.y) || !std::isfinite(m.vx) ||
        !std::isfinite(m.vy) || !(m.radius >= 0.0)) {
      throw std::invalid_argument("evade_movers: a mover is not finite");
    }
    if (std::hypot(m.vx, m.vy) >= params.min_mover_speed) moving.push_back(m);
  }
  const int steps = std::max(1, static_cast<int>(std::ceil(params.horizon / dt - 1e-9)));
  EvadedCommand out;
  // The command held: the window's nearest to it at every step.
  out.points = roll_out(state, [&](const Pose2&) { return command; }, dt, steps, limits,
                        out.command);
  out.gap = mover_gap(out.points, dt, radius, moving, params.patience, params.spread);
  // 2. The command, when it keeps clear.
  if (moving.empty() || out.gap >= params.safe_gap) return out;
  // 3. The lattice's candidates, kept out of the configuration space as the guard keeps.
  const double here = distance_within_grid(distance, frame, state.pose.x, state.pose.y);
  const bool inside = here <= threshold;
  // Why the whole horizon and not the guard's braking distance: a candidate is judged by
  // its gap over the horizon, and one that would run into a wall after the braking
  // distance would be credited with a gap it cannot keep.
  const auto statically_clear = [&](const std::vector<Vec2>& points) {
    for (size_t k = 0; k < points.size(); ++k) {
      const double d = distance_within_grid(distance, frame, points[k].x, points[k].y);
      if (inside ? (k == 0 && d < here) : d <= threshold) return false;
    }
    return true;
  };
  // 4. The widest gap (to the centimetre, capped at safe_gap), then the nearest command.
  const auto level = [&](double gap) { return std::floor(std::min(gap, params.safe_gap) * 100.0); };
  double best_level = -kInf, best_cost = kInf;
  EvadedCommand best;
  constexpr double kTwoPi = 6.283185307179586;
  for (std::int64_t i = 0; i < params.speeds; ++i) {
    const double v = limits.min_speed + (limits.max_speed - limits.min_speed) *
                                            static_cast<double>(i) / static_cast<double>(params.speeds - 1);
    for (std::int64_t j = 0; j < params.headings; ++j) {
      // Offsets 0, +a, -a, +2a, ... so that the straighter of two equals comes first.
      const std::int64_t half = (j + 1) / 2;
      const double offset = (j % 2 == 1 ? 1.0 : -1.0) * kTwoPi * static_cast<double>(half) /
                            static_cast<double>(params.headings);
      Twist2 first;
      // Turning towards the heading at heading_gain times the error, at speed v.
      const double heading = state.pose.yaw + offset;
      const auto towards = [&](const Pose2& pose) {
        const double w = std::clamp(params.heading_gain * wrap_angle(heading - pose.yaw),
                                    -limits.max_angular_speed, limits.max_angular_speed);
        return Twist2{v, w};
      };
      std::vector<Vec2> points = roll_out(state, towards, dt, steps, limits, first);
      if (!statically_clear(points)) continue;
      const double gap = mover_gap(points, dt, radius, moving, params.patience, params.spread);
      const double cost = std::abs(first.v - command.v) / limits.max_speed +
                          std::abs(first.w - command.w) / (2.0 * limits.max_angular_speed) +
                          (std::isnan(preferred)
                               ? std::abs(offset) / kTwoPi
                               : std::abs(wrap_angle(heading - preferred)) / (0.5 * kTwoPi));
      const double l = level(gap);
      if (l > best_level || (l == best_level && cost < best_cost)) {
        best_level = l;
        best_cost = cost;
        best.command = first;
        best.points = std::move(points);
        best.gap = gap;
        best.heading = wrap_angle(heading);
      }
    }
  }
  if (best_level > level(out.gap)) {
    best.evaded = true;
    return best;
  }
  return out;
}

}  // namespace hapf
