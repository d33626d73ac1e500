// The local planners' view of the robot's belief: the distance field of its costmap
// (built from scans), read as Nav2's inflation costs and as the footprint's collisions.
//
// A local planner asks two things of a pose: does the footprint meet an obstacle there
// (a rollout through it is discarded), and how close to one is it (the obstacle critic's
// cost). Both come from the belief's distance transform, in cells, so that no planner
// keeps a costmap of its own:
// - collision: a disc collides where its centre's cell is within radius + margin cells
//   of an occupied cell's centre (the configuration space the global planners use); a
//   polygon where its centre's cell is within inscribed radius + margin, or a sample of
//   it (its outline half a cell apart, its inside a cell apart) lies in a cell within
//   max(margin + 1/2, 1.5) cells of one. The polygon's test is conservative: any
//   overlap of the true polygon with an occupied square is a collision (the square's
//   cell or a neighbour holds a sample). Why the margin: a cell's centre may lie up to
//   half a diagonal (0.71 cell) from the true edge of an occupied square. Off the map is
//   a collision (the map's edge).
// - cost: Nav2's InflationLayer::computeCost at the centre's distance d (metres):
//   253 within the inscribed radius, 252 exp(-k (d - inscribed)) within inflation_radius,
//   0 beyond (Nav2's nav2_costmap_2d, "Inflation Layer Parameters").
#pragma once

#include "hapf/footprint.hpp"
#include "hapf/grid.hpp"
#include "hapf/params.hpp"
#include "hapf/robot_model.hpp"

#include <vector>

namespace hapf {

// The costmap's reading, X(type, name, default, rule, doc). Nav2's names and defaults.
#define HAPF_LOCAL_COSTMAP_PARAMS(X)                                                          \
  X(double, inflation_radius, 0.55, rules::finite_non_negative,                              \
    "Metres from an obstacle within which the inflation cost is above 0 (Nav2's).")          \
  X(double, cost_scaling_factor, 3.0, rules::finite_positive,                                \
    "Exponential decay of the inflation cost with distance, 1/m (Nav2's).")                  \
  X(double, collision_margin, 1.0, rules::finite_non_negative,                               \
    "Cells added to the footprint when it is checked against the occupied cells' centres.")

/// How the local planners read the belief's distance field.
struct LocalCostmapParams {
  HAPF_DECLARE_PARAMS(LocalCostmapParams, HAPF_LOCAL_COSTMAP_PARAMS)

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const { validate_params(*this); }
};

/// The belief's distance field (cells, placed by `frame`) with the robot's footprint:
/// collisions and Nav2 costs of poses. Holds a view of `distance`, which must outlive it.
class LocalCostmap {
 public:
  /// std::invalid_argument when distance's shape is not the frame's, or on bad params.
  LocalCostmap(FieldView distance, const GridFrame& frame, const Footprint& footprint,
               const LocalCostmapParams& params = {});

  /// The grid's placement.
  const GridFrame& frame() const { return frame_; }
  /// The footprint.
  const Footprint& footprint() const { return footprint_; }
  /// The parameters.
  const LocalCostmapParams& params() const { return params_; }

  /// Metres from the cell holding (x, y) to the nearest occupied cell's centre (0 off the map).
  double obstacle_distance(double x, double y) const {
    const Cell c = frame_.cell_of(x, y);
    if (c.row < 0 || c.col < 0 || c.row >= frame_.rows || c.col >= frame_.cols) return 0.0;
    return distance_(c.row, c.col) * frame_.resolution;
  }
  /// True when the footprint at `pose` meets an obstacle (or the map's edge).
  bool in_collision(const Pose2& pose) const;
  /// The least slack of the collision tests at `pose`, cells: the centre's distance less
  /// inscribed radius + margin, and (a polygon) each sample's cell distance less
  /// max(margin + 1/2, 1.5). In collision exactly when <= 0 (in_collision, which stops
  /// at the first test that decides).
  double slack(const Pose2& pose) const;
  /// Metres from the centre at `pose` to the map's edge (negative off the map).
  double edge_distance(const Pose2& pose) const;
  /// free_motion for a pose whose slack is known.
  double motion_of_slack(const Pose2& pose, double slack_cells) const;
  /// Metres every point of the footprint may move from `pose` (the centre's travel plus
  /// the radius times the turn) with every pose on the way free: 0 when `pose` is in
  /// collision or at its edge. Each test's cell distance changes by at most a point's
  /// motion plus two half-diagonals (each point's cell centre lies within 0.71 cell of
  /// it); the least slack of the tests, less that, is the motion allowed, and no more
  /// than keeps the footprint on the map. Why: a rollout then checks its poses only where
  /// obstacles are near, and near them only as often as the slack requires.
  double free_motion(const Pose2& pose) const;
  /// Metres the centre may travel from `pose`, turning as it likes, with every pose on
  /// the way free (0 when `pose` is near an obstacle): the centre cell's distance less
  /// the footprint's quick-free radius and two half-diagonals of quantisation, and no
  /// farther than keeps the footprint on the map. Why beside free_motion: far from
  /// obstacles a turn costs nothing.
  double free_travel(const Pose2& pose) const;
  /// Nav2's inflation cost (0 to 253) of the centre's distance at `pose`.
  double cost(const Pose2& pose) const;
  /// Nav2's inflation cost (0 to 254) of a distance in metres from an obstacle.
  double cost_of_distance(double metres) const;

 private:
  FieldView distance_;
  GridFrame frame_;
  Footprint footprint_;
  LocalCostmapParams params_;
  std::vector<Vec2> samples_;  // the polygon's outline half a cell apart, its inside a cell apart,
                               // farthest from the centre first
  std::vector<double> reach_;  // each sample's distance from the centre, cells
  double inscribed_cells_ = 0.0;
  double quick_free_cells_ = 0.0;  // beyond this centre distance no outline point can collide
};

}  // namespace hapf
