#include "hapf/local_plan.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hapf {

PathWindow path_window(const std::vector<Vec2>& path, Vec2 position, double length,
                       std::size_t hint) {
  PathWindow w;
  if (path.empty()) return w;
  // Why from the hint: a path may pass near itself (a U-turn), and the robot is on the
  // part it was on; the search still looks at the whole path when the hint is stale.
  const std::size_t from = hint < path.size() ? hint : 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = from; i < path.size(); ++i) {
    const double d = std::hypot(path[i].x - position.x, path[i].y - position.y);
    if (d < best) {
      best = d;
      w.first = i;
    }
  }
  double arc = 0.0;
  w.last = w.first + 1;
  while (w.last < path.size()) {
    arc += std::hypot(path[w.last].x - path[w.last - 1].x, path[w.last].y - path[w.last - 1].y);
    if (arc > length) break;
    ++w.last;
  }
  return w;
}

void validate_problem(const LocalProblem& p) {
  const RobotState& s = p.state;
  for (double v : {s.pose.x, s.pose.y, s.pose.yaw, s.velocity.v, s.velocity.w}) {
    if (!std::isfinite(v)) throw std::invalid_argument("state must be finite");
  }
  for (std::size_t i = 0; i < p.path.size(); ++i) {
    if (!std::isfinite(p.path[i].x) || !std::isfinite(p.path[i].y)) {
      throw std::invalid_argument("path point " + std::to_string(i) + " is not finite");
    }
  }
  if (!std::isfinite(p.goal.x) || !std::isfinite(p.goal.y)) {
    throw std::invalid_argument("goal must be finite");
  }
  if (!(std::isfinite(p.dt) && p.dt > 0.0)) throw_invalid("dt", "finite and > 0", p.dt);
  p.limits.validate();
}

Twist2 braking_command(const LocalProblem& p) {
  return clip_to_window(p.state, Twist2{0.0, 0.0}, p.dt, p.limits);
}

}  // namespace hapf
