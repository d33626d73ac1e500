// The world's true shapes (metres, the ROS map frame) and the exact distances between
// them: points, segments, convex polygons, discs and axis-aligned boxes.
#pragma once

#include <vector>

namespace hapf {

/// A point or a vector in the plane, metres.
struct Vec2 {
  double x = 0.0;  ///< Metres.
  double y = 0.0;  ///< Metres.
};

/// A disc: centre and radius, metres.
struct Disc {
  double x = 0.0;       ///< Centre x.
  double y = 0.0;       ///< Centre y.
  double radius = 0.0;  ///< Radius (> 0).
};

/// An axis-aligned box: centre and size, metres.
struct Box {
  double x = 0.0;       ///< Centre x.
  double y = 0.0;       ///< Centre y.
  double width = 0.0;   ///< Extent along x (> 0).
  double height = 0.0;  ///< Extent along y (> 0).
};

/// Distance from p to the segment a-b.
double point_segment_distance(Vec2 p, Vec2 a, Vec2 b);

/// True when the closed segments a-b and c-d share a point.
bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

/// Distance between the segments a-b and c-d (0 when they meet).
double segment_segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

/// True when p lies inside the simple polygon (even-odd rule; the boundary is unspecified).
bool point_in_polygon(Vec2 p, const std::vector<Vec2>& polygon);

/// Distance from p to the polygon's boundary.
double point_polygon_boundary_distance(Vec2 p, const std::vector<Vec2>& polygon);

/// The four corners of a box, counter-clockwise from its lower-left.
std::vector<Vec2> box_corners(const Box& box);

/// Signed distance between two simple polygons: the gap between them when apart, and
/// below 0 when they overlap (minus the deepest vertex of one inside the other, or
/// -1e-12 when only their edges cross).
double polygon_polygon_clearance(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

/// Signed distance between a simple polygon and a disc (minus the depth when overlapping).
double polygon_disc_clearance(const std::vector<Vec2>& polygon, const Disc& disc);

/// Signed distance between a disc and a box (minus the depth when overlapping).
double disc_box_clearance(const Disc& disc, const Box& box);

/// Signed distance between two discs.
double disc_disc_clearance(const Disc& a, const Disc& b);

}  // namespace hapf
