#include "hapf/path_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hapf {
namespace {

TEST(PathMetrics, HandComputedLShape) {
  // 5 x 5, one obstacle at (4, 4); the path (0,0) -> (0,2) -> (2,2).
  FieldArray distance(5, 5);
  for (Index r = 0; r < 5; ++r) {
    for (Index c = 0; c < 5; ++c) distance(r, c) = std::hypot(4.0 - r, 4.0 - c);
  }
  FieldArray u = FieldArray::Zero(5, 5);
  u(0, 2) = 2.0;
  u(2, 2) = 4.0;
  PathArray path(3, 2);
  path << 0, 0, 0, 2, 2, 2;
  const PathMetrics m = path_metrics(path, distance, u);
  EXPECT_DOUBLE_EQ(m.length, 4.0);
  EXPECT_DOUBLE_EQ(m.smoothness, M_PI / 2);
  EXPECT_DOUBLE_EQ(m.min_clearance, std::hypot(2.0, 2.0));
  EXPECT_DOUBLE_EQ(m.mean_clearance, (std::hypot(4.0, 4.0) + std::hypot(4.0, 2.0) + std::hypot(2.0, 2.0)) / 3);
  // Trapezoid per segment: 2 * (0 + 2) / 2 + 2 * (2 + 4) / 2 = 8.
  EXPECT_DOUBLE_EQ(m.potential_cost, 8.0);
  EXPECT_TRUE(m.collision_free);
}

TEST(PathMetrics, SegmentThroughAnObstacleIsACollision) {
  FieldArray distance = FieldArray::Constant(1, 5, 1.0);
  distance(0, 2) = 0.0;  // the obstacle
  PathArray path(2, 2);
  path << 0, 0, 0, 4;  // both ends free, the segment crosses col 2
  EXPECT_FALSE(path_collision_free(path, distance));
  path << 0, 0, 0, 1;
  EXPECT_TRUE(path_collision_free(path, distance));
  PathArray off(1, 2);
  off << 0, 7;
  EXPECT_FALSE(path_collision_free(off, distance));
}

TEST(PathMetrics, ReversalAndRepeatedPoints) {
  const FieldArray distance = FieldArray::Constant(1, 4, 3.0);
  PathArray path(4, 2);
  path << 0, 0, 0, 1, 0, 1, 0, 0;  // right, stay, left: one half turn
  const PathMetrics m = path_metrics(path, distance, FieldArray::Zero(1, 4));
  EXPECT_DOUBLE_EQ(m.length, 2.0);
  EXPECT_DOUBLE_EQ(m.smoothness, M_PI);
}

}  // namespace
}  // namespace hapf
