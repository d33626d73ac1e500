#include "hapf/navfn.hpp"

#include "hapf/astar.hpp"
#include "hapf/distance_transform.hpp"
#include "hapf/field_pool.hpp"
#include "hapf/fields.hpp"
#include "hapf/paper_maps.hpp"
#include "hapf/path_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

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

// Every field of two metrics, compared exactly.
void expect_same_metrics(const PathMetrics& a, const PathMetrics& b, int trial) {
  EXPECT_EQ(a.length, b.length) << trial;
  EXPECT_EQ(a.min_clearance, b.min_clearance) << trial;
  EXPECT_EQ(a.mean_clearance, b.mean_clearance) << trial;
  EXPECT_EQ(a.smoothness, b.smoothness) << trial;
  EXPECT_EQ(a.potential_cost, b.potential_cost) << trial;
  EXPECT_EQ(a.collision_free, b.collision_free) << trial;
}

TEST(Navfn, MetricsOnReadAreTheEagerMetrics) {
  std::mt19937 rng(21);
  int reached = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const RandomMap m = random_map(rng, 25, 33, 0.25);
    NavfnParams p;
    p.descent = trial % 2 ? NavfnDescent::GRADIENT : NavfnDescent::NEIGHBOUR;
    const NavfnResult eager = plan_navfn(m.occ, m.u, {0, 0}, {24, 32}, p);
    const NavfnResult lazy = plan_navfn_metrics_on_read(m.occ, m.u, {0, 0}, {24, 32}, p);
    ASSERT_EQ(lazy.status, eager.status) << trial;
    EXPECT_EQ(lazy.cost, eager.cost) << trial;
    EXPECT_TRUE(lazy.path.isApprox(eager.path, 0.0)) << trial;
    EXPECT_EQ(eager.deferred_metrics, nullptr);
    if (eager.status != PlanStatus::REACHED) {
      EXPECT_EQ(lazy.deferred_metrics, nullptr) << trial;
      continue;
    }
    ++reached;
    ASSERT_NE(lazy.deferred_metrics, nullptr) << trial;
    expect_same_metrics(lazy.path_metrics(), eager.metrics, trial);
    p.compute_metrics = false;
    EXPECT_EQ(plan_navfn_metrics_on_read(m.occ, m.u, {0, 0}, {24, 32}, p).deferred_metrics, nullptr);
  }
  EXPECT_GT(reached, 10);
}

TEST(Navfn, ResultsRecycleTheirFieldAndAKeptBufferIsWrittenEverywhere) {
  // 400 x 400 cells: a field of 1.2 MiB, large enough for the pool to keep.
  std::mt19937 rng(3);
  const RandomMap m = random_map(rng, 400, 400, 0.2);
  NavfnParams p;
  p.compute_metrics = false;
  clear_field_pool();
  FieldArray expected;
  {
    const NavfnResult r = plan_navfn(m.occ, m.u, {0, 0}, {399, 399}, p);
    ASSERT_EQ(r.status, PlanStatus::REACHED);
    EXPECT_EQ(field_pool_bytes(), 0u);
    expected = r.cost_to_goal;
  }
  EXPECT_EQ(field_pool_bytes(), sizeof(double) * 400 * 400);  // the result handed its field back
  // A kept buffer full of NaN: every cell must be written (inf where unreachable).
  clear_field_pool();
  FieldArray dirty = pooled_field(400, 400);
  dirty.setConstant(std::numeric_limits<double>::quiet_NaN());
  recycle_field(dirty);
  const NavfnResult r = plan_navfn(m.occ, m.u, {0, 0}, {399, 399}, p);
  EXPECT_EQ(field_pool_bytes(), 0u);  // it took the kept buffer
  std::int64_t unreachable = 0;
  for (Index i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(r.cost_to_goal.data()[i], expected.data()[i]) << "cell " << i;
    unreachable += std::isinf(expected.data()[i]);
  }
  EXPECT_GT(unreachable, 0);  // obstacles and walled-in cells: the inf fill was checked
  clear_field_pool();
}

TEST(Navfn, PartialFieldsUnderABudgetAreThoseOfASearchWithAClosedSet) {
  // The oracle: Dijkstra with a closed set and a scan for the least (g, cell), from scratch,
  // for both open lists of the field (unit buckets, and the radix heap for large edges).
  std::mt19937 rng(17);
  int limited = 0;
  for (int trial = 0; trial < 12; ++trial) {
    RandomMap m = random_map(rng, 14, 17, 0.2);
    // Odd trials: a few cells of potential 1e5, so that an edge can cost more than the
    // largest ring of unit buckets holds, and the field takes the radix heap.
    if (trial % 2 == 1) {
      for (Index i = 7; i < m.u.size(); i += 31) m.u.data()[i] = 1e5;
    }
    const Index n = m.occ.size(), cols = m.occ.cols();
    const GridGraph graph(OccupancyMap(m.occ.data(), m.occ.rows(), cols), 8, false);
    const Index goal = n - 1;
    std::vector<double> g(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
    std::vector<bool> closed(static_cast<std::size_t>(n), false);
    g[static_cast<std::size_t>(goal)] = 0.0;
    const std::int64_t budget = 5 + 11 * trial;
    const auto next_open = [&] {  // the open cell of least g (the first of equals), or -1
      Index v = -1;
      for (Index i = 0; i < n; ++i) {
        const auto si = static_cast<std::size_t>(i);
        if (!closed[si] && std::isfinite(g[si]) && (v < 0 || g[si] < g[static_cast<std::size_t>(v)])) v = i;
      }
      return v;
    };
    std::int64_t settled = 0;
    for (; settled < budget; ++settled) {
      const Index v = next_open();
      if (v < 0) break;
      closed[static_cast<std::size_t>(v)] = true;
      graph.for_each_predecessor(v, v / cols, v % cols, [&](int k, Index u, Index, Index) {
        const double through = g[static_cast<std::size_t>(v)] +
                               edge_cost<CostModel::LENGTH_WEIGHTED>(kMoves[k].length, 1.0, m.u.data()[u], m.u.data()[v]);
        if (!closed[static_cast<std::size_t>(u)] && through < g[static_cast<std::size_t>(u)]) {
          g[static_cast<std::size_t>(u)] = through;
        }
      });
    }
    NavfnParams p;
    p.max_expansions = budget;
    const NavfnResult r = plan_navfn(m.occ, m.u, {0, 0}, {m.occ.rows() - 1, cols - 1}, p);
    const bool cut = next_open() >= 0;  // cells were left when the budget ran out
    limited += cut;
    EXPECT_EQ(r.status == PlanStatus::EXPANSION_LIMIT, cut) << trial;
    EXPECT_EQ(*r.expansions, settled) << trial;
    for (Index i = 0; i < n; ++i) EXPECT_EQ(r.cost_to_goal.data()[i], g[static_cast<std::size_t>(i)]) << trial << " cell " << i;
  }
  EXPECT_GE(limited, 8);  // most trials stopped part way
}

}  // namespace
}  // namespace hapf
