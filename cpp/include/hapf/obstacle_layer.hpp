// A costmap's obstacle layer built from scans, as Nav2's ObstacleLayer does
// (nav2_costmap_2d/plugins/obstacle_layer.cpp): each scan first clears the cells its rays
// cross up to their hit (or raytrace_max_range), then marks the cells of its hits nearer
// than obstacle_max_range. So a person who walks on leaves no trail once rays pass
// through where they stood. The static map is known and never cleared.
#pragma once

#include "hapf/dynamic_map.hpp"
#include "hapf/grid_ray.hpp"
#include "hapf/lidar.hpp"
#include "hapf/params.hpp"

#include <vector>

namespace hapf {

// X(type, name, default, rule, doc), with Nav2's defaults and names.
#define HAPF_OBSTACLE_LAYER_PARAMS(X)                                                      \
  X(double, obstacle_max_range, 2.5, rules::finite_positive,                              \
    "Metres: hits nearer than this are marked.")                                          \
  X(double, raytrace_max_range, 3.0, rules::finite_positive,                              \
    "Metres: rays clear the cells they cross up to their hit or this range.")

/// Parameters of the obstacle layer (metres).
struct ObstacleLayerParams {
  HAPF_DECLARE_PARAMS(ObstacleLayerParams, HAPF_OBSTACLE_LAYER_PARAMS)

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const { validate_params(*this); }
};

/// The marks of the scans so far over a static map, applied to a robot's DynamicMap.
class ObstacleLayer {
 public:
  /// A layer over `static_occupancy` (the known map, copied) placed by `frame`.
  ObstacleLayer(const OccupancyView& static_occupancy, const GridFrame& frame,
                const ObstacleLayerParams& params = {});

  /// One scan from the sensor at `sensor` with the beam geometry of `lidar` (beams,
  /// fov): clears, then marks, and applies the cells that changed to `map` in one update
  /// (a marked cell becomes an obstacle, a cleared mark free; static cells never change).
  /// Throws std::invalid_argument when the ranges are not `lidar.beams` long or the map
  /// is not the layer's shape, before anything changes.
  MapUpdate update(DynamicMap& map, const Pose2& sensor, const std::vector<double>& ranges,
                   const LidarParams& lidar);

  /// Clears every mark whose cell's centre is farther than `reset_distance` metres from
  /// world (x, y), and applies the cells freed to `map` in one update (returned): Nav2's
  /// ClearCostmapExceptRegion, the recovery its navigator runs when no plan is found. Why:
  /// rays clear only within raytrace_max_range, so the marks of people who stood or
  /// walked by farther off stay, and may close every way to the goal. Throws
  /// std::invalid_argument when the map is not the layer's shape or (x, y) or the
  /// distance is not finite (or is negative), before anything changes.
  MapUpdate clear_beyond(DynamicMap& map, double x, double y, double reset_distance);

  /// 1 where a scan's hit is marked now.
  const OccupancyArray& marks() const { return marks_; }
  /// 1 where a mark was made within the last `updates` updates, is still marked, and has no
  /// static cell or older mark beside it (4-neighbours): what moves keeps making new marks,
  /// what stands lets its marks age, and the noise at a standing thing's face marks cells
  /// beside it.
  OccupancyArray young_marks(std::int64_t updates) const;
  /// True when (row, col) is one of young_marks(updates) (in bounds, unchecked).
  bool young(Index row, Index col, std::int64_t updates) const;
  /// Updates so far.
  std::int64_t updates() const { return updates_; }
  /// The parameters.
  const ObstacleLayerParams& params() const { return params_; }

 private:
  OccupancyArray static_;
  OccupancyArray marks_;
  Eigen::Array<std::int64_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> marked_at_;  // update of each mark
  std::int64_t updates_ = 0;
  GridFrame frame_;
  ObstacleLayerParams params_;
};

}  // namespace hapf
