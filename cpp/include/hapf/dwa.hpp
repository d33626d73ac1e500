// The Dynamic Window Approach as Nav2's DWB controller runs it.
//
// Reference: D. Fox, W. Burgard and S. Thrun, "The Dynamic Window Approach to Collision
// Avoidance", IEEE Robotics & Automation Magazine 4(1), 1997; Nav2's dwb_core and
// dwb_critics (the critics' names, scales and parameters).
//
// One control step:
// 1. The dynamic window: the speeds (v, w) reachable from the current ones within the
//    control period at the accelerations, within the limits.
// 2. Sample it: vx_samples x vtheta_samples velocities, evenly spaced, ends included.
// 3. Roll each out for sim_time at time_granularity steps, its velocity ramping to the
//    sample at the accelerations (DWB's StandardTrajectoryGenerator), every pose on the
//    exact arc, and the footprint checked at sub-steps no more than half a cell apart.
//    A rollout whose footprint meets a lethal cell is discarded (BaseObstacle).
// 4. Score the rest with DWB's critics, each times its scale, and take the least:
//    - BaseObstacle: the largest inflation cost (0-253) along the rollout;
//    - PathDist: cells from the rollout's end to the pruned global plan;
//    - PathAlign: the same for a point forward_point_distance ahead of the end (zero
//      within forward_point_distance of the local goal, as DWB: "once we are close to
//      goal, trying to keep the nose close to anything destabilizes behavior");
//    - GoalDist: cells from the end to the local goal (the pruned plan's last point);
//    - GoalAlign: the same for the forward point (zero there too);
//    - Oscillation: 1 for a rollout that would reverse a sign of (v, w) that already
//      flipped before the robot moved oscillation_reset_dist or turned
//      oscillation_reset_angle.
//    Where DWB measures PathDist and GoalDist on the grid by a wavefront from the plan,
//    these measure them in the plane: to the plan's polyline, and to the local goal
//    along the plan (the plan already goes around the obstacles). Why: no grid pass per
//    control step, and no cell quantisation of the distances.
// The rollouts run in parallel over the pool; the choice is made in sample order, the
// first of equal scores, so it is the same on any number of threads.
// When the robot's footprint is already in collision (a person stepped into its
// margin), a rollout is kept while it does not get nearer the obstacle, until it is out.
// Why: DWB would find no valid trajectory and freeze beside the person.
#pragma once

#include "hapf/local_costmap.hpp"
#include "hapf/local_plan.hpp"
#include "hapf/params.hpp"

namespace hapf {

// DWA's parameters, X(type, name, default, rule, doc): DWB's names, and the defaults of
// Nav2's nav2_params.yaml (forward_point_distance 0.1 for both alignment critics, where
// DWB's own default is 0.325), but for time_granularity (DWB discretises by
// linear_granularity unless discretize_by_time).
#define HAPF_DWA_PARAMS(X)                                                                    \
  X(std::int64_t, vx_samples, 20, rules::positive_count, "Speeds sampled across the window.") \
  X(std::int64_t, vtheta_samples, 20, rules::positive_count,                                 \
    "Turn rates sampled across the window.")                                                 \
  X(double, min_vel_x, 0.0, rules::finite_non_positive,                                     \
    "Least speed sampled, m/s (within the robot's min_speed): 0 forbids reversing.")         \
  X(double, sim_time, 1.7, rules::finite_positive, "Seconds each rollout is simulated.")     \
  X(double, time_granularity, 0.1, rules::finite_positive,                                   \
    "Seconds between a rollout's poses.")                                                     \
  X(double, forward_point_distance, 0.1, rules::finite_non_negative,                         \
    "Metres ahead of a rollout's end at which the alignment critics look.")                  \
  X(double, prune_distance, 2.0, rules::finite_positive,                                     \
    "Metres of the global plan ahead of the robot that the critics see.")                    \
  X(double, base_obstacle_scale, 0.02, rules::finite_non_negative,                           \
    "Weight of BaseObstacle: the rollout's largest inflation cost.")                         \
  X(double, path_dist_scale, 32.0, rules::finite_non_negative,                               \
    "Weight of PathDist: cells from the rollout's end to the plan.")                         \
  X(double, path_align_scale, 32.0, rules::finite_non_negative,                              \
    "Weight of PathAlign: cells from the forward point to the plan.")                        \
  X(double, goal_dist_scale, 24.0, rules::finite_non_negative,                               \
    "Weight of GoalDist: cells from the rollout's end to the local goal.")                   \
  X(double, goal_align_scale, 24.0, rules::finite_non_negative,                              \
    "Weight of GoalAlign: cells from the forward point to the local goal.")                  \
  X(double, oscillation_scale, 1.0, rules::finite_non_negative,                              \
    "Weight of Oscillation: 1 for a rollout that flips a sign again.")                       \
  X(double, oscillation_reset_dist, 0.05, rules::finite_non_negative,                        \
    "Metres of motion after which the oscillation memory is cleared.")                       \
  X(double, oscillation_reset_angle, 0.2, rules::finite_non_negative,                        \
    "Radians of turn after which the oscillation memory is cleared.")

/// DWA's parameters.
struct DwaParams {
  HAPF_DECLARE_PARAMS(DwaParams, HAPF_DWA_PARAMS)

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const { validate_params(*this); }
};

/// A DWA controller: stateless but for the oscillation critic's memory.
class Dwa {
 public:
  /// std::invalid_argument on bad parameters.
  explicit Dwa(const DwaParams& params = {});

  /// The parameters.
  const DwaParams& params() const { return params_; }
  /// One control step (see the file's comment); std::invalid_argument on a bad problem.
  /// The chosen command is remembered by the oscillation critic.
  LocalPlan compute(const LocalCostmap& costmap, const LocalProblem& problem);
  /// Forgets the oscillation memory (a new episode).
  void reset();

 private:
  DwaParams params_;
  // Oscillation memory (DWB's OscillationCritic): the last nonzero signs, whether each
  // flipped, and the pose at which the memory was last cleared.
  int sign_v_ = 0, sign_w_ = 0;
  bool flipped_v_ = false, flipped_w_ = false;
  bool has_reset_pose_ = false;
  Pose2 reset_pose_;
};

/// The speeds a rollout may sample: the window [lo, hi] of v and of w for `state` within
/// `dt` at the limits' accelerations (DWA's dynamic window).
struct VelocityWindow {
  double v_lo = 0.0, v_hi = 0.0, w_lo = 0.0, w_hi = 0.0;  ///< Bounds, m/s and rad/s.
};
/// The dynamic window of `state` for a control period of `dt`.
VelocityWindow dynamic_window(const RobotState& state, double dt, const DiffDriveLimits& limits);
/// The window DWA samples: the dynamic window with v at least min_vel_x where the
/// window reaches that far (a robot already reversing faster keeps its window's floor).
VelocityWindow sampled_window(const RobotState& state, double dt, const DiffDriveLimits& limits,
                              double min_vel_x);

}  // namespace hapf
