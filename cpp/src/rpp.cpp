#include "hapf/rpp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hapf {

void RppParams::validate() const {
  validate_params(*this);
  if (min_lookahead_dist > max_lookahead_dist) {
    throw std::invalid_argument("min_lookahead_dist must be <= max_lookahead_dist, got " +
                                std::to_string(min_lookahead_dist) + " > " +
                                std::to_string(max_lookahead_dist));
  }
}

double regulated_linear_velocity(const RppParams& p, double curvature, double obstacle_distance,
                                 double remaining) {
  if (std::isnan(curvature) || std::isnan(obstacle_distance) || std::isnan(remaining)) {
    throw std::invalid_argument("curvature, obstacle_distance and remaining must not be NaN");
  }
  const double v = p.desired_linear_vel;
  double curvature_vel = v, cost_vel = v;
  // By curvature: a turn radius below the minimum scales the speed by r / r_min.
  if (p.use_regulated_linear_velocity_scaling && curvature != 0.0) {
    const double radius = std::abs(1.0 / curvature);
    if (radius < p.regulated_linear_scaling_min_radius) {
      curvature_vel *= radius / p.regulated_linear_scaling_min_radius;
    }
  }
  // By proximity: nearer than cost_scaling_dist scales it by gain * d / cost_scaling_dist.
  if (p.use_cost_regulated_linear_velocity_scaling && obstacle_distance < p.cost_scaling_dist) {
    cost_vel *= p.cost_scaling_gain * std::max(obstacle_distance, 0.0) / p.cost_scaling_dist;
  }
  double out = std::max(std::min(curvature_vel, cost_vel), p.regulated_linear_scaling_min_speed);
  // Approaching the goal: scale by the arc left, to at least the approach speed.
  if (remaining < p.approach_velocity_scaling_dist && p.approach_velocity_scaling_dist > 0.0) {
    const double approach = std::max(out * remaining / p.approach_velocity_scaling_dist,
                                     p.min_approach_linear_velocity);
    out = std::min(out, approach);
  }
  return std::min(out, v);
}

LocalPlan rpp_compute(const RppParams& p, const LocalCostmap& costmap, const LocalProblem& problem) {
  p.validate();
  validate_problem(problem);
  const RobotState& s = problem.state;
  const DiffDriveLimits& lim = problem.limits;
  LocalPlan plan;
  if (problem.path.empty()) {
    plan.status = PlanStatus::NO_PATH;
    plan.command = braking_command(problem);
    return plan;
  }
  const std::vector<Vec2>& path = problem.path;
  // 1. The lookahead.
  const double lookahead = p.use_velocity_scaled_lookahead_dist
                               ? std::clamp(std::abs(s.velocity.v) * p.lookahead_time,
                                            p.min_lookahead_dist, p.max_lookahead_dist)
                               : p.lookahead_dist;
  // 2. The carrot, and the arc left from the nearest point to the end.
  const PathWindow near = path_window(path, {s.pose.x, s.pose.y}, 0.0);
  const Vec2 at{s.pose.x, s.pose.y};
  Vec2 carrot = path.back();
  for (std::size_t i = near.first; i + 1 < path.size(); ++i) {
    const Vec2 a = path[i], b = path[i + 1];
    const double db = std::hypot(b.x - at.x, b.y - at.y);
    if (db < lookahead) continue;
    // The segment a-b leaves the circle: solve |a + t (b - a) - at| = lookahead for t.
    const double ex = b.x - a.x, ey = b.y - a.y, fx = a.x - at.x, fy = a.y - at.y;
    const double qa = ex * ex + ey * ey, qb = 2.0 * (fx * ex + fy * ey),
                 qc = fx * fx + fy * fy - lookahead * lookahead;
    const double disc = std::max(0.0, qb * qb - 4.0 * qa * qc);
    const double t = qa > 0.0 ? std::clamp((-qb + std::sqrt(disc)) / (2.0 * qa), 0.0, 1.0) : 1.0;
    carrot = {a.x + t * ex, a.y + t * ey};
    break;
  }
  double remaining = std::hypot(path[near.first].x - at.x, path[near.first].y - at.y);
  for (std::size_t i = near.first + 1; i < path.size(); ++i) {
    remaining += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  }
  const double c = std::cos(s.pose.yaw), sn = std::sin(s.pose.yaw);
  const double dx = carrot.x - at.x, dy = carrot.y - at.y;
  const double xr = c * dx + sn * dy, yr = -sn * dx + c * dy;
  const double angle = std::atan2(yr, xr);
  const double carrot_dist = std::hypot(xr, yr);

  Twist2 command;
  if (p.use_rotate_to_heading && std::abs(angle) > p.rotate_to_heading_min_angle) {
    // 3. Turn on the spot toward the carrot.
    command = {0.0, std::copysign(p.rotate_to_heading_angular_vel, angle)};
  } else {
    // 4. Pure pursuit with the regulated speed.
    const double curvature = carrot_dist > 1e-9 ? 2.0 * yr / (carrot_dist * carrot_dist) : 0.0;
    const double v = std::min(
        regulated_linear_velocity(p, curvature, costmap.obstacle_distance(at.x, at.y), remaining),
        lim.max_speed);
    command = {v, v * curvature};
  }
  command = clip_to_window(s, command, problem.dt, lim);
  plan.command = command;
  plan.candidates = 1;
  // 5. The arc ahead, checked at sub-steps of at most half a cell.
  const double speed = std::abs(command.v) + std::abs(command.w) * costmap.footprint().radius();
  const double horizon = command.v != 0.0
                             ? std::min(p.max_allowed_time_to_collision_up_to_carrot,
                                        carrot_dist / std::abs(command.v))
                             : p.max_allowed_time_to_collision_up_to_carrot;
  const int subs = std::max(1, static_cast<int>(std::ceil(speed * horizon /
                                                          (0.5 * costmap.frame().resolution))));
  plan.trajectory.push_back(s.pose);
  // Already in collision (something came close): only an arc that gets nearer is one.
  const bool start_colliding = costmap.in_collision(s.pose);
  const double start_distance = costmap.obstacle_distance(at.x, at.y);
  bool collides = false;
  for (int k = 1; k <= subs; ++k) {
    const Pose2 q = integrate_arc(s.pose, command, horizon * k / subs);
    plan.trajectory.push_back(q);
    if (!p.use_collision_detection || collides || !costmap.in_collision(q)) continue;
    collides = !start_colliding || costmap.obstacle_distance(q.x, q.y) < start_distance;
  }
  if (collides) {
    plan.status = PlanStatus::COLLISION;
    plan.command = braking_command(problem);
  }
  return plan;
}

}  // namespace hapf
