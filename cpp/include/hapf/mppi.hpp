// Model Predictive Path Integral control as Nav2's MPPI controller runs it.
//
// Reference: G. Williams, P. Drews, B. Goldfain, J. M. Rehg and E. A. Theodorou,
// "Information-Theoretic Model Predictive Control: Theory and Applications to Autonomous
// Driving", IEEE Transactions on Robotics 34(6), 2018 (first as "Information theoretic
// MPC for model-based reinforcement learning", ICRA 2017); Nav2's nav2_mppi_controller
// (its Optimizer, DiffDriveMotionModel and critics: the names, weights and defaults).
//
// One control step:
// 1. Shift the control sequence by the control period, dt / model_dt steps (the warm
//    start), repeating its last control.
// 2. Sample batch_size noisy sequences: the sequence plus Gaussian noise (vx_std,
//    wz_std) at each of time_steps steps, each control held to what the accelerations
//    reach from the step before (the motion model) and the turn rate to its limit; the
//    speed may leave its limits, which ConstraintCritic prices (as Nav2: clamped samples
//    average toward the middle of the range).
// 3. Roll each out from the robot's state on exact arcs of model_dt.
// 4. Score each with the critics (below), plus the control cost
//    gamma / std^2 * sum_t u_t . eps_t of the path-integral derivation.
// 5. The softmax update: weights exp(-(S - min S) / temperature), normalised; the new
//    sequence is the weighted mean of the sampled ones, within the limits. Its first
//    control, within the dynamic window of the control period, is the command.
//
// Critics (Nav2's default set; weights and thresholds are its defaults):
// - ConstraintCritic: constraint_weight times the speed beyond the limits, times model_dt.
// - CostCritic: the inflation cost along the rollout (every trajectory_point_step-th
//   point) times cost_weight / 254, critical_cost for a point at the inscribed cost, and
//   collision_cost for a rollout whose footprint meets an obstacle.
// - GoalCritic: within threshold_to_consider of the goal, the mean distance to it.
// - GoalAngleCritic: within its threshold, the mean heading error to the plan's last
//   heading (the goal carries none here).
// - PathAlignCritic: farther than its threshold from the goal, the mean distance of the
//   rollout's points to the plan (up to the furthest point reached); skipped when more
//   than max_path_occupancy_ratio of those plan points are in collision (something
//   stands on the plan: the robot should leave it).
// - PathFollowCritic: the distance of the rollout's end to the plan point
//   offset_from_furthest beyond the furthest reached.
// - PathAngleCritic: when the robot faces more than max_angle_to_furthest away from the
//   plan point offset_from_furthest ahead, the mean angle of the rollout to it.
// - PreferForwardCritic: the reversing, sum of max(-v, 0) * model_dt.
// Not run: Nav2's Savitzky-Golay smoothing of the sequence, its ObstaclesCritic (the
// CostCritic is the default) and TwirlingCritic (off by default).
//
// Determinism: the noise of sample b at call c is drawn from a stream seeded by
// (seed, c, b) (SplitMix64), so the same seed gives the same commands on any number of
// threads; the samples run in parallel over the pool and are reduced in order.
#pragma once

#include "hapf/local_costmap.hpp"
#include "hapf/local_plan.hpp"
#include "hapf/params.hpp"

#include <cstdint>
#include <vector>

namespace hapf {

// MPPI's parameters, X(type, name, default, rule, doc): Nav2's names and defaults
// (critic parameters prefixed by the critic: constraint_, cost_, goal_, goal_angle_,
// path_align_, path_follow_, path_angle_, prefer_forward_).
#define HAPF_MPPI_PARAMS(X)                                                                     \
  X(std::int64_t, batch_size, 2000, rules::positive_count, "Sampled control sequences.")       \
  X(std::int64_t, time_steps, 56, rules::positive_count, "Steps of each sequence.")            \
  X(double, model_dt, 0.05, rules::finite_positive, "Seconds per step.")                       \
  X(std::int64_t, iteration_count, 1, rules::positive_count, "Updates per control step.")      \
  X(double, temperature, 0.3, rules::finite_positive, "The softmax's temperature.")            \
  X(double, gamma, 0.015, rules::finite_non_negative, "Weight of the control cost.")           \
  X(double, vx_std, 0.2, rules::finite_non_negative, "Noise on the speed, m/s.")               \
  X(double, wz_std, 0.4, rules::finite_non_negative, "Noise on the turn rate, rad/s.")         \
  X(std::int64_t, seed, 0, rules::count, "Seed of the noise.")                                 \
  X(double, prune_distance, 1.7, rules::finite_positive,                                       \
    "Metres of the global plan ahead of the robot that the critics see.")                      \
  X(double, constraint_weight, 4.0, rules::finite_non_negative, "ConstraintCritic's weight.") \
  X(double, cost_weight, 3.81, rules::finite_non_negative, "CostCritic's weight.")             \
  X(double, cost_critical_cost, 300.0, rules::finite_non_negative,                             \
    "CostCritic's cost of a point at the inscribed cost.")                                     \
  X(double, cost_collision_cost, 1000000.0, rules::finite_non_negative,                        \
    "CostCritic's cost of a rollout in collision.")                                            \
  X(double, cost_near_goal_distance, 0.5, rules::finite_non_negative,                          \
    "Metres from the goal within which CostCritic counts only collisions.")                    \
  X(std::int64_t, cost_trajectory_point_step, 2, rules::positive_count,                        \
    "CostCritic looks at every this many points.")                                             \
  X(double, goal_weight, 5.0, rules::finite_non_negative, "GoalCritic's weight.")              \
  X(double, goal_threshold_to_consider, 1.4, rules::finite_non_negative,                       \
    "Metres from the goal within which GoalCritic acts.")                                      \
  X(double, goal_angle_weight, 3.0, rules::finite_non_negative, "GoalAngleCritic's weight.")   \
  X(double, goal_angle_threshold_to_consider, 0.5, rules::finite_non_negative,                 \
    "Metres from the goal within which GoalAngleCritic acts.")                                 \
  X(double, path_align_weight, 14.0, rules::finite_non_negative, "PathAlignCritic's weight.")  \
  X(double, path_align_threshold_to_consider, 0.5, rules::finite_non_negative,                 \
    "Metres from the goal within which PathAlignCritic stops.")                                \
  X(std::int64_t, path_align_offset_from_furthest, 20, rules::count,                           \
    "PathAlignCritic acts once the furthest point reached is this far along the plan.")        \
  X(std::int64_t, path_align_trajectory_point_step, 4, rules::positive_count,                  \
    "PathAlignCritic looks at every this many points.")                                        \
  X(double, path_align_max_path_occupancy_ratio, 0.07, rules::unit_interval,                   \
    "PathAlignCritic stops when more of the plan than this is in collision.")                  \
  X(double, path_follow_weight, 5.0, rules::finite_non_negative, "PathFollowCritic's weight.") \
  X(std::int64_t, path_follow_offset_from_furthest, 5, rules::count,                           \
    "Plan points beyond the furthest reached that PathFollowCritic aims at.")                  \
  X(double, path_follow_threshold_to_consider, 1.4, rules::finite_non_negative,                \
    "Metres from the goal within which PathFollowCritic stops.")                               \
  X(double, path_angle_weight, 2.0, rules::finite_non_negative, "PathAngleCritic's weight.")   \
  X(std::int64_t, path_angle_offset_from_furthest, 4, rules::count,                            \
    "Plan points beyond the furthest reached that PathAngleCritic aims at.")                   \
  X(double, path_angle_threshold_to_consider, 0.5, rules::finite_non_negative,                 \
    "Metres from the goal within which PathAngleCritic stops.")                                \
  X(double, path_angle_max_angle_to_furthest, 1.0, rules::finite_non_negative,                 \
    "Radians off the aimed point beyond which PathAngleCritic acts.")                          \
  X(double, prefer_forward_weight, 5.0, rules::finite_non_negative,                            \
    "PreferForwardCritic's weight.")                                                           \
  X(double, prefer_forward_threshold_to_consider, 0.5, rules::finite_non_negative,             \
    "Metres from the goal within which PreferForwardCritic stops.")

/// MPPI's parameters.
struct MppiParams {
  HAPF_DECLARE_PARAMS(MppiParams, HAPF_MPPI_PARAMS)

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const { validate_params(*this); }
};

/// An MPPI controller: its control sequence (the warm start) and its call count (the
/// noise stream) are its state.
class Mppi {
 public:
  /// std::invalid_argument on bad parameters.
  explicit Mppi(const MppiParams& params = {});

  /// The parameters.
  const MppiParams& params() const { return params_; }
  /// One control step (see the file's comment); std::invalid_argument on a bad problem.
  /// The trajectory is the optimal sequence's rollout.
  LocalPlan compute(const LocalCostmap& costmap, const LocalProblem& problem);
  /// The control sequence, (v, w) per step.
  const std::vector<Twist2>& control_sequence() const { return sequence_; }
  /// A zero sequence and call count 0 (a new episode).
  void reset();

 private:
  MppiParams params_;
  std::vector<Twist2> sequence_;
  std::uint64_t calls_ = 0;
};

}  // namespace hapf
