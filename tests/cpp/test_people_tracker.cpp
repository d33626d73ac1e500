#include "hapf/people_tracker.hpp"

#include "hapf/lidar.hpp"
#include "local_test_maps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hapf {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A full-circle lidar of `beams` beams with no noise.
LidarParams circle(int beams) {
  LidarParams p;
  p.beams = beams;
  p.fov = 2.0 * kPi;
  return p;
}

// The analytic scan of discs in an empty 20 m square (origin (-10, -10)).
std::vector<double> scan(const Pose2& at, const std::vector<Disc>& discs, const LidarParams& lidar) {
  static const OccupancyArray free = test_maps::empty(200, 200);
  const GridFrame frame{200, 200, 0.1, -10.0, -10.0};
  return lidar_scan(free, frame, at, discs, {}, lidar);
}

TEST(ScanClusters, HandMadeRangesGiveDiscsOneRadiusBeyondTheirNearestHit) {
  LidarParams lidar;
  lidar.beams = 3;
  lidar.fov = 0.5 * kPi;  // beams at -45, 0 and +45 degrees from the heading
  const TrackerParams p;  // min_radius 0.1
  // One hit straight ahead at 1 m: a point, given the least radius, centred 1.1 m ahead.
  auto c = scan_clusters({0.0, 0.0, 0.0}, {kInf, 1.0, kInf}, lidar, p);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].x, 1.1, 1e-12);
  EXPECT_NEAR(c[0].y, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(c[0].radius, 0.1);
  // Two hits 1.41 m apart (beyond cluster_gap): two clusters, on their own beams.
  c = scan_clusters({1.0, 2.0, 0.5 * kPi}, {1.0, kInf, 1.0}, lidar, p);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].x, 1.0 + 1.1 * std::cos(0.25 * kPi), 1e-12);
  EXPECT_NEAR(c[0].y, 2.0 + 1.1 * std::sin(0.25 * kPi), 1e-12);
  EXPECT_NEAR(c[1].x, 1.0 - 1.1 * std::cos(0.25 * kPi), 1e-12);
  EXPECT_NEAR(c[1].y, 2.0 + 1.1 * std::sin(0.25 * kPi), 1e-12);
  // Too near or nothing (REP 117's -inf and +inf) is no hit.
  EXPECT_TRUE(scan_clusters({0.0, 0.0, 0.0}, {-kInf, kInf, kInf}, lidar, p).empty());
  // With a cluster gap wider than the hits' spacing, the three hits are one cluster
  // 1.41 m wide: a wall beyond max_width 1.0, no person.
  TrackerParams wide = p;
  wide.cluster_gap = 1.0;
  EXPECT_TRUE(scan_clusters({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, lidar, wide).empty());
  wide.max_width = 1.5;
  c = scan_clusters({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, lidar, wide);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].radius, 0.5 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(c[0].x, 1.0 + 0.5 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(c[0].y, 0.0, 1e-12);
}

TEST(ScanClusters, APersonScannedAnalyticallyIsFoundAtItsCentreAndAWallIsNot) {
  const LidarParams lidar = circle(720);
  const Pose2 at{0.0, 0.0, 0.3};
  // A 0.25 m disc 3 m away at 40 degrees.
  const Disc person{3.0 * std::cos(0.7), 3.0 * std::sin(0.7), 0.25};
  auto c = scan_clusters(at, scan(at, {person}, lidar), lidar, TrackerParams{});
  ASSERT_EQ(c.size(), 1u);
  // The outermost beams fall up to half a degree inside the disc's edges, so the chord
  // between their hits is narrower than the diameter (by at most 6 cm here), and the
  // centre (one half-chord beyond the nearest hit) at most half that short of the truth.
  EXPECT_LT(std::hypot(c[0].x - person.x, c[0].y - person.y), 0.04);
  EXPECT_GT(c[0].radius, 0.2);
  EXPECT_LE(c[0].radius, 0.25);
  // A wall (a chain of touching discs 2 m long) is wider than a person: no cluster.
  std::vector<Disc> wall;
  for (int k = 0; k <= 20; ++k) wall.push_back({-3.0, -1.0 + 0.1 * k, 0.1});
  EXPECT_TRUE(scan_clusters(at, scan(at, wall, lidar), lidar, TrackerParams{}).empty());
}

TEST(ScanClusters, AFullCircleJoinsTheRunAcrossItsSeam) {
  const LidarParams lidar = circle(360);
  // The seam (the first and last beams) points behind the heading: a person there is
  // seen by both ends of the scan, and is one cluster.
  const Pose2 at{0.0, 0.0, 0.0};
  const Disc behind{-2.0, 0.0, 0.2};
  const auto c = scan_clusters(at, scan(at, {behind}, lidar), lidar, TrackerParams{});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_LT(std::hypot(c[0].x - behind.x, c[0].y - behind.y), 0.04);
  // A 270-degree lidar has no seam to join across.
  LidarParams partial = lidar;
  partial.fov = 1.5 * kPi;
  EXPECT_TRUE(scan_clusters(at, scan(at, {behind}, partial), partial, TrackerParams{}).empty());
}

TEST(ScanClusters, HitsOnTheBackgroundAreSetAsideAndAPersonBesideAWallStandsOut) {
  const LidarParams lidar = circle(720);
  const Pose2 at{0.0, 0.0, 0.0};
  // A wall on the static map 3 m ahead (x from 3 to 3.5 m, the grid's whole height),
  // scanned as overlapping discs (y from -9.25 to 9.25 m); a person half a metre in front.
  OccupancyArray occ = test_maps::empty(200, 200);
  occ.block(0, 130, 200, 5).setOnes();  // columns 130..134: x in [3.0, 3.5)
  const GridMap map(occ, 0.1, -10.0, -10.0);
  const Background background(map);
  EXPECT_TRUE(background.covers(3.2, 0.0));
  EXPECT_TRUE(background.covers(2.95, 0.0));   // the cell before the wall: grown
  EXPECT_FALSE(background.covers(2.85, 0.0));  // two cells before it
  EXPECT_FALSE(background.covers(50.0, 0.0));  // off the grid
  std::vector<Disc> scene;
  for (int k = -36; k <= 36; ++k) scene.push_back({3.25, 0.25 * k, 0.25});
  const Disc person{2.5, 1.0, 0.2};
  scene.push_back(person);
  const std::vector<double> ranges = scan(at, scene, lidar);
  // Without the background, the wall's far parts, seen at a grazing angle, break into
  // person-wide runs beside the person.
  auto c = scan_clusters(at, ranges, lidar, TrackerParams{});
  EXPECT_GT(c.size(), 2u);
  // With it, the wall is set aside and only the person stands out.
  c = scan_clusters(at, ranges, lidar, TrackerParams{}, &background);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_LT(std::hypot(c[0].x - person.x, c[0].y - person.y), 0.04);
  // The tracker given the map does the same.
  PeopleTracker tracker(TrackerParams{}, map);
  for (int k = 1; k <= 3; ++k) tracker.update(at, ranges, lidar, 0.1 * k);
  ASSERT_EQ(tracker.tracks().size(), 1u);
}

TEST(ScanClusters, RangesOfTheWrongLengthAreRefused) {
  const LidarParams lidar = circle(8);
  EXPECT_THROW(scan_clusters({0, 0, 0}, std::vector<double>(7, 1.0), lidar, TrackerParams{}),
               std::invalid_argument);
}

TEST(PeopleTracker, FollowsAWalkerAndFitsItsVelocity) {
  const LidarParams lidar = circle(720);
  PeopleTracker tracker;
  const Pose2 at{0.0, 0.0, 0.0};
  const double vx = 0.8, vy = -0.5, dt = 0.1;
  for (int k = 0; k < 12; ++k) {
    const double t = (k + 1) * dt;
    const Disc walker{1.0 + vx * t, 2.0 + vy * t, 0.25};
    tracker.update(at, scan(at, {walker}, lidar), lidar, t);
    const auto tracks = tracker.tracks();
    if (k < 2) {
      EXPECT_TRUE(tracks.empty()) << "reported before min_hits sightings, update " << k;
      continue;
    }
    ASSERT_EQ(tracks.size(), 1u) << "update " << k;
    EXPECT_EQ(tracks[0].id, 0);
    EXPECT_EQ(tracks[0].hits, k + 1);
    EXPECT_EQ(tracks[0].missed, 0);
    EXPECT_LT(std::hypot(tracks[0].x - walker.x, tracks[0].y - walker.y), 0.05);
    if (k >= 5) {
      // The fit over six sightings: the centre's jitter of a centimetre or two as the
      // beams sweep the disc is a few centimetres a second.
      EXPECT_NEAR(tracks[0].vx, vx, 0.1);
      EXPECT_NEAR(tracks[0].vy, vy, 0.1);
    }
  }
  EXPECT_EQ(tracker.updates(), 12);
}

TEST(PeopleTracker, PredictsAnOccludedTrackThenDropsIt) {
  const LidarParams lidar = circle(720);
  TrackerParams p;
  p.max_missed = 3;
  PeopleTracker tracker(p);
  const Pose2 at{0.0, 0.0, 0.0};
  const double dt = 0.1;
  int k = 0;
  for (; k < 8; ++k) {
    const double t = (k + 1) * dt;
    tracker.update(at, scan(at, {{2.0 + 1.0 * t, 0.0, 0.2}}, lidar), lidar, t);
  }
  const double seen_t = k * dt;
  const auto before = tracker.tracks();
  ASSERT_EQ(before.size(), 1u);
  // Unseen: predicted on at its velocity, one miss an update, dropped after max_missed.
  for (int miss = 1; miss <= 4; ++miss) {
    const double t = (k + miss) * dt;
    tracker.update(at, scan(at, {}, lidar), lidar, t);
    const auto tracks = tracker.tracks();
    if (miss <= 3) {
      ASSERT_EQ(tracks.size(), 1u);
      EXPECT_EQ(tracks[0].missed, miss);
      EXPECT_NEAR(tracks[0].x, before[0].x + before[0].vx * (t - seen_t), 1e-9);
      EXPECT_NEAR(tracks[0].y, before[0].y + before[0].vy * (t - seen_t), 1e-9);
    } else {
      EXPECT_TRUE(tracks.empty());
    }
  }
}

TEST(PeopleTracker, KeepsTwoWalkersApartWithTheirOwnIds) {
  const LidarParams lidar = circle(720);
  PeopleTracker tracker;
  const Pose2 at{0.0, 0.0, 0.0};
  for (int k = 0; k < 10; ++k) {
    const double t = (k + 1) * 0.1;
    // Two walkers on either side of the sensor, one walking +x and one -x.
    tracker.update(at, scan(at, {{-1.0 + t, 2.0, 0.25}, {1.0 - t, -3.0, 0.25}}, lidar), lidar, t);
  }
  auto tracks = tracker.tracks();
  ASSERT_EQ(tracks.size(), 2u);
  if (tracks[0].y < tracks[1].y) std::swap(tracks[0], tracks[1]);
  EXPECT_NE(tracks[0].id, tracks[1].id);
  EXPECT_NEAR(tracks[0].vx, 1.0, 0.1);
  EXPECT_NEAR(tracks[1].vx, -1.0, 0.1);
  EXPECT_NEAR(tracks[0].vy, 0.0, 0.1);
  EXPECT_NEAR(tracks[1].vy, 0.0, 0.1);
}

TEST(PeopleTracker, MisuseIsRefusedAndChangesNothing) {
  const LidarParams lidar = circle(360);
  PeopleTracker tracker;
  const Pose2 at{0.0, 0.0, 0.0};
  tracker.update(at, scan(at, {{2.0, 0.0, 0.2}}, lidar), lidar, 1.0);
  EXPECT_THROW(tracker.update(at, scan(at, {{2.0, 0.0, 0.2}}, lidar), lidar, 1.0), std::invalid_argument);
  EXPECT_THROW(tracker.update(at, std::vector<double>(10, 1.0), lidar, 2.0), std::invalid_argument);
  EXPECT_THROW(tracker.update(at, scan(at, {}, lidar), lidar, std::nan("")), std::invalid_argument);
  EXPECT_EQ(tracker.updates(), 1);
  TrackerParams p;
  p.window = 1;
  EXPECT_THROW(PeopleTracker{p}, std::invalid_argument);
  p = TrackerParams{};
  p.gate = -1.0;
  EXPECT_THROW(PeopleTracker{p}, std::invalid_argument);
}

}  // namespace
}  // namespace hapf
