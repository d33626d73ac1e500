// A ray's exact traversal of a grid's cells, in the order it crosses them.
//
// Reference: J. Amanatides and A. Woo, "A Fast Voxel Traversal Algorithm for Ray
// Tracing", Eurographics 1987: from the cell holding the ray's origin, step to whichever
// neighbour's boundary the ray meets first. Cells are the squares of the ROS map frame
// (grid.hpp): column c spans x in [origin_x + c res, origin_x + (c + 1) res), and row r
// spans y from the bottom, row rows - 1 being the lowest.
#pragma once

#include "hapf/grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace hapf {

/// Calls visit(row, col, t_enter, t_exit) for every cell the ray from (x, y) along the
/// unit direction (dx, dy) crosses within [0, max_range] metres, nearest first, where
/// t_enter and t_exit are the distances (metres) at which it enters and leaves the
/// cell's square. The visit returns true to stop. Cells off the grid are not visited: a
/// ray from outside starts where it enters the grid.
template <typename Visit>
void traverse_grid_ray(const GridFrame& g, double x, double y, double dx, double dy,
                       double max_range, Visit&& visit) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  // 1. Grid units: the grid is the box [0, cols] x [0, rows], y counted from the bottom.
  const double px = (x - g.origin_x) / g.resolution, py = (y - g.origin_y) / g.resolution;
  const double t_max = max_range / g.resolution;
  const double n[2] = {static_cast<double>(g.cols), static_cast<double>(g.rows)};
  const double p[2] = {px, py}, d[2] = {dx, dy};
  // 2. Clip the ray to the grid (the slab test), so that it starts on the grid.
  double t0 = 0.0, t1 = t_max;
  for (int a = 0; a < 2; ++a) {
    if (d[a] == 0.0) {
      if (p[a] < 0.0 || p[a] >= n[a]) return;
      continue;
    }
    const double ta = (0.0 - p[a]) / d[a], tb = (n[a] - p[a]) / d[a];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  if (!(t0 <= t1)) return;
  // 3. The first cell, and the distances to the first column and row boundaries.
  Index i = std::clamp<Index>(static_cast<Index>(std::floor(px + t0 * dx)), 0, g.cols - 1);
  Index j = std::clamp<Index>(static_cast<Index>(std::floor(py + t0 * dy)), 0, g.rows - 1);
  const Index step_i = dx > 0.0 ? 1 : -1, step_j = dy > 0.0 ? 1 : -1;
  const double delta_x = dx != 0.0 ? 1.0 / std::abs(dx) : inf;
  const double delta_y = dy != 0.0 ? 1.0 / std::abs(dy) : inf;
  double next_x = dx > 0.0   ? (static_cast<double>(i + 1) - px) / dx
                  : dx < 0.0 ? (static_cast<double>(i) - px) / dx
                             : inf;
  double next_y = dy > 0.0   ? (static_cast<double>(j + 1) - py) / dy
                  : dy < 0.0 ? (static_cast<double>(j) - py) / dy
                             : inf;
  // 4. Step to the neighbour whose boundary comes first, until the range or the grid ends.
  double t = t0;
  for (;;) {
    const double t_exit = std::min({next_x, next_y, t1});
    if (visit(g.rows - 1 - j, i, t * g.resolution, t_exit * g.resolution)) return;
    if (t_exit >= t1) return;
    if (next_x < next_y) {
      i += step_i;
      t = next_x;
      next_x += delta_x;
      if (i < 0 || i >= g.cols) return;
    } else {
      j += step_j;
      t = next_y;
      next_y += delta_y;
      if (j < 0 || j >= g.rows) return;
    }
  }
}

/// Which blocks of `block` x `block` cells hold an occupied cell, aligned to the grid's
/// lower-left corner, so that a ray can pass an empty block in one step.
class BlockOccupancy {
 public:
  /// The blocks of `occupancy` (nonzero: occupied) placed by `frame`.
  BlockOccupancy(const OccupancyView& occupancy, const GridFrame& frame, Index block = 8);
  /// The coarse grid of blocks (it may overhang the grid's top and right edges).
  const GridFrame& coarse() const { return coarse_; }
  /// True when the block at coarse (row, col) holds an occupied cell.
  bool any(Index row, Index col) const { return any_[static_cast<size_t>(row * coarse_.cols + col)] != 0; }

 private:
  GridFrame coarse_;
  std::vector<std::uint8_t> any_;
};

/// The distance (metres) at which the ray from (x, y) along the unit (dx, dy) first enters
/// an occupied cell's square within max_range, or +inf: the blocks without an occupied
/// cell are crossed in one step, the others cell by cell (the same cells, the same answer
/// as traverse_grid_ray on the fine grid).
double first_occupied_hit(const OccupancyView& occupancy, const GridFrame& frame,
                          const BlockOccupancy& blocks, double x, double y, double dx, double dy,
                          double max_range);

}  // namespace hapf
