// What every local planner takes and gives, as Nav2's controller server passes it:
// the robot's state, the global plan (world points, metres), the goal and the control
// period; back come a command within the dynamic window, the trajectory the planner
// expects it to follow, and a status. One result type for DWA, MPPI and RPP.
#pragma once

#include "hapf/plan_status.hpp"
#include "hapf/robot_model.hpp"
#include "hapf/shapes.hpp"

#include <cstddef>
#include <vector>

namespace hapf {

/// One control step's question to a local planner.
struct LocalProblem {
  RobotState state;        ///< The robot's pose and velocity (its odometry).
  std::vector<Vec2> path;  ///< The global plan, world (x, y) metres, start to goal.
  Vec2 goal;               ///< The goal, metres.
  double dt = 0.1;         ///< The control period, seconds (the dynamic window's).
  DiffDriveLimits limits;  ///< The robot's limits.
};

/// A local planner's answer.
struct LocalPlan {
  /// REACHED: a command was found; COLLISION: every candidate met an obstacle, and the
  /// command brakes as hard as the window allows; NO_PATH: the problem had no path.
  PlanStatus status = PlanStatus::REACHED;
  Twist2 command;                 ///< Within the dynamic window of the state.
  std::vector<Pose2> trajectory;  ///< The chosen rollout (DWA's best, MPPI's optimal sequence).
  double score = 0.0;             ///< Its cost (lower is better; RPP: 0).
  std::size_t candidates = 0;     ///< Rollouts scored (DWA: those that stayed free).
};

/// The part of `path` a local planner looks at: from the point nearest `position` (in a
/// window of the path near `hint`, the last call's index) forward until `length` metres
/// of arc. Returns [first, last) indices into path; first is the nearest point.
struct PathWindow {
  std::size_t first = 0;  ///< The path point nearest the robot.
  std::size_t last = 0;   ///< One past the last point within the length.
};
/// The window (see PathWindow); the whole path is searched when hint is past its end.
PathWindow path_window(const std::vector<Vec2>& path, Vec2 position, double length,
                       std::size_t hint = 0);

/// Throws std::invalid_argument naming what is wrong with the problem (a non-finite state,
/// path point or goal, or dt <= 0); the limits are validated too.
void validate_problem(const LocalProblem& problem);

/// The brake: the command nearest (0, 0) in the window (when nothing else is safe).
Twist2 braking_command(const LocalProblem& problem);

}  // namespace hapf
