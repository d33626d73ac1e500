// The simulator's truth: the static map, where every obstacle's true shape is now, and
// the per-step geometry asked of it (a footprint's clearance, swept over a motion, and a
// lidar's scan). A controller never reads it: the robot sees it only through its sensors.
#pragma once

#include "hapf/footprint.hpp"
#include "hapf/grid.hpp"
#include "hapf/grid_ray.hpp"
#include "hapf/lidar.hpp"
#include "hapf/obstacle_motion.hpp"
#include "hapf/robot_model.hpp"
#include "hapf/shapes.hpp"

#include <vector>

namespace hapf {

/// The static map and the obstacles' true shapes at one instant.
class Scene {
 public:
  /// A scene over `map` (copied) with no shapes.
  explicit Scene(GridMap map);

  /// The static map.
  const GridMap& map() const { return map_; }
  /// The grid's placement.
  const GridFrame& frame() const { return frame_; }
  /// The discs now.
  const std::vector<Disc>& discs() const { return discs_; }
  /// The boxes now.
  const std::vector<Box>& boxes() const { return boxes_; }
  /// Replaces the shapes (all checked first: std::invalid_argument on a non-finite or non-positive size).
  void set_shapes(std::vector<Disc> discs, std::vector<Box> boxes);

  /// Signed clearance (metres) of the footprint at `pose` to every shape, cell and the
  /// map's edge: exact below `reach`, at least `reach` otherwise.
  double clearance(const Footprint& footprint, const Pose2& pose, double reach) const;

  /// The least clearance while the robot moves at `velocity` for `dt` from `pose`, the
  /// shapes standing: checked at sub-steps so that no point of the footprint moves more
  /// than `max_step` metres between two checks (the end pose included, the start not).
  double swept_clearance(const Footprint& footprint, const Pose2& pose, const Twist2& velocity,
                         double dt, double reach, double max_step) const;

  /// The least clearance while the shapes move in straight lines from `discs_before` and
  /// `boxes_before` (same order and sizes) to where they are now, the robot standing at
  /// `pose`: sub-steps of at most `max_step` metres of each shape's motion.
  double shapes_swept_clearance(const Footprint& footprint, const Pose2& pose,
                                const std::vector<Disc>& discs_before,
                                const std::vector<Box>& boxes_before, double reach,
                                double max_step) const;

  /// The least clearance while the robot moves on the arc of `velocity` for `dt` from
  /// `pose` and, at the same time, the shapes move in straight lines from `discs_before`
  /// and `boxes_before` (same order and sizes) to where they are now: checked at common
  /// instants, so that between two checks no point of the footprint moves more than
  /// `max_step` metres relative to any shape (the end included, the start not).
  double joint_swept_clearance(const Footprint& footprint, const Pose2& pose, const Twist2& velocity,
                               double dt, const std::vector<Disc>& discs_before,
                               const std::vector<Box>& boxes_before, double reach, double max_step) const;

  /// The shapes from where the obstacles of `motion` are now.
  void set_shapes(const ObstacleMotion& motion);

  /// A lidar's scan from `sensor`: the static map's cells and the shapes now; `hits`, when
  /// given, the shape each beam's range came from (as lidar_scan gives it).
  std::vector<double> scan(const Pose2& sensor, const LidarParams& params,
                           std::vector<int>* hits = nullptr) const;

 private:
  double shapes_clearance(const Footprint& footprint, const Pose2& pose, double reach) const;

  GridMap map_;
  GridFrame frame_;
  BlockOccupancy blocks_;  // the static map's, for the scans
  std::vector<Disc> discs_;
  std::vector<Box> boxes_;
};

}  // namespace hapf
