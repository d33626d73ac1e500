#include "hapf/obstacle_motion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hapf {

ObstacleMotion::ObstacleMotion(const GridMap& grid, FieldArray static_distance,
                               std::vector<MovingObstacle> obstacles)
    : frame_(grid.frame()), distance_(std::move(static_distance)), obstacles_(std::move(obstacles)) {
  if (distance_.rows() != frame_.rows || distance_.cols() != frame_.cols) {
    throw std::invalid_argument("ObstacleMotion: the distance transform's shape differs from the map's");
  }
  for (size_t i = 0; i < obstacles_.size(); ++i) {
    const MovingObstacle& o = obstacles_[i];
    const std::string at = "obstacle " + std::to_string(i);
    const bool sized = o.disc ? std::isfinite(o.radius) && o.radius > 0.0
                              : std::isfinite(o.width) && o.width > 0.0 && std::isfinite(o.height) && o.height > 0.0;
    if (!sized || !std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.vx) || !std::isfinite(o.vy)) {
      throw std::invalid_argument(at + ": needs a finite position and velocity and a size > 0");
    }
    if (o.type == MotionType::Patrol && (o.waypoints.size() < 2 || !(o.speed > 0.0))) {
      throw std::invalid_argument(at + ": a patrol needs two or more waypoints and a speed > 0");
    }
    if (o.type == MotionType::RandomWalk) ++random_walks_;
    if (o.type == MotionType::Replay) {
      if (o.track.empty()) throw std::invalid_argument(at + ": a replay needs a track of one or more samples");
      for (size_t k = 0; k < o.track.size(); ++k) {
        const TrackSample& q = o.track[k];
        if (!std::isfinite(q.t) || !std::isfinite(q.x) || !std::isfinite(q.y)) {
          throw std::invalid_argument(at + ": track sample " + std::to_string(k) + " is not finite");
        }
        if (k > 0 && !(q.t > o.track[k - 1].t)) {
          throw std::invalid_argument(at + ": the track's times must increase (sample " + std::to_string(k) + ")");
        }
      }
      replay_at(obstacles_[i], 0.0);
    }
  }
}

void replay_at(MovingObstacle& o, double t) {
  const std::vector<TrackSample>& track = o.track;
  // Why the tolerance: the clock is a sum of steps' dt, so ten steps of 0.1 s come to
  // 0.9999999999999999 s, and a sample at 1.0 s must count as reached.
  constexpr double kTimeTolerance = 1e-9;
  o.present = track.front().t - kTimeTolerance <= t && t <= track.back().t + kTimeTolerance;
  // 1. The segment [k - 1, k] that holds t (the ends hold the first and last samples).
  const auto after = std::upper_bound(track.begin(), track.end(), t,
                                      [](double value, const TrackSample& q) { return value < q.t; });
  if (after == track.begin() || after == track.end()) {
    const TrackSample& end = after == track.begin() ? track.front() : track.back();
    o.x = end.x;
    o.y = end.y;
    o.vx = o.vy = 0.0;
    return;
  }
  // 2. Linear interpolation along it; its slope is the velocity.
  const TrackSample& a = *(after - 1);
  const TrackSample& b = *after;
  const double span = b.t - a.t;
  const double u = (t - a.t) / span;
  o.x = a.x + u * (b.x - a.x);
  o.y = a.y + u * (b.y - a.y);
  o.vx = (b.x - a.x) / span;
  o.vy = (b.y - a.y) / span;
}

bool ObstacleMotion::blocked(const MovingObstacle& o, double x, double y) const {
  // Real (row, col), then the map's edge.
  const double col = frame_.col_of(x);
  const double row = frame_.row_of(y);
  const double half = o.disc ? o.radius : std::hypot(o.width, o.height) / 2;
  const double extent = half / frame_.resolution;
  if (!(extent <= row + 0.5 && row + 0.5 <= static_cast<double>(frame_.rows) - extent &&
        extent <= col + 0.5 && col + 0.5 <= static_cast<double>(frame_.cols) - extent)) {
    return true;
  }
  const Cell nearest = frame_.nearest_cell(x, y);
  return distance_(nearest.row, nearest.col) - 1.42 < extent;
}

void ObstacleMotion::step(double dt, const std::vector<double>& turns) {
  if (!(std::isfinite(dt) && dt > 0.0)) throw_invalid("dt", "finite and > 0", dt);
  if (static_cast<Index>(turns.size()) != random_walks_) {
    throw std::invalid_argument("ObstacleMotion.step: " + std::to_string(turns.size()) + " turns for " +
                                std::to_string(random_walks_) + " random walks");
  }
  size_t next_turn = 0;
  time_ += dt;
  for (MovingObstacle& o : obstacles_) {
    switch (o.type) {
      case MotionType::Static:
        continue;
      case MotionType::Replay:
        replay_at(o, time_);
        continue;
      case MotionType::Scripted:
        continue;  // the caller moves it (set_scripted)
      case MotionType::Patrol: {
        const Vec2 target = o.waypoints[static_cast<size_t>(o.leg) % o.waypoints.size()];
        const double gx = target.x - o.x, gy = target.y - o.y;
        const double dist = std::sqrt(gx * gx + gy * gy);
        if (dist <= o.speed * dt) {
          o.x = target.x;
          o.y = target.y;
          ++o.leg;
        } else {
          o.x = o.x + gx / dist * o.speed * dt;
          o.y = o.y + gy / dist * o.speed * dt;
        }
        continue;
      }
      case MotionType::RandomWalk: {
        // A heading that drifts: the turn drawn for this step rotates the velocity.
        const double turn = turns[next_turn++];
        const double c = std::cos(turn), s = std::sin(turn);
        const double vx = c * o.vx - s * o.vy, vy = s * o.vx + c * o.vy;
        o.vx = vx;
        o.vy = vy;
        break;
      }
      case MotionType::Linear:
        break;
    }
    // Linear and random walk: the velocity, else mirrored in x, in y, in both.
    for (const auto& [fx, fy] : {std::pair{1.0, 1.0}, {-1.0, 1.0}, {1.0, -1.0}, {-1.0, -1.0}}) {
      const double vx = o.vx * fx, vy = o.vy * fy;
      const double nx = o.x + vx * dt, ny = o.y + vy * dt;
      if (!blocked(o, nx, ny)) {
        o.vx = vx;
        o.vy = vy;
        o.x = nx;
        o.y = ny;
        break;
      }
    }
  }
}

void ObstacleMotion::set_scripted(Index i, double x, double y, double vx, double vy, bool present) {
  if (i < 0 || i >= static_cast<Index>(obstacles_.size())) {
    throw std::out_of_range("ObstacleMotion.set_scripted: obstacle " + std::to_string(i) + " of " +
                            std::to_string(obstacles_.size()));
  }
  MovingObstacle& o = obstacles_[static_cast<size_t>(i)];
  if (o.type != MotionType::Scripted) {
    throw std::invalid_argument("ObstacleMotion.set_scripted: obstacle " + std::to_string(i) + " is not scripted");
  }
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(vx) || !std::isfinite(vy)) {
    throw std::invalid_argument("ObstacleMotion.set_scripted: the state must be finite");
  }
  o.x = x;
  o.y = y;
  o.vx = vx;
  o.vy = vy;
  o.present = present;
}

void ObstacleMotion::shapes(std::vector<Disc>& discs, std::vector<Box>& boxes) const {
  discs.clear();
  boxes.clear();
  for (const MovingObstacle& o : obstacles_) {
    if (!o.present) continue;
    if (o.disc) discs.push_back({o.x, o.y, o.radius});
    else boxes.push_back({o.x, o.y, o.width, o.height});
  }
}

}  // namespace hapf
