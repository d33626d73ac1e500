#include "hapf/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hapf {
namespace {

double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// q on the segment p-r, given that the three are collinear.
bool on_segment(Vec2 p, Vec2 q, Vec2 r) {
  return std::min(p.x, r.x) <= q.x && q.x <= std::max(p.x, r.x) && std::min(p.y, r.y) <= q.y &&
         q.y <= std::max(p.y, r.y);
}

int sign(double v) { return (v > 0.0) - (v < 0.0); }

// The polygons' edges cross, or one holds a vertex of the other.
bool polygons_meet(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  const size_t n = a.size(), m = b.size();
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < m; ++j) {
      if (segments_intersect(a[i], a[(i + 1) % n], b[j], b[(j + 1) % m])) return true;
    }
  }
  return point_in_polygon(a[0], b) || point_in_polygon(b[0], a);
}

}  // namespace

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double denom = dx * dx + dy * dy;
  double t = denom == 0.0 ? 0.0 : ((p.x - a.x) * dx + (p.y - a.y) * dy) / denom;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  // The orientation test (Cormen et al., "Introduction to Algorithms", 33.1).
  const int d1 = sign(cross(c, d, a)), d2 = sign(cross(c, d, b));
  const int d3 = sign(cross(a, b, c)), d4 = sign(cross(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && on_segment(c, a, d)) || (d2 == 0 && on_segment(c, b, d)) ||
         (d3 == 0 && on_segment(a, c, b)) || (d4 == 0 && on_segment(a, d, b));
}

double segment_segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (segments_intersect(a, b, c, d)) return 0.0;
  // Apart, two segments are nearest at an end of one of them.
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                   point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
}

bool point_in_polygon(Vec2 p, const std::vector<Vec2>& polygon) {
  bool inside = false;
  const size_t n = polygon.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = polygon[i], b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
      inside = !inside;
    }
  }
  return inside;
}

double point_polygon_boundary_distance(Vec2 p, const std::vector<Vec2>& polygon) {
  double d = std::numeric_limits<double>::infinity();
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) d = std::min(d, point_segment_distance(p, polygon[i], polygon[(i + 1) % n]));
  return d;
}

std::vector<Vec2> box_corners(const Box& box) {
  const double hx = 0.5 * box.width, hy = 0.5 * box.height;
  return {{box.x - hx, box.y - hy}, {box.x + hx, box.y - hy}, {box.x + hx, box.y + hy},
          {box.x - hx, box.y + hy}};
}

double polygon_polygon_clearance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (!polygons_meet(a, b)) {
    // Apart: the nearest points lie on a vertex of one and an edge of the other.
    double d = std::numeric_limits<double>::infinity();
    for (const Vec2& p : a) d = std::min(d, point_polygon_boundary_distance(p, b));
    for (const Vec2& p : b) d = std::min(d, point_polygon_boundary_distance(p, a));
    return d;
  }
  double depth = 1e-12;
  for (const Vec2& p : a) {
    if (point_in_polygon(p, b)) depth = std::max(depth, point_polygon_boundary_distance(p, b));
  }
  for (const Vec2& p : b) {
    if (point_in_polygon(p, a)) depth = std::max(depth, point_polygon_boundary_distance(p, a));
  }
  return -depth;
}

double polygon_disc_clearance(const std::vector<Vec2>& polygon, const Disc& disc) {
  const Vec2 c{disc.x, disc.y};
  const double boundary = point_polygon_boundary_distance(c, polygon);
  if (point_in_polygon(c, polygon)) return -(boundary + disc.radius);
  return boundary - disc.radius;
}

double disc_box_clearance(const Disc& disc, const Box& box) {
  const double hx = 0.5 * box.width, hy = 0.5 * box.height;
  const double dx = std::abs(disc.x - box.x) - hx, dy = std::abs(disc.y - box.y) - hy;
  if (dx <= 0.0 && dy <= 0.0) return std::max(dx, dy) - disc.radius;  // centre inside
  return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0)) - disc.radius;
}

double disc_disc_clearance(const Disc& a, const Disc& b) {
  return std::hypot(a.x - b.x, a.y - b.y) - a.radius - b.radius;
}

}  // namespace hapf
