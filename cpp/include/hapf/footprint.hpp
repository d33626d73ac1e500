// A robot's footprint, a disc or a simple polygon in the robot frame (x forward, y left,
// as Nav2's `footprint` parameter), and its exact signed clearance at a pose to the
// world's true shapes and to a grid's occupied cells (each a square).
#pragma once

#include "hapf/grid.hpp"
#include "hapf/robot_model.hpp"
#include "hapf/shapes.hpp"

#include <vector>

namespace hapf {

/// A disc of `radius` about the robot's centre, or a simple polygon that contains it.
class Footprint {
 public:
  /// A disc; std::invalid_argument unless radius is finite and > 0.
  static Footprint disc(double radius);
  /// A polygon in the robot frame (metres); std::invalid_argument unless it has 3 or more
  /// finite vertices, is simple (no edge meets another but its neighbours, at their shared
  /// vertex), and holds the robot's centre strictly inside.
  static Footprint polygon(std::vector<Vec2> vertices);

  /// True for a disc.
  bool is_disc() const { return vertices_.empty(); }
  /// The disc's radius, or the polygon's circumscribed radius about the centre.
  double radius() const { return radius_; }
  /// The largest disc about the centre inside the footprint.
  double inscribed_radius() const { return inscribed_; }
  /// The polygon's vertices in the robot frame (empty for a disc).
  const std::vector<Vec2>& vertices() const { return vertices_; }
  /// The polygon's vertices in the world at `pose`.
  std::vector<Vec2> placed(const Pose2& pose) const;

 private:
  Footprint() = default;
  std::vector<Vec2> vertices_;
  double radius_ = 0.0;
  double inscribed_ = 0.0;
};

/// Signed clearance of the footprint at `pose` to a disc: the gap, below 0 on overlap.
double footprint_clearance(const Footprint& footprint, const Pose2& pose, const Disc& disc);
/// Signed clearance of the footprint at `pose` to a box: the gap, below 0 on overlap.
double footprint_clearance(const Footprint& footprint, const Pose2& pose, const Box& box);

/// Signed clearance of the footprint at `pose` to the map's occupied cells (each the
/// square it covers) and to the map's edge, in metres; `reach` caps the search: the
/// result is exact when below `reach`, and `reach` when nothing lies nearer.
double footprint_clearance_to_grid(const Footprint& footprint, const Pose2& pose,
                                   const GridMap& map, double reach);

}  // namespace hapf
