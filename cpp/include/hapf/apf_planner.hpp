// The classic artificial potential field planner: normalised gradient descent on U.
//
// References: O. Khatib, IJRR 5(1), 1986; ../shared/paper/hybrid-apf-paper.md,
// Algorithm 1 and Table 1. Positions are real (row, col) cell coordinates, cell
// (r, c) having its centre at (r, c).
#pragma once

#include "hapf/fields.hpp"
#include "hapf/path_metrics.hpp"

#include <string>

namespace hapf {

/// How the gradient is read at a real-valued position.
enum class GradientSampling {
  NEAREST,   ///< The gradient of the nearest cell, as the paper does.
  BILINEAR,  ///< Bilinear interpolation of the four surrounding cells.
};

/// How an APF run ended.
enum class ApfStatus {
  REACHED,         ///< Within goal_tolerance of the goal.
  LOCAL_MINIMUM,   ///< The gradient vanished away from the goal.
  OSCILLATION,     ///< No net progress: the last oscillation_window steps stayed within oscillation_radius.
  COLLISION,       ///< The next step would enter an obstacle cell or leave the grid.
  MAX_ITERATIONS,  ///< max_iterations steps without reaching the goal or being trapped.
  START_BLOCKED,   ///< The start cell is an obstacle.
  TIME_LIMIT,      ///< time_limit seconds passed first.
};

/// Name of a status, as Python shows it.
const char* to_string(ApfStatus status);
/// Name of a sampling mode, as Python shows it.
const char* to_string(GradientSampling sampling);

/// Parameters of the APF planner.
struct ApfParams {
  double step = 1.0;                 ///< Step length in cells.
  int max_iterations = 1000;         ///< At most this many steps (the paper's Table 1).
  double goal_tolerance = 2.0;       ///< Reached when this close to the goal, in cells.
  GradientSampling sampling = GradientSampling::NEAREST;  ///< Gradient read-out.
  double gradient_tolerance = 1e-9;  ///< |grad U| at or below this is a vanished gradient.
  int oscillation_window = 20;       ///< Steps over which net progress is required.
  double oscillation_radius = 2.0;   ///< Progress means leaving this radius (cells) within the window.
  double time_limit = 0.0;           ///< Stop with TIME_LIMIT after this many seconds (0: no limit).

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const;
};

/// The outcome of one APF run.
struct ApfResult {
  ApfStatus status = ApfStatus::START_BLOCKED;  ///< Why the run ended.
  PathArray path;                               ///< Positions visited, start first.
  int iterations = 0;                           ///< Steps taken.
  Eigen::RowVector2d stop_point{0.0, 0.0};      ///< Where the run stopped (the last path point).
  PathMetrics metrics;                          ///< Measures of `path`.
};

/// Gradient descent on `fields.total` from `start` until `goal` is within tolerance or the run is trapped.
ApfResult plan_apf(const Fields& fields, const Cell& start, const Cell& goal,
                   const ApfParams& params = {});

}  // namespace hapf
