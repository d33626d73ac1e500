#include "hapf/obstacle_layer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace hapf {
namespace {

// Two beams along the same line (a fov of 1e-9 rad): two ranges, one ray.
LidarParams two_beams_along_one_ray() {
  LidarParams lidar;
  lidar.beams = 2;
  lidar.fov = 1e-9;
  return lidar;
}

TEST(ObstacleLayer, MarksHitsAndClearsAlongRays) {
  // 20 x 40 cells of 0.1 m; a static wall in column 35; a person at x = 1.5.
  OccupancyArray stat = OccupancyArray::Zero(20, 40);
  for (Index r = 0; r < 20; ++r) stat(r, 35) = 1;
  const GridFrame g{20, 40, 0.1, 0.0, 0.0};
  ObstacleLayerParams params;
  params.obstacle_max_range = 2.5;
  params.raytrace_max_range = 3.0;
  ObstacleLayer layer(stat, g, params);
  DynamicMap map(stat);
  LidarParams lidar;
  lidar.beams = 3;
  lidar.fov = 0.1;
  const Pose2 sensor{0.55, 1.05, 0.0};
  std::vector<Disc> person{{1.5, 1.05, 0.2}};
  auto ranges = lidar_scan(stat, g, sensor, person, {}, lidar);
  EXPECT_NEAR(ranges[1], 0.75, 1e-12);
  MapUpdate u = layer.update(map, sensor, ranges, lidar);
  // The hit at x = 1.3 is cell column 13 of row 9 (y in [1.0, 1.1]).
  EXPECT_TRUE(layer.marks()(9, 13));
  EXPECT_TRUE(map.occupancy()(9, 13));
  EXPECT_GE(u.cells_flipped, 1);
  // The person walks away: the next scan sees the wall at x = 3.5 (2.95 m) and clears
  // the cells before it, the old mark among them.
  ranges = lidar_scan(stat, g, sensor, {}, {}, lidar);
  EXPECT_NEAR(ranges[1], 2.95, 1e-12);
  layer.update(map, sensor, ranges, lidar);
  EXPECT_FALSE(layer.marks()(9, 13));
  EXPECT_FALSE(map.occupancy()(9, 13));
  // The wall is static (never marked, never cleared), and beyond obstacle_max_range anyway.
  EXPECT_FALSE(layer.marks()(9, 35));
  EXPECT_TRUE(map.occupancy()(9, 35));
}

TEST(ObstacleLayer, ClearingStopsAtRaytraceRangeAndInfClearsToIt) {
  const OccupancyArray stat = OccupancyArray::Zero(10, 60);
  const GridFrame g{10, 60, 0.1, 0.0, 0.0};
  ObstacleLayer layer(stat, g);
  DynamicMap map(stat);
  const LidarParams lidar = two_beams_along_one_ray();
  // Mark two cells: one at 1 m and one at 2 m ahead (two scans).
  const Pose2 sensor{0.05, 0.55, 0.0};
  layer.update(map, sensor, {0.95, 0.95}, lidar);
  layer.update(map, sensor, {1.95, 1.95}, lidar);  // clears the first, marks the second
  EXPECT_FALSE(layer.marks()(4, 10));
  EXPECT_TRUE(layer.marks()(4, 20));
  // A far hit mark (3.5 m) is beyond obstacle_max_range: not marked; the ray clears to 3 m.
  layer.update(map, sensor, {3.45, 3.45}, lidar);
  EXPECT_FALSE(layer.marks()(4, 20));
  EXPECT_FALSE(layer.marks()(4, 35));
  // +inf clears to raytrace_max_range; -inf and NaN are skipped.
  layer.update(map, sensor, {1.45, 1.45}, lidar);
  EXPECT_TRUE(layer.marks()(4, 15));
  layer.update(map, sensor, {-std::numeric_limits<double>::infinity(), std::nan("")}, lidar);
  EXPECT_TRUE(layer.marks()(4, 15));
  layer.update(map, sensor, {std::numeric_limits<double>::infinity(), 1.45}, lidar);
  EXPECT_TRUE(layer.marks()(4, 15));  // the second beam marks it again
  EXPECT_THROW(layer.update(map, sensor, {1.0}, lidar), std::invalid_argument);
}

TEST(ObstacleLayer, ClearBeyondFreesOnlyTheMarksFartherThanTheDistance) {
  // 10 x 60 cells of 0.1 m; a static cell at column 50. Marks at 1 m and 2 m ahead of
  // a sensor at x = 0.05 (two beams, one scan each), the first kept by a second beam.
  OccupancyArray stat = OccupancyArray::Zero(10, 60);
  stat(4, 50) = 1;
  const GridFrame g{10, 60, 0.1, 0.0, 0.0};
  ObstacleLayer layer(stat, g);
  DynamicMap map(stat);
  const LidarParams lidar = two_beams_along_one_ray();
  const Pose2 sensor{0.05, 0.55, 0.0};
  layer.update(map, sensor, {1.95, 0.95}, lidar);  // marks (4, 20) and (4, 10)
  ASSERT_TRUE(layer.marks()(4, 10) && layer.marks()(4, 20));
  // Cell (4, 20)'s centre is 2.0 m from the sensor, (4, 10)'s 1.0 m: 1.5 m frees one.
  EXPECT_THROW(layer.clear_beyond(map, 0.05, 0.55, -1.0), std::invalid_argument);
  EXPECT_THROW(layer.clear_beyond(map, std::nan(""), 0.55, 1.0), std::invalid_argument);
  DynamicMap other(OccupancyArray::Zero(5, 5));
  EXPECT_THROW(layer.clear_beyond(other, 0.05, 0.55, 1.0), std::invalid_argument);
  EXPECT_TRUE(layer.marks()(4, 20));  // nothing changed on a throw
  const MapUpdate u = layer.clear_beyond(map, 0.05, 0.55, 1.5);
  EXPECT_EQ(u.cells_flipped, 1);
  EXPECT_FALSE(layer.marks()(4, 20));
  EXPECT_FALSE(map.occupancy()(4, 20));
  EXPECT_TRUE(layer.marks()(4, 10));
  EXPECT_TRUE(map.occupancy()(4, 10));
  // The static map stays, however far.
  EXPECT_TRUE(map.occupancy()(4, 50));
  EXPECT_EQ(layer.clear_beyond(map, 0.05, 0.55, 0.0).cells_flipped, 1);
  EXPECT_FALSE(layer.marks().any());
  EXPECT_TRUE(map.occupancy()(4, 50));
}

}  // namespace
}  // namespace hapf
