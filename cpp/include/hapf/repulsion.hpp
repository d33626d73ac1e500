// The repulsion on a robot summed over the occupied cells near it, for a local APF on a
// metric grid.
//
// Khatib's term (1/d - 1/d0) along the way away from every occupied cell within d0 of the
// robot's edge is summed; the push's size is `cap` times how one-sided the cells are
// (|sum| / sum of the weights) times how near the nearest is ((d0 - d_min) / d0). Why a
// sum over the cells, not the nearest obstacle's gradient: between the jambs of a door the
// nearest cell flips from one side to the other with a centimetre of motion, and its
// gradient with it; the sum cancels there, and pushes straight off a lone wall. Reference:
// O. Khatib, "Real-Time Obstacle Avoidance for Manipulators and Mobile Robots", IJRR 5(1),
// 1986.
#pragma once

#include "hapf/grid_ray.hpp"
#include "hapf/shapes.hpp"

namespace hapf {

/// The push (row, col components, cells' axes) on a robot of `radius` metres at (x, y)
/// from the occupied cells of `occupancy` (placed by `frame`) within `influence` metres of
/// its edge; zero when none are.
Vec2 summed_repulsion(const OccupancyView& occupancy, const GridFrame& frame, double x, double y,
                      double radius, double influence, double cap);

}  // namespace hapf
