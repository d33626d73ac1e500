// People from scans: the lidar's hits grouped into clusters (neighbouring beams whose hits
// lie close), each cluster small enough to be a person taken as a disc, and the discs
// followed from scan to scan by nearest-neighbour association, each track's velocity the
// least-squares slope of its last sightings. Why: a costmap marks where a person is, not
// where they are going; a robot that only brakes for marks stands still while a person
// walks into it. The leg and people trackers of ROS (leg_detector, Arras et al., "Using
// Boosted Features for the Detection of People in 2D Range Data") cluster the same way;
// here a cluster is a person by its width alone, once the hits on the static map (walls,
// posts: the background) are set aside.
#pragma once

#include "hapf/grid.hpp"
#include "hapf/lidar.hpp"
#include "hapf/params.hpp"
#include "hapf/robot_model.hpp"

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

namespace hapf {

#define HAPF_TRACKER_PARAMS(X)                                                              \
  X(double, cluster_gap, 0.25, rules::finite_positive,                                     \
    "Metres: hits of neighbouring beams nearer than this belong to one cluster.")          \
  X(double, max_width, 1.0, rules::finite_positive,                                        \
    "Metres: a cluster wider than this (first hit to last) is a wall, not a person.")      \
  X(double, min_radius, 0.1, rules::finite_positive,                                       \
    "Metres: the least radius a cluster's disc is given.")                                  \
  X(double, gate, 0.6, rules::finite_positive,                                             \
    "Metres: a cluster this near a track's predicted position may continue it.")           \
  X(std::int64_t, max_missed, 8, rules::count,                                             \
    "Updates a track lives unseen (occluded), predicted at its velocity.")                 \
  X(std::int64_t, min_hits, 3, rules::positive_count,                                      \
    "Sightings before a track is reported.")                                                \
  X(std::int64_t, window, 6, rules::positive_count,                                        \
    "The last sightings a track's velocity is fitted over (>= 2).")

/// Parameters of the people tracker.
struct TrackerParams {
  HAPF_DECLARE_PARAMS(TrackerParams, HAPF_TRACKER_PARAMS)

  /// Throws std::invalid_argument naming the first parameter out of range (window < 2).
  void validate() const;
};

/// A followed person: a disc (metres) and its velocity (m/s), as of the last update.
struct Track {
  std::int64_t id = 0;     ///< Unique within the tracker.
  double x = 0.0;          ///< Metres, map frame.
  double y = 0.0;          ///< Metres, map frame.
  double vx = 0.0;         ///< m/s.
  double vy = 0.0;         ///< m/s.
  double radius = 0.0;     ///< Metres.
  std::int64_t hits = 0;   ///< Sightings so far.
  std::int64_t missed = 0; ///< Updates since the last sighting.
};

/// One cluster of a scan as a disc: centre and radius, metres.
struct ScanCluster {
  double x = 0.0;
  double y = 0.0;
  double radius = 0.0;
};

/// What the tracker knows stands still: the static map's obstacle cells grown by one cell
/// (the conservative raster of a shape and the range noise put a hit up to a cell off
/// them). A hit on it is the background, not a person.
class Background {
 public:
  /// From the static map (its obstacles and its frame).
  explicit Background(const GridMap& map);
  /// Whether the world point (metres) lies on the background; off the grid, false.
  bool covers(double x, double y) const;

 private:
  OccupancyArray grown_;
  GridFrame frame_;
};

/// The person-sized clusters of one scan from the sensor at `sensor` with the beam
/// geometry of `lidar`; hits on `background`, when given, are set aside first. A cluster's disc has the radius of half its width (at least
/// min_radius) and its centre one radius beyond its nearest hit, on the bearing midway
/// between its first and last beams. With a full circle of beams, the last cluster
/// and the first join when they touch. Throws std::invalid_argument when the ranges are
/// not lidar.beams long.
std::vector<ScanCluster> scan_clusters(const Pose2& sensor, const std::vector<double>& ranges,
                                       const LidarParams& lidar, const TrackerParams& params,
                                       const Background* background = nullptr);

/// Tracks people from successive scans.
class PeopleTracker {
 public:
  /// A tracker; with a `background` (the static map), its hits are never people.
  explicit PeopleTracker(const TrackerParams& params = {});
  PeopleTracker(const TrackerParams& params, const GridMap& background);

  /// One scan at time `t` (seconds, increasing): 1. cluster it; 2. predict every track
  /// to t; 3. pair clusters and tracks, nearest pair first, within the gate; 4. a paired
  /// track takes the sighting and refits its velocity; an unpaired one counts a miss and
  /// is dropped after max_missed; an unpaired cluster starts a track. Throws
  /// std::invalid_argument on a t not after the last, or ranges that do not fit.
  void update(const Pose2& sensor, const std::vector<double>& ranges, const LidarParams& lidar,
              double t);

  /// The tracks seen at least min_hits times, at their position predicted to the last
  /// update's time.
  std::vector<Track> tracks() const;
  /// Updates so far.
  std::int64_t updates() const { return updates_; }
  const TrackerParams& params() const { return params_; }

 private:
  struct Sighting {
    double t, x, y;
  };
  struct State {
    Track track;
    std::deque<Sighting> seen;
  };
  void refit(State& s) const;

  TrackerParams params_;
  std::optional<Background> background_;
  std::vector<State> states_;
  std::int64_t next_id_ = 0;
  std::int64_t updates_ = 0;
  double last_t_ = 0.0;
};

}  // namespace hapf
