// Quality measures of a path on a grid: length, clearance, smoothness, potential cost, collisions.
#pragma once

#include "hapf/grid.hpp"

#include <vector>

namespace hapf {

/// A path as N x 2 (row, col) points in cell coordinates (cell (r, c) has its centre at (r, c)).
using PathArray = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;

/// Measures of one path; clearances and potentials are sampled at each point's nearest cell.
struct PathMetrics {
  double length = 0.0;          ///< Sum of segment lengths, in cells.
  double min_clearance = 0.0;   ///< Smallest obstacle distance over the points, in cells.
  double mean_clearance = 0.0;  ///< Mean obstacle distance over the points, in cells.
  double smoothness = 0.0;      ///< Sum of absolute heading changes between segments, radians.
  double potential_cost = 0.0;  ///< Line integral of U along the path (trapezoid rule per segment).
  bool collision_free = true;   ///< No point, nor any sample every 1/4 cell along a segment, on an obstacle or off the grid.
};

/// Metrics of `path` on a map whose obstacles are the cells where `distance` is 0.
PathMetrics path_metrics(const PathArray& path, FieldView distance, FieldView potential);

/// The value of `field` at the nearest cell of point i of `path` (NaN off the grid).
double path_sample(const PathArray& path, Index i, FieldView field);

/// path_sample at every point of `path`.
std::vector<double> path_samples(const PathArray& path, FieldView field);

/// Metrics from one clearance and one potential sample per point of `path`, and its collision test (what path_metrics computes them from).
PathMetrics path_metrics(const PathArray& path, const std::vector<double>& clearance,
                         const std::vector<double>& potential, bool collision_free);

/// True when every point of `path` and every sample every 1/4 cell along its segments is a free cell.
bool path_collision_free(const PathArray& path, FieldView distance);

/// True when (row1, col1) and every sample each 1/4 cell from (row0, col0) to it lie on free cells of the grid.
bool segment_collision_free(double row0, double col0, double row1, double col1,
                            FieldView distance);

}  // namespace hapf
