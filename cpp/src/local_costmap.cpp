#include "hapf/local_costmap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hapf {

LocalCostmap::LocalCostmap(FieldView distance, const GridFrame& frame, const Footprint& footprint,
                           const LocalCostmapParams& params)
    : distance_(distance), frame_(frame), footprint_(footprint), params_(params) {
  params_.validate();
  if (distance.rows() != frame.rows || distance.cols() != frame.cols) {
    throw std::invalid_argument("distance must be " + std::to_string(frame.rows) + " x " +
                                std::to_string(frame.cols) + " (the grid's shape), got " +
                                std::to_string(distance.rows()) + " x " + std::to_string(distance.cols()));
  }
  const double res = frame.resolution;
  inscribed_cells_ = footprint.inscribed_radius() / res;
  if (!footprint.is_disc()) {
    const auto& v = footprint.vertices();
    for (size_t i = 0; i < v.size(); ++i) {
      const Vec2 a = v[i], b = v[(i + 1) % v.size()];
      const double length = std::hypot(b.x - a.x, b.y - a.y);
      const int pieces = std::max(1, static_cast<int>(std::ceil(length / (0.5 * res))));
      for (int k = 0; k < pieces; ++k) {
        const double s = static_cast<double>(k) / pieces;
        samples_.push_back({a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)});
      }
    }
    // The inside, on a lattice one cell apart, but the inscribed disc (the centre's test).
    double lo_x = v[0].x, hi_x = v[0].x, lo_y = v[0].y, hi_y = v[0].y;
    for (const Vec2& p : v) {
      lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x);
      lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
    }
    for (double x = lo_x + 0.5 * res; x < hi_x; x += res) {
      for (double y = lo_y + 0.5 * res; y < hi_y; y += res) {
        if (std::hypot(x, y) > footprint.inscribed_radius() && point_in_polygon({x, y}, v)) {
          samples_.push_back({x, y});
        }
      }
    }
  }
  // Farthest first: free_motion bounds the nearer ones from the centre's distance.
  std::sort(samples_.begin(), samples_.end(), [](const Vec2& a, const Vec2& b) {
    return a.x * a.x + a.y * a.y > b.x * b.x + b.y * b.y;
  });
  for (const Vec2& q : samples_) reach_.push_back(std::hypot(q.x, q.y) / res);
  // A point of the outline lies within the circumscribed radius of the centre; its cell's
  // distance is at least the centre cell's minus that radius and one cell diagonal.
  quick_free_cells_ = footprint.radius() / res + std::max(params_.collision_margin + 0.5, 1.5) + 1.5;
}

double LocalCostmap::edge_distance(const Pose2& pose) const {
  const double res = frame_.resolution;
  return std::min(
      std::min(pose.x - frame_.origin_x, frame_.origin_x + static_cast<double>(frame_.cols) * res - pose.x),
      std::min(pose.y - frame_.origin_y, frame_.origin_y + static_cast<double>(frame_.rows) * res - pose.y));
}

bool LocalCostmap::in_collision(const Pose2& pose) const {
  const double res = frame_.resolution;
  const double margin = params_.collision_margin;
  const double centre = obstacle_distance(pose.x, pose.y) / res;
  if (centre <= inscribed_cells_ + margin) return true;
  if (footprint_.is_disc()) return false;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  // The bound below knows no map edge: near the edge every sample is looked at.
  const bool on_map = edge_distance(pose) > footprint_.radius() + res;
  // A sample's cell within margin + 1/2 of an occupied one: with samples at most a cell
  // apart, an occupied square that the footprint overlaps holds a sample or neighbours
  // one (the square's own cell or one of its eight neighbours: distance <= 1.42).
  const double near = std::max(margin + 0.5, 1.5);
  for (size_t i = 0; i < samples_.size(); ++i) {
    // Farthest first: a sample's cell distance is at least the centre's less its reach
    // and two half-diagonals, so once that clears `near` every nearer sample does too.
    if (on_map && centre - reach_[i] - 1.5 > near) return false;
    const Vec2& p = samples_[i];
    const double x = pose.x + c * p.x - s * p.y, y = pose.y + s * p.x + c * p.y;
    if (obstacle_distance(x, y) / res <= near) return true;
  }
  return false;
}

double LocalCostmap::slack(const Pose2& pose) const {
  const double res = frame_.resolution;
  const double margin = params_.collision_margin;
  const double centre = obstacle_distance(pose.x, pose.y) / res;
  // The slack of each test, cells: the centre's, then the samples' (a polygon).
  double slack = centre - inscribed_cells_ - margin;
  if (!footprint_.is_disc()) {
    const double near = std::max(margin + 0.5, 1.5);
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    const bool on_map = edge_distance(pose) > footprint_.radius() + res;
    for (size_t i = 0; i < samples_.size(); ++i) {
      // A sample's slack is at least the centre's distance less its reach and the
      // quantisation: once that bound is no tighter, neither is any nearer sample's.
      if (on_map && centre - reach_[i] - 1.5 - near >= slack) break;
      const Vec2& p = samples_[i];
      const double x = pose.x + c * p.x - s * p.y, y = pose.y + s * p.x + c * p.y;
      slack = std::min(slack, obstacle_distance(x, y) / res - near);
    }
  }
  return slack;
}

double LocalCostmap::free_motion(const Pose2& pose) const { return motion_of_slack(pose, slack(pose)); }

double LocalCostmap::motion_of_slack(const Pose2& pose, double slack_cells) const {
  // Each test's cell distance changes by at most a point's motion plus two
  // half-diagonals (1.5 cells, rounded up); the map's edge is an obstacle too.
  const double res = frame_.resolution;
  const double to_edge = edge_distance(pose);
  return std::max(0.0, std::min((slack_cells - 1.5) * res, to_edge - footprint_.radius() - 0.5 * res));
}

double LocalCostmap::free_travel(const Pose2& pose) const {
  const double res = frame_.resolution;
  const double centre = obstacle_distance(pose.x, pose.y) / res;
  const double to_edge = edge_distance(pose);
  return std::max(0.0, std::min((centre - quick_free_cells_ - 1.5) * res,
                                to_edge - footprint_.radius() - 0.5 * res));
}

double LocalCostmap::cost_of_distance(double metres) const {
  if (metres <= 0.0) return 254.0;
  const double inscribed = footprint_.inscribed_radius();
  if (metres <= inscribed) return 253.0;
  if (metres > params_.inflation_radius) return 0.0;
  return 252.0 * std::exp(-params_.cost_scaling_factor * (metres - inscribed));
}

double LocalCostmap::cost(const Pose2& pose) const {
  return std::min(253.0, cost_of_distance(obstacle_distance(pose.x, pose.y)));
}

}  // namespace hapf
