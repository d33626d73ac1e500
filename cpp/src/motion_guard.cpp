#include "hapf/motion_guard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hapf {
namespace {

// The distance (metres) from (x, y) to the nearest marked cell's centre within `reach`
// metres, or `reach` when none is.
double mark_distance(const ObstacleLayer& layer, std::int64_t age, const GridFrame& g, double x,
                     double y, double reach) {
  const double col = g.col_of(x), row = g.row_of(y);
  const Index span = static_cast<Index>(std::ceil(reach / g.resolution)) + 1;
  const Index r0 = std::max<Index>(0, static_cast<Index>(std::floor(row)) - span);
  const Index r1 = std::min<Index>(g.rows, static_cast<Index>(std::ceil(row)) + span + 1);
  const Index c0 = std::max<Index>(0, static_cast<Index>(std::floor(col)) - span);
  const Index c1 = std::min<Index>(g.cols, static_cast<Index>(std::ceil(col)) + span + 1);
  double best = reach;
  for (Index r = r0; r < r1; ++r) {
    for (Index c = c0; c < c1; ++c) {
      if (layer.marks()(r, c) && layer.young(r, c, age)) best = std::min(best, std::hypot(row - static_cast<double>(r), col - static_cast<double>(c)) * g.resolution);
    }
  }
  return best;
}

}  // namespace

GuardedCommand guard_command(const FieldView& distance, const GridFrame& frame, double threshold,
                             const RobotState& state, const Twist2& command, double dt,
                             const DiffDriveLimits& limits, const ObstacleLayer* layer,
                             std::int64_t mark_age, double radius, double mark_speed,
                             const std::vector<Disc>* movers) {
  if (distance.rows() != frame.rows || distance.cols() != frame.cols) {
    throw std::invalid_argument("guard_command: the distance's shape differs from the frame's");
  }
  if (layer && (layer->marks().rows() != frame.rows || layer->marks().cols() != frame.cols)) {
    throw std::invalid_argument("guard_command: the layer's shape differs from the frame's");
  }
  if (!(mark_speed >= 0.0) || !(radius >= 0.0)) {
    throw std::invalid_argument("guard_command: radius and mark_speed must be >= 0");
  }
  const double here = distance_within_grid(distance, frame, state.pose.x, state.pose.y);
  const bool inside = here <= threshold;
  // The marks' margin over the longest horizon (the command at full speed), and how near
  // they are now.
  const bool moving = (layer != nullptr || (movers != nullptr && !movers->empty())) && mark_speed > 0.0;
  const double longest = std::abs(limits.max_speed) / limits.max_decel + 3.0 * dt;
  const double reach = radius + mark_speed * longest;
  // The distance from (x, y) to the nearest young mark or mover's edge, at most reach.
  const auto nearest_mover = [&](double x, double y) {
    double d = layer ? mark_distance(*layer, mark_age, frame, x, y, reach) : reach;
    if (movers) {
      for (const Disc& m : *movers) d = std::min(d, std::hypot(x - m.x, y - m.y) - m.radius);
    }
    return d;
  };
  const double mark_here = moving ? nearest_mover(state.pose.x, state.pose.y) : 0.0;
  const bool crowded = moving && mark_here < radius + mark_speed * dt;
  // The centre after each dt of `steps` at the velocity `applied`.
  const auto predict = [&](const Twist2& applied, int steps) {
    std::vector<Vec2> points;
    for (int k = 1; k <= steps; ++k) {
      const Pose2 p = integrate_arc(state.pose, applied, k * dt);
      points.push_back({p.x, p.y});
    }
    return points;
  };
  GuardedCommand out;
  for (const double scale : {1.0, 0.5, 0.25, 0.0}) {
    const Twist2 applied = clip_to_window(state, {command.v * scale, command.w}, dt, limits);
    const double horizon = std::abs(applied.v) / limits.max_decel + 2.0 * dt;
    const int steps = std::max(1, static_cast<int>(std::ceil(horizon / dt)));
    out.points = predict(applied, steps);
    double least = std::numeric_limits<double>::infinity(), first = 0.0;
    bool marks_clear = true;
    double first_mark = 0.0;
    for (int k = 1; k <= steps; ++k) {
      const Vec2 p = out.points[static_cast<size_t>(k - 1)];
      const double d = distance_within_grid(distance, frame, p.x, p.y);
      if (k == 1) first = d;
      least = std::min(least, d);
      if (moving) {
        const double margin = radius + mark_speed * k * dt;
        const double m = nearest_mover(p.x, p.y);
        if (k == 1) first_mark = m;
        marks_clear = marks_clear && m >= margin;
      }
    }
    // The slowest tried so far stands when none keeps clear: the window reaches no stop.
    out.command = applied;
    const bool clear_of_marks = !moving || (crowded ? first_mark > mark_here : marks_clear);
    const bool ok = (inside ? first >= here : least > threshold) && clear_of_marks;
    if (ok) return out;
    if (applied.v == 0.0 && !crowded) return out;
  }
  if (!crowded) return out;
  // Something that moves is already close and no slower command along the asked turn gets
  // away from it: the escape, among forward at full and half speed and reverse (where
  // allowed), each turning left, straight or right, that keeps farthest from the movers
  // over the horizon while its centre stays out of the configuration space.
  // Every escape is judged over the same horizon, the longest: a shorter one would favour
  // standing still.
  double best = -std::numeric_limits<double>::infinity();
  GuardedCommand escape = out;
  const int steps = std::max(1, static_cast<int>(std::ceil(
      (std::abs(limits.max_speed) / limits.max_decel + 2.0 * dt) / dt)));
  for (const double v : {limits.max_speed, 0.5 * limits.max_speed, limits.min_speed, 0.0}) {
    for (const double w : {-limits.max_angular_speed, 0.0, limits.max_angular_speed}) {
      const Twist2 applied = clip_to_window(state, {v, w}, dt, limits);
      std::vector<Vec2> points = predict(applied, steps);
      double nearest = std::numeric_limits<double>::infinity();
      bool clear = true;
      for (int k = 1; k <= steps; ++k) {
        const Vec2 p = points[static_cast<size_t>(k - 1)];
        const double d = distance_within_grid(distance, frame, p.x, p.y);
        clear = clear && (inside ? d >= here || k > 1 : d > threshold);
        nearest = std::min(nearest, nearest_mover(p.x, p.y) - mark_speed * k * dt);
      }
      if (clear && nearest > best) {
        best = nearest;
        escape.command = applied;
        escape.points = std::move(points);
      }
    }
  }
  return escape;
}

}  // namespace hapf
