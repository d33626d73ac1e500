// Evading people the robot tracks: the command, unless a tracked person, walking on at
// their velocity, would come within safe_gap of the robot following it; then the command
// of a small lattice over the dynamic window that keeps the widest gap, nearest the one
// asked. Each candidate turns towards a heading and holds it at a speed: a swerve then a
// straight run, which takes the robot out of a walker's lane (an arc of constant turn
// rate curls back into it). Why: a guard that only brakes leaves a robot standing in the way of a person who
// does not see it (replayed pedestrians, or anyone looking elsewhere); stopping is not
// safe when the danger moves. The velocity-obstacle view (Fiorini and Shiller, "Motion
// Planning in Dynamic Environments Using Velocity Obstacles") judges a velocity by whether
// it meets a mover within a time horizon; here each candidate is rolled out through the
// window and judged by its least gap.
#pragma once

#include "hapf/grid.hpp"
#include "hapf/params.hpp"
#include "hapf/robot_model.hpp"
#include "hapf/shapes.hpp"

#include <limits>
#include <vector>

namespace hapf {

#define HAPF_EVASION_PARAMS(X)                                                              \
  X(double, horizon, 2.0, rules::finite_positive,                                          \
    "Seconds: each candidate is rolled out, and the movers predicted, this far.")          \
  X(double, safe_gap, 0.4, rules::finite_non_negative,                                     \
    "Metres between the robot's edge and a mover's that are enough.")                      \
  X(double, patience, 0.0, rules::finite_non_negative,                                    \
    "m/s: a gap t seconds ahead counts as gap + patience t (what is far off in time may "   \
    "yet change).")                                                                         \
  X(double, spread, 0.2, rules::finite_non_negative,                                       \
    "m/s: a mover's disc grows by spread t at t seconds ahead (its velocity is an "         \
    "estimate, and an error in it grows the position's with time).")                       \
  X(double, min_mover_speed, 0.2, rules::finite_non_negative,                              \
    "m/s: a track slower than this stands; the costmap keeps from it.")                     \
  X(std::int64_t, speeds, 5, rules::positive_count,                                        \
    "Forward speeds tried, evenly from the least to the most (>= 2).")                     \
  X(std::int64_t, headings, 16, rules::positive_count,                                     \
    "Headings tried, evenly around the circle from the current one (>= 2).")               \
  X(double, heading_gain, 4.0, rules::finite_positive,                                     \
    "1/s: a roll-out turns towards its heading at this gain times the error, at most "     \
    "the top turn rate.")

/// Parameters of the evasion.
struct EvasionParams {
  HAPF_DECLARE_PARAMS(EvasionParams, HAPF_EVASION_PARAMS)

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const;
};

/// A disc that moves at a constant velocity: metres and m/s.
struct MovingDisc {
  double x = 0.0;
  double y = 0.0;
  double vx = 0.0;
  double vy = 0.0;
  double radius = 0.0;
};

/// What the evasion chose.
struct EvadedCommand {
  Twist2 command;            ///< Within the dynamic window.
  std::vector<Vec2> points;  ///< The centre after each dt of the horizon.
  double gap = 0.0;          ///< Its least gap (patience added), metres; +inf with no mover.
  bool evaded = false;       ///< Whether it differs from the command asked.
  double heading = 0.0;      ///< The heading (radians) the evasion turns to, when it evaded.
};

/// The least gap (metres, patience added) between a robot of `radius` whose centre is at
/// `points` after each dt and the movers walking on at their velocities, each mover's
/// radius grown by spread t; +inf with none.
double mover_gap(const std::vector<Vec2>& points, double dt, double radius,
                 const std::vector<MovingDisc>& movers, double patience, double spread = 0.0);

/// The evasive command for `state` asking `command`, on the belief's `distance` (cells;
/// the configuration space is distance <= threshold) placed by `frame`, for a robot whose
/// edge is `radius` metres from its centre:
/// 1. the movers at least min_mover_speed fast are kept; with none, the command stands;
/// 2. the command held over the horizon, each step within the window, is judged by its
///    gap (mover_gap); at least safe_gap, it stands;
/// 3. else every (speed, heading) of the lattice is rolled out, turning towards the
///    heading (heading_gain times the error, within the window) at that speed; one is a
///    candidate when its centre keeps out of the configuration space over the horizon
///    (the grid's edge a wall, as the world's truth has it: distance_within_grid; from
///    inside it, when its first step is no nearer an obstacle);
/// 4. the candidate of the widest gap (capped at safe_gap) wins, the nearest the command
///    (|dv| / max_speed + |dw| / (2 max_angular_speed) of its first step, + |heading
///    turned| / (2 pi)) among equals, or, given a `preferred` heading (the last
///    evasion's), + |heading - preferred| / pi instead of the heading turned (why: a
///    swerve re-chosen every step dithers between equals); the command stands
///    unless the winner's gap is wider than its own.
/// Throws std::invalid_argument when the distance's shape is not the frame's or a
/// parameter is out of range.
EvadedCommand evade_movers(const FieldView& distance, const GridFrame& frame, double threshold,
                           const RobotState& state, const Twist2& command, double dt,
                           const DiffDriveLimits& limits, double radius,
                           const std::vector<MovingDisc>& movers,
                           const EvasionParams& params = {},
                           double preferred = std::numeric_limits<double>::quiet_NaN());

}  // namespace hapf
