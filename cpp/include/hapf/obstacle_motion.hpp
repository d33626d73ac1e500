// The obstacles' true motion in the simulator: static, linear, patrol and random walk,
// bouncing off the static map's walls, and replay of a recorded track.
//
// A linear or random-walking obstacle tries its velocity, then the velocity mirrored in
// x, in y, and in both, and takes the first whose next position is not blocked. Blocked
// is the conservative O(1) test on the static map's distance transform: a shape's cells
// lie within 1.42 cells (two half diagonals) of the distance between cell centres, so a
// shape bounces a little early, never late.
#pragma once

#include "hapf/grid.hpp"
#include "hapf/shapes.hpp"

#include <cstdint>
#include <vector>

namespace hapf {

/// How an obstacle moves.
enum class MotionType : std::uint8_t { Static, Linear, Patrol, RandomWalk, Replay, Scripted };

/// A sample of a recorded track: where the obstacle was at time t (seconds, metres).
struct TrackSample {
  double t = 0.0;  ///< Seconds from the episode's start.
  double x = 0.0;  ///< Metres.
  double y = 0.0;  ///< Metres.
};

/// One obstacle: its shape (a disc of `radius`, or a box of width x height), where it is,
/// how it moves. Metres and m/s.
struct MovingObstacle {
  bool disc = true;        ///< A disc (else an axis-aligned box).
  double radius = 0.0;     ///< A disc's radius.
  double width = 0.0;      ///< A box's extent along x.
  double height = 0.0;     ///< A box's extent along y.
  MotionType type = MotionType::Static;  ///< How it moves.
  double x = 0.0;          ///< Position x.
  double y = 0.0;          ///< Position y.
  double vx = 0.0;         ///< Velocity x (linear and random walk).
  double vy = 0.0;         ///< Velocity y.
  double speed = 0.0;      ///< A patrol's (and a random walk's) speed.
  std::vector<Vec2> waypoints;  ///< A patrol's waypoints (two or more).
  std::int64_t leg = 0;    ///< A patrol's next waypoint, counted from 0 (modulo their number).
  /// A replay's track, its times strictly increasing. It is replayed through walls: a
  /// recording is the truth.
  std::vector<TrackSample> track;
  /// False while a replay is before its first sample or after its last: it is not in the
  /// world (it has no shape), and stands where it will appear or where it left.
  bool present = true;
};

/// Every obstacle of a scenario, moved one step at a time over a static map.
class ObstacleMotion {
 public:
  /// The obstacles over the static map `grid` whose distance transform (cells) is
  /// `static_distance`; std::invalid_argument on a bad shape, speed or patrol.
  ObstacleMotion(const GridMap& grid, FieldArray static_distance, std::vector<MovingObstacle> obstacles);

  /// One step of dt seconds. `turns` holds one heading change (radians) for each random
  /// walk, in their order; std::invalid_argument, before anything moves, when it does not.
  void step(double dt, const std::vector<double>& turns);

  /// The obstacles now.
  const std::vector<MovingObstacle>& obstacles() const { return obstacles_; }
  /// How many random walks there are (the turns a step takes).
  Index random_walks() const { return random_walks_; }
  /// Seconds since the start: the sum of the steps' dt.
  double time() const { return time_; }
  /// The true shapes now of the obstacles present: the discs, and the boxes, each in the
  /// obstacles' order.
  void shapes(std::vector<Disc>& discs, std::vector<Box>& boxes) const;
  /// Moves a scripted obstacle (one whose motion a caller computes, as a crowd
  /// simulator's agents): its position, velocity and presence. std::out_of_range for a
  /// bad index, std::invalid_argument for one not scripted or a non-finite state.
  void set_scripted(Index i, double x, double y, double vx, double vy, bool present);
  /// True when an obstacle's shape at (x, y) would reach a wall or leave the map.
  bool blocked(const MovingObstacle& o, double x, double y) const;

 private:
  GridFrame frame_;
  FieldArray distance_;
  std::vector<MovingObstacle> obstacles_;
  Index random_walks_ = 0;
  double time_ = 0.0;
};

/// Where a replay is at time t: its track linearly interpolated, held at the ends; its
/// velocity (the segment's, 0 outside the track), and whether t lies within the track.
void replay_at(MovingObstacle& o, double t);

}  // namespace hapf
