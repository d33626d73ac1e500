#include "hapf/navfn.hpp"

#include "hapf/astar.hpp"
#include "hapf/distance_transform.hpp"
#include "hapf/fields.hpp"
#include "hapf/paper_maps.hpp"
#include "hapf/path_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace hapf {
namespace {

struct RandomMap {
  OccupancyArray occ;
  FieldArray u;
};

RandomMap random_map(std::mt19937& rng, Index rows, Index cols, double density) {
  RandomMap m{OccupancyArray(rows, cols), FieldArray(rows, cols)};
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (Index i = 0; i < m.occ.size(); ++i) {
    m.occ.data()[i] = uniform(rng) < density;
    m.u.data()[i] = 5.0 * uniform(rng);
  }
  m.occ(0, 0) = m.occ(rows - 1, cols - 1) = 0;
  return m;
}

TEST(Navfn, NeighbourDescentHasTheOptimalCostOfAStar) {
  std::mt19937 rng(5);
  int reached = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const RandomMap m = random_map(rng, 12 + trial % 9, 15 + trial % 7, 0.25);
    for (CostModel model : {CostModel::ADDITIVE, CostModel::LENGTH_WEIGHTED, CostModel::TRAPEZOID}) {
      for (int connectivity : {4, 8}) {
        NavfnParams np;
        np.cost_model = model;
        np.connectivity = connectivity;
        np.corner_cutting = trial % 2 == 1;
        AStarParams ap;
        ap.cost_model = model;
        ap.connectivity = connectivity;
        ap.corner_cutting = np.corner_cutting;
        const Cell goal{m.occ.rows() - 1, m.occ.cols() - 1};
        const NavfnResult nav = plan_navfn(m.occ, m.u, {0, 0}, goal, np);
        const AStarResult astar = plan_astar(m.occ, m.u, {0, 0}, goal, ap);
        ASSERT_EQ(nav.status, astar.status) << trial;
        if (astar.status != PlanStatus::REACHED) continue;
        ++reached;
        EXPECT_NEAR(nav.cost, astar.cost, 1e-9 * astar.cost) << trial << " " << to_string(model);
        // The path's own cost, step by step, is the field's value at the start.
        double along = 0.0;
        for (Index i = 1; i < nav.path.rows(); ++i) {
          const Index ar = static_cast<Index>(nav.path(i - 1, 0)), ac = static_cast<Index>(nav.path(i - 1, 1));
          const Index br = static_cast<Index>(nav.path(i, 0)), bc = static_cast<Index>(nav.path(i, 1));
          const double len = (ar != br && ac != bc) ? kSqrt2 : 1.0;
          along += with_cost_model(model, [&](auto tag) {
            return edge_cost<decltype(tag)::value>(len, 1.0, m.u(ar, ac), m.u(br, bc));
          });
        }
        EXPECT_NEAR(along, nav.cost, 1e-9 * nav.cost);
        EXPECT_EQ(*nav.iterations, nav.path.rows() - 1);
      }
    }
  }
  EXPECT_GT(reached, 100);  // the oracle was exercised
}

TEST(Navfn, TheFieldHasNoLocalMinimumButTheGoal) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const RandomMap m = random_map(rng, 20, 25, 0.3);
    const NavfnResult r = plan_navfn(m.occ, m.u, {0, 0}, {19, 24});
    const FieldArray& g = r.cost_to_goal;
    const GridGraph graph(OccupancyMap(m.occ.data(), 20, 25), 8, false);
    for (Index row = 0; row < 20; ++row) {
      for (Index col = 0; col < 25; ++col) {
        if (!std::isfinite(g(row, col)) || (row == 19 && col == 24)) continue;
        bool lower = false;
        graph.for_each_successor(row * 25 + col, row, col, [&](int, Index v, Index, Index) {
          lower = lower || g.data()[v] < g(row, col);
        });
        EXPECT_TRUE(lower) << trial << " at (" << row << ", " << col << ")";
      }
    }
    EXPECT_EQ(g(19, 24), 0.0);
  }
}

TEST(Navfn, GradientDescentReachesTheGoalWithoutCollision) {
  std::mt19937 rng(13);
  NavfnParams p;
  p.descent = NavfnDescent::GRADIENT;
  for (int trial = 0; trial < 30; ++trial) {
    const RandomMap m = random_map(rng, 30, 40, 0.2);
    const NavfnResult r = plan_navfn(m.occ, m.u, {0, 0}, {29, 39}, p);
    if (!std::isfinite(plan_navfn(m.occ, m.u, {0, 0}, {29, 39}).cost)) {
      EXPECT_EQ(r.status, PlanStatus::NO_PATH);
      continue;
    }
    ASSERT_EQ(r.status, PlanStatus::REACHED) << trial;
    EXPECT_TRUE(path_collision_free(r.path, distance_transform(m.occ))) << trial;
    EXPECT_EQ(r.path(r.path.rows() - 1, 0), 29.0);
    EXPECT_EQ(r.path(r.path.rows() - 1, 1), 39.0);
  }
  // Map 2, where APF is trapped: the navigation function is not.
  const PaperMap m = paper_map(2);
  const Fields f = compute_fields(m.grid.occupancy(), m.goal, FieldParams::paper_table2());
  FieldArray rep = f.repulsive;
  for (Index i = 0; i < rep.size(); ++i) {
    if (!std::isfinite(rep.data()[i])) rep.data()[i] = 0.0;  // obstacles: any value
  }
  const NavfnResult r = plan_navfn(m.grid.occupancy(), rep, m.start, m.goal, p);
  ASSERT_EQ(r.status, PlanStatus::REACHED);
  EXPECT_TRUE(r.metrics.collision_free);
}

TEST(Navfn, Statuses) {
  OccupancyArray occ = OccupancyArray::Zero(3, 3);
  occ.col(1).setOnes();
  const FieldArray u = FieldArray::Zero(3, 3);
  EXPECT_EQ(plan_navfn(occ, u, {0, 0}, {2, 2}).status, PlanStatus::NO_PATH);
  EXPECT_EQ(plan_navfn(occ, u, {0, 1}, {2, 2}).status, PlanStatus::START_BLOCKED);
  EXPECT_EQ(plan_navfn(occ, u, {0, 0}, {1, 1}).status, PlanStatus::GOAL_BLOCKED);
  NavfnParams few;
  few.max_expansions = 2;
  const NavfnResult capped = plan_navfn(OccupancyArray::Zero(5, 5), FieldArray::Zero(5, 5), {0, 0},
                                        {4, 4}, few);
  EXPECT_EQ(capped.status, PlanStatus::EXPANSION_LIMIT);
  EXPECT_EQ(*capped.expansions, 2);
  const NavfnResult same = plan_navfn(OccupancyArray::Zero(2, 2), FieldArray::Zero(2, 2), {1, 1}, {1, 1});
  EXPECT_EQ(same.status, PlanStatus::REACHED);
  EXPECT_EQ(same.path.rows(), 1);
  EXPECT_EQ(same.cost, 0.0);
  FieldArray bad = FieldArray::Zero(3, 3);
  bad(0, 0) = -1.0;
  EXPECT_THROW(plan_navfn(occ, bad, {0, 0}, {2, 2}), std::invalid_argument);
  EXPECT_THROW(plan_navfn(occ, u, {3, 0}, {2, 2}), std::out_of_range);
}

}  // namespace
}  // namespace hapf
