// A diff drive's braking guard on its belief: the command, or a slower one along the same
// turn, or a stop, whichever first keeps the robot's centre out of the configuration
// space over its stopping distance plus two steps. Why: an obstacle the scan has just
// revealed, or one that moved in since the plan, may lie on the way.
#pragma once

#include "hapf/grid_ray.hpp"
#include "hapf/obstacle_layer.hpp"
#include "hapf/robot_model.hpp"
#include "hapf/shapes.hpp"

#include <vector>

namespace hapf {

/// What the guard chose: the command and the centre's predicted points (x, y).
struct GuardedCommand {
  Twist2 command;            ///< Within the dynamic window.
  std::vector<Vec2> points;  ///< The centre after each dt of the horizon.
};

/// The guarded command for `state` asking `command`, on the belief's `distance` (cells;
/// the configuration space is distance <= threshold, the grid's edge a wall:
/// distance_within_grid) placed by `frame`. The scales 1,
/// 0.5, 0.25 and 0 of the speed are tried in turn, each clipped to the window. Outside the
/// configuration space a scale is taken when every predicted cell is out of it; inside it
/// (an obstacle came close), when the first predicted cell is no nearer an obstacle.
/// When none is (too late to stop), the slowest the window reaches.
///
/// With the scans' `layer` and `mark_speed` > 0 (m/s), a predicted point k steps ahead
/// must also keep `radius` + mark_speed k dt metres from every mark younger than
/// `mark_age` updates (ObstacleLayer::young: what may be walking): those are taken to
/// close in at that speed. Already within that margin of one (a person came close), a
/// scale is taken only when the first predicted point is farther from them than the
/// robot is now. `movers` (discs, metres) are obstacles known to move (the range oracle
/// reports them): they are kept from in the same way, from their edges.
GuardedCommand guard_command(const FieldView& distance, const GridFrame& frame, double threshold,
                             const RobotState& state, const Twist2& command, double dt,
                             const DiffDriveLimits& limits, const ObstacleLayer* layer = nullptr,
                             std::int64_t mark_age = 10, double radius = 0.0,
                             double mark_speed = 0.0, const std::vector<Disc>* movers = nullptr);

}  // namespace hapf
