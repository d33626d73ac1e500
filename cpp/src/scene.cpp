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

void Scene::set_shapes(const ObstacleMotion& motion) { motion.shapes(discs_, boxes_); }

std::vector<double> Scene::scan(const Pose2& sensor, const LidarParams& params,
                                std::vector<int>* hits) const {
  return lidar_scan(map_.occupancy(), frame_, sensor, discs_, boxes_, params, &blocks_, hits);
}

}  // namespace hapf
