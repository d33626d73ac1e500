#include "hapf/lidar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>

namespace hapf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// The oracle: march along the ray in steps of 1e-4 m and report the first sample inside
// an occupied square, a disc or a box (so it agrees to within a step).
double marched(const OccupancyArray& occ, const GridFrame& g, double x, double y, double a,
               const std::vector<Disc>& discs, const std::vector<Box>& boxes, double range_max) {
  const double step = 1e-4;
  for (double t = 0.0; t <= range_max; t += step) {
    const double px = x + t * std::cos(a), py = y + t * std::sin(a);
    for (const Disc& d : discs) if (std::hypot(px - d.x, py - d.y) <= d.radius) return t;
    for (const Box& b : boxes) {
      if (std::abs(px - b.x) <= b.width / 2 && std::abs(py - b.y) <= b.height / 2) return t;
    }
    const double gx = (px - g.origin_x) / g.resolution, gy = (py - g.origin_y) / g.resolution;
    if (gx < 0 || gy < 0 || gx >= g.cols || gy >= g.rows) continue;
    const Index r = g.rows - 1 - static_cast<Index>(gy), c = static_cast<Index>(gx);
    if (occ(r, c)) return t;
  }
  return kInf;
}

TEST(GridRay, VisitsTheCellsASampledRayPasses) {
  const GridFrame g{20, 30, 0.5, -3.0, 1.0};
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ux(-3.0, 12.0), uy(1.0, 11.0), ua(-kPi, kPi);
  for (int k = 0; k < 200; ++k) {
    const double x = ux(rng), y = uy(rng), a = ua(rng);
    std::set<std::pair<Index, Index>> seen;
    double last = 0.0;
    traverse_grid_ray(g, x, y, std::cos(a), std::sin(a), 8.0, [&](Index r, Index c, double t0, double t1) {
      EXPECT_GE(t0, last - 1e-9);
      EXPECT_LE(t0, t1 + 1e-12);
      last = t1;
      seen.insert({r, c});
      return false;
    });
    for (double t = 1e-6; t < 8.0; t += 1e-3) {
      const double gx = (x + t * std::cos(a) + 3.0) / 0.5, gy = (y + t * std::sin(a) - 1.0) / 0.5;
      if (gx < 0 || gy < 0 || gx >= 30 || gy >= 20) continue;
      const std::pair<Index, Index> cell{19 - static_cast<Index>(gy), static_cast<Index>(gx)};
      // A sample within 1e-9 of a cell corner may fall in a cell the exact ray only touches.
      EXPECT_TRUE(seen.count(cell)) << k << " t=" << t;
    }
  }
}

TEST(Lidar, MatchesARayMarchingOracleWithOcclusion) {
  std::mt19937 rng(5);
  std::bernoulli_distribution wall(0.04);
  OccupancyArray occ(40, 50);
  for (Index r = 0; r < 40; ++r) for (Index c = 0; c < 50; ++c) occ(r, c) = wall(rng) ? 1 : 0;
  const GridFrame g{40, 50, 0.1, 0.0, 0.0};
  const std::vector<Disc> discs{{2.0, 2.0, 0.2}, {3.5, 1.0, 0.3}, {1.0, 3.0, 0.15}};
  const std::vector<Box> boxes{{4.0, 3.0, 0.4, 0.2}, {0.8, 0.8, 0.3, 0.5}};
  LidarParams p;
  p.beams = 91;
  p.fov = 2 * kPi;
  p.range_min = 0.0;
  p.range_max = 6.0;
  for (const Pose2 pose : {Pose2{2.55, 2.05, 0.3}, Pose2{1.23, 1.77, -2.0}, Pose2{4.4, 0.4, 1.0}}) {
    const std::vector<double> r = lidar_scan(occ, g, pose, discs, boxes, p);
    ASSERT_EQ(r.size(), 91u);
    for (int i = 0; i < p.beams; ++i) {
      const double want = marched(occ, g, pose.x, pose.y, p.beam_angle(pose.yaw, i), discs, boxes, 6.0);
      if (std::isinf(want)) {
        EXPECT_TRUE(std::isinf(r[i]) && r[i] > 0) << i;
      } else {
        EXPECT_NEAR(r[i], want, 2e-4) << i;
      }
    }
  }
}

TEST(Lidar, ADiscBehindAWallIsUnseenAndRep117Holds) {
  OccupancyArray occ = OccupancyArray::Zero(10, 40);
  for (Index r = 0; r < 10; ++r) occ(r, 20) = 1;  // a wall at x in [2.0, 2.1]
  const GridFrame g{10, 40, 0.1, 0.0, 0.0};
  LidarParams p;
  p.beams = 3;
  p.fov = 0.2;
  p.range_min = 0.1;
  p.range_max = 30.0;
  const std::vector<Disc> behind{{3.0, 0.5, 0.3}};
  const auto r = lidar_scan(occ, g, {1.0, 0.5, 0.0}, behind, {}, p);
  EXPECT_NEAR(r[1], 1.0, 1e-12);  // the wall, not the disc
  // With the wall gone the disc is seen at 3.0 - 0.3 - 1.0 = 1.7; pointed away, +inf.
  const OccupancyArray empty = OccupancyArray::Zero(10, 40);
  EXPECT_NEAR(lidar_scan(empty, g, {1.0, 0.5, 0.0}, behind, {}, p)[1], 1.7, 1e-12);
  EXPECT_EQ(lidar_scan(empty, g, {1.0, 0.5, kPi}, behind, {}, p)[1], kInf);
  // Too near: -inf.
  EXPECT_EQ(lidar_scan(empty, g, {2.65, 0.5, 0.0}, behind, {}, p)[1], -kInf);
  p.beams = 1;
  EXPECT_THROW(lidar_scan(empty, g, {1.0, 0.5, 0.0}, behind, {}, p), std::invalid_argument);
}

TEST(Lidar, NoiseIsSeededAndGaussian) {
  const OccupancyArray empty = OccupancyArray::Zero(10, 10);
  const GridFrame g{10, 10, 1.0, 0.0, 0.0};
  LidarParams p;
  p.beams = 2000;
  p.fov = 0.001;
  p.noise_std = 0.05;
  p.seed = 9;
  const std::vector<Disc> wall{{8.0, 5.0, 1.0}};
  const auto a = lidar_scan(empty, g, {2.0, 5.0, 0.0}, wall, {}, p);
  const auto b = lidar_scan(empty, g, {2.0, 5.0, 0.0}, wall, {}, p);
  EXPECT_EQ(a, b);
  double mean = 0, var = 0;
  for (double v : a) mean += v / a.size();
  for (double v : a) var += (v - mean) * (v - mean) / a.size();
  EXPECT_NEAR(mean, 5.0, 0.01);
  EXPECT_NEAR(std::sqrt(var), 0.05, 0.005);
}

}  // namespace
}  // namespace hapf
