// Paths a robot can follow: line-of-sight shortcutting, then a smoother, both keeping a
// clearance bound, for the path of any planner.
//
// The bound is min_clearance, by default the input's own minimum clearance as its metrics
// report it (the obstacle distance at the nearest cell of each point). A new segment must
// clear the bound exactly: every cell whose square it meets is at least that far from an
// obstacle (and none is an obstacle).
//   Step 1 (shortcutting, "string pulling"): from each kept point, the farthest later
//   point that a straight segment reaches clearing the bound is kept next; where none
//   does, the input's own next segment is kept as it is. A straight segment is never
//   longer than the subpath it replaces.
//   Step 2 (smoothing, in the manner of Nav2's simple smoother): the segments that clear
//   the bound are resampled every `spacing` cells; then, `iterations` times, each
//   interior point moves by smooth_weight (p[i-1] + p[i+1] - 2 p[i]) + data_weight
//   (original[i] - p[i]). A move is kept only if the point's two segments clear the bound
//   and do not grow.
// So the result never collides, no point of it comes closer than the bound (where the
// input's own segments come closer, they are kept unchanged), and it is never longer.
// References: S. M. LaValle, "Planning Algorithms" (2006), section 7.7 (shortcutting);
// ROS Nav2's nav2_smoother SimpleSmoother (smoothing and data weights, with a collision
// check on every move).
#pragma once

#include "hapf/params.hpp"
#include "hapf/path_metrics.hpp"

namespace hapf {

/// The parameters of SmoothParams: X(type, name, default, rule, doc) each (params.hpp).
#define HAPF_SMOOTH_PARAMS(X)                                                                     \
  X(double, min_clearance, -1.0, rules::clearance_or_own,                                        \
    "Cells: no new point or segment comes closer to an obstacle (-1: the input's own).")          \
  X(double, spacing, 0.5, rules::finite_positive, "Cells between the points the smoother moves.") \
  X(int, iterations, 100, rules::count, "Passes of the smoother (0: shortcutting only).")         \
  X(double, smooth_weight, 0.3, rules::unit_interval,                                            \
    "Pull of each point toward its neighbours, in [0, 1].")                                      \
  X(double, data_weight, 0.0, rules::unit_interval,                                              \
    "Pull of each point back toward the resampled input, in [0, 1].")

/// Parameters of smooth_path.
struct SmoothParams {
  HAPF_DECLARE_PARAMS(SmoothParams, HAPF_SMOOTH_PARAMS)

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const { validate_params(*this); }
};

/// A smoothed path with the measures of its input and of itself.
struct SmoothResult {
  PathArray path;          ///< The smoothed path, start and end as in the input.
  PathMetrics before;      ///< Metrics of the input.
  PathMetrics after;       ///< Metrics of the smoothed path.
  double min_clearance;    ///< The bound that was kept, in cells.
  Index shortcut_points;   ///< Points left after shortcutting.
};

/// Shortcutting then smoothing of an (N, 2) path of (row, col) points on `distance` (cells); `potential` is for the metrics only.
SmoothResult smooth_path(const PathArray& path, FieldView distance, FieldView potential,
                         const SmoothParams& params = {});

}  // namespace hapf
