#include "hapf/apf_planner.hpp"

#include "hapf/paper_maps.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hapf {
namespace {

FieldParams attraction_only(double xi = 1.0) {
  FieldParams p;
  p.attractive_gain = xi;
  p.repulsive_gain = 0.0;
  return p;
}

TEST(Apf, StraightLineReachesTheGoal) {
  // 1 x 11, goal at col 10: the descent moves one cell right per step and stops
  // at col 8, within the tolerance of 2, after 8 steps.
  const Fields f = compute_fields(OccupancyArray::Zero(1, 11), {0, 10}, attraction_only());
  const ApfResult r = plan_apf(f, {0, 0}, {0, 10});
  EXPECT_EQ(r.status, PlanStatus::REACHED);
  EXPECT_EQ(r.iterations, 8);
  ASSERT_EQ(r.path.rows(), 9);
  for (Index i = 0; i < 9; ++i) {
    EXPECT_DOUBLE_EQ(r.path(i, 0), 0.0);
    EXPECT_DOUBLE_EQ(r.path(i, 1), static_cast<double>(i));
  }
  EXPECT_DOUBLE_EQ(r.stop_point(1), 8.0);
  EXPECT_DOUBLE_EQ(r.metrics.length, 8.0);
  EXPECT_TRUE(r.metrics.collision_free);
}

TEST(Apf, StartWithinToleranceTakesNoStep) {
  const Fields f = compute_fields(OccupancyArray::Zero(3, 3), {1, 1}, attraction_only());
  const ApfResult r = plan_apf(f, {0, 0}, {1, 1});
  EXPECT_EQ(r.status, PlanStatus::REACHED);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.path.rows(), 1);
}

TEST(Apf, EveryFailureStatus) {
  // START_BLOCKED.
  OccupancyArray occ = OccupancyArray::Zero(1, 11);
  occ(0, 5) = 1;
  // Offset 1 keeps the obstacle's potential finite (0 with gain 0); with offset 0 it
  // would be +inf and turn the descent back.
  FieldParams no_barrier = attraction_only();
  no_barrier.distance_offset = 1.0;
  const Fields f = compute_fields(occ, {0, 10}, no_barrier);
  EXPECT_EQ(plan_apf(f, {0, 5}, {0, 10}).status, PlanStatus::START_BLOCKED);
  // COLLISION: no repulsion, so the descent runs into the obstacle at col 5.
  const ApfResult hit = plan_apf(f, {0, 0}, {0, 10});
  EXPECT_EQ(hit.status, PlanStatus::COLLISION);
  EXPECT_EQ(hit.iterations, 4);
  EXPECT_DOUBLE_EQ(hit.stop_point(1), 4.0);
  // MAX_ITERATIONS.
  ApfParams few;
  few.max_iterations = 3;
  const ApfResult cut = plan_apf(compute_fields(OccupancyArray::Zero(1, 11), {0, 10}, attraction_only()),
                                 {0, 0}, {0, 10}, few);
  EXPECT_EQ(cut.status, PlanStatus::MAX_ITERATIONS);
  EXPECT_EQ(cut.iterations, 3);
  // LOCAL_MINIMUM: no attraction and no obstacle, so the gradient is zero everywhere.
  const ApfResult flat =
      plan_apf(compute_fields(OccupancyArray::Zero(4, 4), {3, 3}, attraction_only(0.0)), {0, 0}, {3, 3});
  EXPECT_EQ(flat.status, PlanStatus::LOCAL_MINIMUM);
  EXPECT_EQ(flat.iterations, 0);
}

TEST(Apf, WallInOneDimensionIsATrapNotARunToMaxIterations) {
  // 1 x 41: an obstacle at col 20 between the start and the goal. The repulsion
  // stops the descent in front of it, where it turns back and forth.
  OccupancyArray occ = OccupancyArray::Zero(1, 41);
  occ(0, 20) = 1;
  FieldParams p;
  p.attractive_gain = 0.01;
  p.repulsive_gain = 50.0;
  p.influence_distance = 8.0;
  const Fields f = compute_fields(occ, {0, 30}, p);
  const ApfResult r = plan_apf(f, {0, 0}, {0, 30});
  EXPECT_TRUE(r.status == PlanStatus::OSCILLATION || r.status == PlanStatus::LOCAL_MINIMUM)
      << to_string(r.status);
  EXPECT_LT(r.iterations, 60);
  EXPECT_LT(r.stop_point(1), 20.0);
}

TEST(Apf, PaperMapsWithTable1) {
  for (int n : {1, 2}) {
    const PaperMap m = paper_map(n);
    const Fields f = compute_fields(m.grid.occupancy(), m.goal, FieldParams::paper_table1());
    const ApfResult r = plan_apf(f, m.start, m.goal);
    SCOPED_TRACE(n);
    if (n == 1) {
      EXPECT_EQ(r.status, PlanStatus::REACHED);
    } else {
      EXPECT_TRUE(r.status == PlanStatus::OSCILLATION || r.status == PlanStatus::LOCAL_MINIMUM)
          << to_string(r.status);
      EXPECT_LT(r.iterations, 1000);
    }
    EXPECT_TRUE(r.metrics.collision_free);
  }
}

TEST(Apf, BilinearSamplingAlsoReachesOnMap1) {
  const PaperMap m = paper_map(1);
  const Fields f = compute_fields(m.grid.occupancy(), m.goal, FieldParams::paper_table1());
  ApfParams p;
  p.sampling = GradientSampling::BILINEAR;
  EXPECT_EQ(plan_apf(f, m.start, m.goal, p).status, PlanStatus::REACHED);
}

TEST(Apf, InvalidInputThrows) {
  const Fields f = compute_fields(OccupancyArray::Zero(3, 3), {1, 1}, attraction_only());
  EXPECT_THROW(plan_apf(f, {3, 0}, {1, 1}), std::out_of_range);
  EXPECT_THROW(plan_apf(f, {0, 0}, {1, 5}), std::out_of_range);
  ApfParams p;
  p.step = 0;
  EXPECT_THROW(plan_apf(f, {0, 0}, {1, 1}, p), std::invalid_argument);
  p = {};
  p.max_iterations = -1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.oscillation_window = 0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.goal_tolerance = -1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace hapf
