#include "hapf/deferred_metrics.hpp"

#include "hapf/distance_transform.hpp"

#include <gtest/gtest.h>

#include <random>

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

// A view into a wider map (rows with a stride) is kept as the map it shows.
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

// Bits and back, against the bytes: widths on both sides of the 16-cell steps and the
// 64-cell words, any non-zero byte occupied, and strided views of a wider map.
TEST(OccupancyBits, UnpackToTheMapTheyWereMadeFrom) {
  std::mt19937 rng(7);
  for (const Index cols : {1, 2, 15, 16, 17, 63, 64, 65, 127, 128, 129, 200}) {
    for (const Index offset : {0, 3}) {
      OccupancyArray wide(5, cols + 2 * offset + 1);
      for (Index i = 0; i < wide.size(); ++i) {
        const auto draw = rng() % 4;  // a quarter each of 0, 1, 255 and 7
        wide.data()[i] = static_cast<std::uint8_t>(draw == 0 ? 0 : draw == 1 ? 1 : draw == 2 ? 255 : 7);
      }
      const OccupancyView view = wide.middleCols(offset, cols);
      const OccupancyArray got = OccupancyBits(view).unpack();
      ASSERT_EQ(got.rows(), 5);
      ASSERT_EQ(got.cols(), cols);
      for (Index r = 0; r < 5; ++r) {
        for (Index c = 0; c < cols; ++c) {
          ASSERT_EQ(got(r, c), view(r, c) != 0 ? 1 : 0) << "cols " << cols << " at (" << r << ", " << c << ")";
        }
      }
    }
  }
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
