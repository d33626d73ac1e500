#include "hapf/scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hapf {
namespace {

void check_disc(const Disc& d) {
  if (!std::isfinite(d.x) || !std::isfinite(d.y) || !(std::isfinite(d.radius) && d.radius > 0.0)) {
    throw std::invalid_argument("a disc needs a finite centre and a finite radius > 0");
  }
}

void check_box(const Box& b) {
  if (!std::isfinite(b.x) || !std::isfinite(b.y) || !(std::isfinite(b.width) && b.width > 0.0) ||
      !(std::isfinite(b.height) && b.height > 0.0)) {
    throw std::invalid_argument("a box needs a finite centre and a finite width and height > 0");
  }
}

void check_step(double reach, double max_step) {
  if (!(reach > 0.0)) throw_invalid("reach", "> 0", reach);
  if (!(std::isfinite(max_step) && max_step > 0.0)) throw_invalid("max_step", "finite and > 0", max_step);
}

}  // namespace

Scene::Scene(GridMap map)
    : map_(std::move(map)),
      frame_(map_.frame()),
      blocks_(map_.occupancy(), frame_) {}

void Scene::set_shapes(std::vector<Disc> discs, std::vector<Box> boxes) {
  for (const Disc& d : discs) check_disc(d);
  for (const Box& b : boxes) check_box(b);
  discs_ = std::move(discs);
  boxes_ = std::move(boxes);
}

double Scene::shapes_clearance(const Footprint& footprint, const Pose2& pose, double reach) const {
  double best = reach;
  for (const Disc& d : discs_) best = std::min(best, footprint_clearance(footprint, pose, d));
  for (const Box& b : boxes_) {
    // The bounding discs first: a box beyond reach costs no polygon test.
    const double bound = std::hypot(b.x - pose.x, b.y - pose.y) - 0.5 * std::hypot(b.width, b.height) -
                         footprint.radius();
    if (bound >= best) continue;
    best = std::min(best, footprint_clearance(footprint, pose, b));
  }
  return best;
}

double Scene::clearance(const Footprint& footprint, const Pose2& pose, double reach) const {
  if (!(reach > 0.0)) throw_invalid("reach", "> 0", reach);
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw)) {
    throw std::invalid_argument("Scene.clearance: the pose must be finite");
  }
  return std::min(shapes_clearance(footprint, pose, reach),
                  footprint_clearance_to_grid(footprint, pose, map_, reach));
}

double Scene::swept_clearance(const Footprint& footprint, const Pose2& pose, const Twist2& velocity,
                              double dt, double reach, double max_step) const {
  check_step(reach, max_step);
  if (!(std::isfinite(dt) && dt >= 0.0)) throw_invalid("dt", "finite and >= 0", dt);
  if (!std::isfinite(velocity.v) || !std::isfinite(velocity.w)) {
    throw std::invalid_argument("Scene.swept_clearance: the velocity must be finite");
  }
  // A point at distance rho from the centre moves at most (|v| + |w| rho) per second.
  const double travel = (std::abs(velocity.v) + std::abs(velocity.w) * footprint.radius()) * dt;
  const int steps = std::max(1, static_cast<int>(std::ceil(travel / max_step)));
  double best = reach;
  for (int k = 1; k <= steps; ++k) {
    const Pose2 p = integrate_arc(pose, velocity, dt * k / steps);
    best = std::min(best, clearance(footprint, p, reach));
  }
  return best;
}

double Scene::shapes_swept_clearance(const Footprint& footprint, const Pose2& pose,
                                     const std::vector<Disc>& discs_before,
                                     const std::vector<Box>& boxes_before, double reach,
                                     double max_step) const {
  check_step(reach, max_step);
  if (discs_before.size() != discs_.size() || boxes_before.size() != boxes_.size()) {
    throw std::invalid_argument("Scene.shapes_swept_clearance: the shapes before differ in number from now");
  }
  // Each shape at sub-steps of its straight motion from before to now.
  const auto sweep = [&](const auto& before, const auto& now) {
    double least = reach;
    for (size_t i = 0; i < now.size(); ++i) {
      const double dx = now[i].x - before[i].x, dy = now[i].y - before[i].y;
      const int steps = std::max(1, static_cast<int>(std::ceil(std::hypot(dx, dy) / max_step)));
      for (int k = 1; k <= steps; ++k) {
        const double s = static_cast<double>(k) / steps;
        auto shape = now[i];
        shape.x = before[i].x + s * dx;
        shape.y = before[i].y + s * dy;
        least = std::min(least, footprint_clearance(footprint, pose, shape));
      }
    }
    return least;
  };
  return std::min(sweep(discs_before, discs_), sweep(boxes_before, boxes_));
}

double Scene::joint_swept_clearance(const Footprint& footprint, const Pose2& pose, const Twist2& velocity,
                                    double dt, const std::vector<Disc>& discs_before,
                                    const std::vector<Box>& boxes_before, double reach,
                                    double max_step) const {
  check_step(reach, max_step);
  if (!(std::isfinite(dt) && dt >= 0.0)) throw_invalid("dt", "finite and >= 0", dt);
  if (!std::isfinite(velocity.v) || !std::isfinite(velocity.w)) {
    throw std::invalid_argument("Scene.joint_swept_clearance: the velocity must be finite");
  }
  if (discs_before.size() != discs_.size() || boxes_before.size() != boxes_.size()) {
    throw std::invalid_argument("Scene.joint_swept_clearance: the shapes before differ in number from now");
  }
  // 1. Sub-steps: a point of the footprint moves at most (|v| + |w| rho) dt, a shape its
  //    straight line; their sum bounds the relative motion (why both move at once: checking
  //    the robot against where the shapes end finds overlaps at instants when they were
  //    elsewhere, and one against where they began misses those they walked into).
  double shape_travel = 0.0;
  for (size_t i = 0; i < discs_.size(); ++i) {
    shape_travel = std::max(shape_travel, std::hypot(discs_[i].x - discs_before[i].x, discs_[i].y - discs_before[i].y));
  }
  for (size_t i = 0; i < boxes_.size(); ++i) {
    shape_travel = std::max(shape_travel, std::hypot(boxes_[i].x - boxes_before[i].x, boxes_[i].y - boxes_before[i].y));
  }
  const double robot_travel = (std::abs(velocity.v) + std::abs(velocity.w) * footprint.radius()) * dt;
  const int steps = std::max(1, static_cast<int>(std::ceil((robot_travel + shape_travel) / max_step)));
  // 2. At each common instant: the robot on its arc, every shape on its line, and the map.
  double best = reach;
  for (int k = 1; k <= steps; ++k) {
    const double u = static_cast<double>(k) / steps;
    const Pose2 p = integrate_arc(pose, velocity, dt * u);
    best = std::min(best, footprint_clearance_to_grid(footprint, p, map_, reach));
    for (size_t i = 0; i < discs_.size(); ++i) {
      Disc d = discs_[i];
      d.x = discs_before[i].x + u * (discs_[i].x - discs_before[i].x);
      d.y = discs_before[i].y + u * (discs_[i].y - discs_before[i].y);
      best = std::min(best, footprint_clearance(footprint, p, d));
    }
    for (size_t i = 0; i < boxes_.size(); ++i) {
      Box b = boxes_[i];
      b.x = boxes_before[i].x + u * (boxes_[i].x - boxes_before[i].x);
      b.y = boxes_before[i].y + u * (boxes_[i].y - boxes_before[i].y);
      const double bound = std::hypot(b.x - p.x, b.y - p.y) - 0.5 * std::hypot(b.width, b.height) - footprint.radius();
      if (bound >= best) continue;
      best = std::min(best, footprint_clearance(footprint, p, b));
    }
  }
  return best;
}

void Scene::set_shapes(const ObstacleMotion& motion) { motion.shapes(discs_, boxes_); }

std::vector<double> Scene::scan(const Pose2& sensor, const LidarParams& params,
                                std::vector<int>* hits) const {
  return lidar_scan(map_.occupancy(), frame_, sensor, discs_, boxes_, params, &blocks_, hits);
}

}  // namespace hapf
