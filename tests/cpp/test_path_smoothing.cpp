#include "hapf/path_smoothing.hpp"

#include "hapf/astar.hpp"
#include "hapf/distance_transform.hpp"
#include "hapf/hybrid.hpp"
#include "hapf/paper_maps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace hapf {
namespace {

// The clearance definition written out again: nearest-cell distance at every point and
// at samples every 1/4 cell along each segment.
double least_clearance(const PathArray& p, const FieldArray& d) {
  double least = std::numeric_limits<double>::infinity();
  const auto at = [&](double r, double c) {
    return d(static_cast<Index>(std::round(r)), static_cast<Index>(std::round(c)));
  };
  for (Index i = 0; i < p.rows(); ++i) {
    least = std::min(least, at(p(i, 0), p(i, 1)));
    if (i == 0) continue;
    const double dr = p(i, 0) - p(i - 1, 0), dc = p(i, 1) - p(i - 1, 1);
    const auto n = static_cast<Index>(std::ceil(4.0 * std::hypot(dr, dc)));
    for (Index k = 1; k < n; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(n);
      least = std::min(least, at(p(i - 1, 0) + t * dr, p(i - 1, 1) + t * dc));
    }
  }
  return least;
}

TEST(PathSmoothing, NeverLongerNeverCollidingAndTheBoundIsKept) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  int smoothed = 0;
  for (int trial = 0; trial < 40; ++trial) {
    OccupancyArray occ(30, 45);
    for (Index i = 0; i < occ.size(); ++i) occ.data()[i] = uniform(rng) < 0.15;
    occ(0, 0) = occ(29, 44) = 0;
    const FieldArray d = distance_transform(occ);
    AStarParams ap;
    ap.potential_weight = 0.0;
    const AStarResult r = plan_astar(occ, FieldArray::Zero(30, 45), {0, 0}, {29, 44}, ap);
    if (r.status != PlanStatus::REACHED) continue;
    const PathArray input = r.path.cast<double>();
    for (double bound : {-1.0, 1.5}) {
      SmoothParams p;
      p.min_clearance = bound;
      p.data_weight = trial % 2 ? 0.2 : 0.0;
      const SmoothResult s = smooth_path(input, d, FieldArray::Zero(30, 45), p);
      ++smoothed;
      EXPECT_LE(s.after.length, s.before.length + 1e-9) << trial;
      EXPECT_TRUE(path_collision_free(s.path, d)) << trial;
      const double own = least_clearance(input, d);
      EXPECT_GE(least_clearance(s.path, d), std::min(s.min_clearance, own)) << trial;
      // Every new point keeps the bound; the input's own closer points stay as they are.
      EXPECT_GE(s.after.min_clearance, std::min(s.min_clearance, s.before.min_clearance)) << trial;
      if (bound < 0) EXPECT_EQ(s.min_clearance, s.before.min_clearance);
      EXPECT_EQ(s.path.row(0), input.row(0));
      EXPECT_EQ(s.path.row(s.path.rows() - 1), input.row(input.rows() - 1));
      EXPECT_LE(s.shortcut_points, input.rows());
    }
  }
  EXPECT_GT(smoothed, 40);
}

TEST(PathSmoothing, TheHybridsStaircaseOnMap2Turns) {
  const PaperMap m = paper_map(2);
  // The default hybrid (length_weighted on the total field) turns through 101 radians.
  const HybridResult r = plan_hybrid(m.grid.occupancy(), m.start, m.goal);
  ASSERT_EQ(r.status, PlanStatus::REACHED);
  const SmoothResult s = smooth_path(r.path.cast<double>(), r.distance, r.potential_field());
  EXPECT_GT(s.before.smoothness, 100.0);  // the grid staircase
  EXPECT_LT(s.after.smoothness, 0.25 * s.before.smoothness);
  EXPECT_LE(s.after.length, s.before.length);
  EXPECT_GE(s.after.min_clearance, s.min_clearance);
  EXPECT_TRUE(s.after.collision_free);
}

TEST(PathSmoothing, BadInput) {
  const FieldArray d = FieldArray::Constant(3, 3, 2.0);
  PathArray off(2, 2);
  off << 0, 0, 5, 5;
  EXPECT_THROW(smooth_path(off, d, d), std::invalid_argument);
  EXPECT_THROW(smooth_path(PathArray(0, 2), d, d), std::invalid_argument);
  SmoothParams p;
  p.smooth_weight = 1.5;
  PathArray one(1, 2);
  one << 1, 1;
  EXPECT_THROW(smooth_path(one, d, d, p), std::invalid_argument);
  EXPECT_EQ(smooth_path(one, d, d).path.rows(), 1);
}

}  // namespace
}  // namespace hapf
