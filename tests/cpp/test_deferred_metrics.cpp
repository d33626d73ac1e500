#include "hapf/deferred_metrics.hpp"

#include "hapf/distance_transform.hpp"

#include <gtest/gtest.h>

namespace hapf {
namespace {

TEST(DeferredMetrics, EqualPathMetricsAndReadTheMapAsItWas) {
  OccupancyArray occ = OccupancyArray::Zero(12, 15);
  occ.block(3, 6, 6, 2).setOnes();
  FieldArray u(12, 15);
  for (Index i = 0; i < u.size(); ++i) u.data()[i] = 0.25 * static_cast<double>(i % 17);
  PathArray path(6, 2);
  path << 1, 1, 2, 2, 2, 3, 2, 4, 1, 5, 1, 6;
  const PathMetrics want = path_metrics(path, distance_transform(occ), u);
  const auto deferred = DeferredMetrics::of_path(path, occ, u);
  occ.setOnes();  // changes after the call do not reach the metrics
  u.setZero();
  const PathMetrics& got = deferred->get();
  EXPECT_EQ(got.length, want.length);
  EXPECT_EQ(got.min_clearance, want.min_clearance);
  EXPECT_EQ(got.mean_clearance, want.mean_clearance);
  EXPECT_EQ(got.smoothness, want.smoothness);
  EXPECT_EQ(got.potential_cost, want.potential_cost);
  EXPECT_EQ(got.collision_free, want.collision_free);
  EXPECT_GT(want.potential_cost, 0.0);
  EXPECT_EQ(&deferred->get(), &got);  // computed once
  EXPECT_THROW(DeferredMetrics::of_path(path, occ, FieldArray::Zero(3, 3)), std::invalid_argument);
}

// A view into a wider map (rows with a stride) is copied row by row as the map it shows.
TEST(DeferredMetrics, CopyAStridedViewOfTheMap) {
  OccupancyArray wide = OccupancyArray::Zero(12, 40);
  wide.block(3, 16, 6, 2).setOnes();  // the wall at columns 6-7 of the view
  wide.block(0, 0, 12, 10).setOnes(); // outside the view
  const OccupancyArray occ = wide.middleCols(10, 15);
  const FieldArray u = FieldArray::Constant(12, 15, 0.5);
  PathArray path(6, 2);
  path << 1, 1, 2, 2, 2, 3, 2, 4, 1, 5, 1, 6;
  const PathMetrics want = path_metrics(path, distance_transform(occ), u);
  const OccupancyView view = wide.middleCols(10, 15);
  ASSERT_NE(view.outerStride(), view.cols());
  const PathMetrics got = DeferredMetrics::of_path(path, view, u)->get();
  EXPECT_EQ(got.min_clearance, want.min_clearance);
  EXPECT_EQ(got.mean_clearance, want.mean_clearance);
  EXPECT_EQ(got.collision_free, want.collision_free);
}

TEST(DeferredMetrics, RunTheirComputationOnceOnFirstRead) {
  int calls = 0;
  DeferredMetrics m([&] {
    ++calls;
    PathMetrics p;
    p.length = 7.0;
    return p;
  });
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(m.get().length, 7.0);
  EXPECT_EQ(m.get().length, 7.0);
  EXPECT_EQ(calls, 1);
}

}  // namespace
}  // namespace hapf
