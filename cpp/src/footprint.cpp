#include "hapf/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hapf {

Footprint Footprint::disc(double radius) {
  if (!(std::isfinite(radius) && radius > 0.0)) throw_invalid("radius", "finite and > 0", radius);
  Footprint f;
  f.radius_ = f.inscribed_ = radius;
  return f;
}

Footprint Footprint::polygon(std::vector<Vec2> vertices) {
  const size_t n = vertices.size();
  if (n < 3) {
    throw std::invalid_argument("footprint must have at least 3 vertices, got " + std::to_string(n));
  }
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(vertices[i].x) || !std::isfinite(vertices[i].y)) {
      throw std::invalid_argument("footprint vertex " + std::to_string(i) + " is not finite");
    }
  }
  // Simple: an edge meets only its two neighbours, and only at the vertex they share.
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = vertices[i], b = vertices[(i + 1) % n];
    if (a.x == b.x && a.y == b.y) {
      throw std::invalid_argument("footprint is not a simple polygon: vertices " + std::to_string(i) +
                                  " and " + std::to_string((i + 1) % n) + " coincide");
    }
    for (size_t j = i + 1; j < n; ++j) {
      const Vec2 c = vertices[j], d = vertices[(j + 1) % n];
      const bool neighbours = j == i + 1 || (i == 0 && j == n - 1);
      if (neighbours) {
        // Adjacent edges share one vertex; they must not fold back over each other.
        const Vec2 shared = j == i + 1 ? b : a;
        const Vec2 p = j == i + 1 ? a : b, q = j == i + 1 ? d : c;
        const double cr = (p.x - shared.x) * (q.y - shared.y) - (p.y - shared.y) * (q.x - shared.x);
        const double dot = (p.x - shared.x) * (q.x - shared.x) + (p.y - shared.y) * (q.y - shared.y);
        if (cr == 0.0 && dot > 0.0) {
          throw std::invalid_argument("footprint is not a simple polygon: edges " + std::to_string(i) +
                                      " and " + std::to_string(j) + " overlap");
        }
      } else if (segments_intersect(a, b, c, d)) {
        throw std::invalid_argument("footprint is not a simple polygon: edges " + std::to_string(i) +
                                    " and " + std::to_string(j) + " cross");
      }
    }
  }
  const Vec2 centre{0.0, 0.0};
  const double inscribed = point_polygon_boundary_distance(centre, vertices);
  if (!point_in_polygon(centre, vertices) || inscribed == 0.0) {
    throw std::invalid_argument(
        "footprint must contain the robot's centre (0, 0) strictly inside (x forward, y left)");
  }
  Footprint f;
  f.inscribed_ = inscribed;
  for (const Vec2& v : vertices) f.radius_ = std::max(f.radius_, std::hypot(v.x, v.y));
  f.vertices_ = std::move(vertices);
  return f;
}

std::vector<Vec2> Footprint::placed(const Pose2& pose) const {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  std::vector<Vec2> out(vertices_.size());
  for (size_t i = 0; i < vertices_.size(); ++i) {
    const Vec2 v = vertices_[i];
    out[i] = {pose.x + c * v.x - s * v.y, pose.y + s * v.x + c * v.y};
  }
  return out;
}

double footprint_clearance(const Footprint& footprint, const Pose2& pose, const Disc& disc) {
  if (footprint.is_disc()) return disc_disc_clearance({pose.x, pose.y, footprint.radius()}, disc);
  // Farther than the circumscribed disc: no need to place the polygon.
  const double bound = std::hypot(disc.x - pose.x, disc.y - pose.y) - disc.radius - footprint.radius();
  if (bound > 0.0) {
    return std::max(bound, polygon_disc_clearance(footprint.placed(pose), disc));
  }
  return polygon_disc_clearance(footprint.placed(pose), disc);
}

double footprint_clearance(const Footprint& footprint, const Pose2& pose, const Box& box) {
  if (footprint.is_disc()) return disc_box_clearance({pose.x, pose.y, footprint.radius()}, box);
  return polygon_polygon_clearance(footprint.placed(pose), box_corners(box));
}

double footprint_clearance_to_grid(const Footprint& footprint, const Pose2& pose,
                                   const GridMap& map, double reach) {
  if (!(reach > 0.0)) throw_invalid("reach", "> 0", reach);
  const double res = map.resolution();
  const Index rows = map.rows(), cols = map.cols();
  const double x0 = map.origin_x(), y0 = map.origin_y();
  const double x1 = x0 + static_cast<double>(cols) * res, y1 = y0 + static_cast<double>(rows) * res;
  const std::vector<Vec2> polygon = footprint.is_disc() ? std::vector<Vec2>{} : footprint.placed(pose);
  // 1. The map's edge is a wall: the distance from each vertex (or the disc) to it.
  double best = reach;
  if (footprint.is_disc()) {
    best = std::min({best, pose.x - x0 - footprint.radius(), x1 - pose.x - footprint.radius(),
                     pose.y - y0 - footprint.radius(), y1 - pose.y - footprint.radius()});
  } else {
    for (const Vec2& v : polygon) best = std::min({best, v.x - x0, x1 - v.x, v.y - y0, y1 - v.y});
  }
  // 2. The occupied cells within reach of the footprint's bounding disc.
  const double extent = footprint.radius() + reach;
  const GridFrame frame = map.frame();
  const Cell low = frame.cell_of(pose.x - extent, pose.y - extent);
  const Cell high = frame.cell_of(pose.x + extent, pose.y + extent);
  const Index c0 = std::max<Index>(0, low.col), c1 = std::min<Index>(cols - 1, high.col);
  const Index r0 = std::max<Index>(0, high.row), r1 = std::min<Index>(rows - 1, low.row);
  const OccupancyArray& occ = map.occupancy();
  for (Index r = r0; r <= r1; ++r) {
    for (Index c = c0; c <= c1; ++c) {
      if (!occ(r, c)) continue;
      const WorldPoint centre = frame.centre(r, c);
      const Box cell{centre.x, centre.y, res, res};
      // The circumscribed disc bounds the distance from below: skip cells beyond the best.
      const double lower = disc_box_clearance({pose.x, pose.y, footprint.radius()}, cell);
      if (lower >= best) continue;
      const double d = footprint.is_disc() ? lower
                                           : polygon_polygon_clearance(polygon, box_corners(cell));
      best = std::min(best, d);
    }
  }
  return best;
}

}  // namespace hapf
