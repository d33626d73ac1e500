// The classic artificial potential field planner: normalised gradient descent on U.
//
// References: O. Khatib, "Real-time obstacle avoidance for manipulators and mobile
// robots", IJRR 5(1), 1986; "Hybrid Artificial Potential Field for Path Planning and
// Obstacle Avoidance", Algorithm 1 and Table 1. Positions are real (row, col) cell
// coordinates, cell (r, c) having its centre at (r, c).
#pragma once

#include "hapf/fields.hpp"
#include "hapf/params.hpp"
#include "hapf/plan_result.hpp"

namespace hapf {

/// How the gradient is read at a real-valued position.
enum class GradientSampling {
  NEAREST,   ///< The gradient of the nearest cell, as the paper does.
  BILINEAR,  ///< Bilinear interpolation of the four surrounding cells.
};

/// GradientSampling names, lower case as Python takes them.
template <>
struct EnumNames<GradientSampling> {
  static constexpr const char* what = "sampling";  ///< The parameter name in messages.
  static constexpr std::array<std::pair<GradientSampling, const char*>, 2> names{{
      {GradientSampling::NEAREST, "nearest"},
      {GradientSampling::BILINEAR, "bilinear"},
  }};  ///< Every sampling mode with its name.
};

/// The parameters of ApfParams: X(type, name, default, rule, doc) each (params.hpp).
#define HAPF_APF_PARAMS(X)                                                                        \
  X(double, step, 1.0, rules::finite_positive, "Step length in cells.")                          \
  X(int, max_iterations, 1000, rules::count, "At most this many steps (the paper's Table 1).")   \
  X(double, goal_tolerance, 2.0, rules::finite_non_negative,                                     \
    "Reached when this close to the goal, in cells.")                                            \
  X(GradientSampling, sampling, GradientSampling::NEAREST, rules::any,                           \
    "Gradient read-out: 'nearest' cell (the paper's) or 'bilinear' interpolation.")              \
  X(double, gradient_tolerance, 1e-9, rules::finite_non_negative,                                \
    "A gradient norm at or below this is a vanished gradient (LOCAL_MINIMUM).")                  \
  X(int, oscillation_window, 20, rules::positive_count,                                          \
    "Steps over which net progress is required.")                                                \
  X(double, oscillation_radius, 2.0, rules::finite_non_negative,                                 \
    "Progress means leaving this radius (cells) within the window.")                             \
  X(double, time_limit, 0.0, rules::seconds_limit,                                               \
    "Stop with TIME_LIMIT after this many seconds (0: no limit).")

/// Parameters of the APF planner.
struct ApfParams {
  HAPF_DECLARE_PARAMS(ApfParams, HAPF_APF_PARAMS)

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const { validate_params(*this); }
};

/// The outcome of one APF run: the shared core (iterations counted) and where it stopped.
struct ApfResult : PlanResult<PathArray> {
  Eigen::RowVector2d stop_point{0.0, 0.0};  ///< Where the run stopped (the last path point).
};

/// Gradient descent on `fields.total` from `start` until `goal` is within tolerance or the run is trapped.
ApfResult plan_apf(const Fields& fields, const Cell& start, const Cell& goal,
                   const ApfParams& params = {});

}  // namespace hapf
