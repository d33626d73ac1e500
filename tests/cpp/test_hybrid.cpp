#include "hapf/hybrid.hpp"

#include "hapf/distance_transform.hpp"
#include "hapf/paper_maps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace hapf {
namespace {

TEST(Hybrid, ReachesBothPaperMapsUnderEveryModel) {
  for (int n : {1, 2}) {
    const PaperMap m = paper_map(n);
    for (CostModel model : {CostModel::ADDITIVE, CostModel::LENGTH_WEIGHTED, CostModel::TRAPEZOID}) {
      for (HybridPotential pot : {HybridPotential::TOTAL, HybridPotential::REPULSIVE}) {
        AStarParams p;
        p.cost_model = model;
        const HybridResult r = plan_hybrid(m.grid.occupancy(), m.start, m.goal,
                                           FieldParams::paper_table2(), p, pot);
        SCOPED_TRACE(testing::Message() << "map " << n << " " << to_string(model) << " "
                                        << to_string(pot));
        ASSERT_EQ(r.status, PlanStatus::REACHED);
        EXPECT_TRUE(r.metrics.collision_free);
        EXPECT_EQ(r.path(0, 0), m.start.row);
        EXPECT_EQ(r.path(r.path.rows() - 1, 1), m.goal.col);
        // 8-connected: consecutive cells are neighbours.
        for (Index i = 1; i < r.path.rows(); ++i) {
          EXPECT_LE(std::abs(r.path(i, 0) - r.path(i - 1, 0)), 1);
          EXPECT_LE(std::abs(r.path(i, 1) - r.path(i - 1, 1)), 1);
        }
      }
    }
  }
}

// The search that computes U where it reads it finds what A* on the built field finds:
// the same cost to the last bit, path, expansions and metrics, for every cost model,
// both potentials, both paper maps, and Table 1's divided distance mapping.
TEST(Hybrid, ComputedPotentialEqualsTheSearchOnTheBuiltField) {
  for (int n : {1, 2}) {
    const PaperMap m = paper_map(n);
    const OccupancyArray occ = m.grid.occupancy();
    for (const FieldParams& fp : {FieldParams::paper_table2(), FieldParams::paper_table1()}) {
      for (CostModel model : {CostModel::ADDITIVE, CostModel::LENGTH_WEIGHTED, CostModel::TRAPEZOID}) {
        for (HybridPotential pot : {HybridPotential::TOTAL, HybridPotential::REPULSIVE}) {
          AStarParams p;
          p.cost_model = model;
          const bool total = pot == HybridPotential::TOTAL;
          const HybridResult h = plan_hybrid(occ, m.start, m.goal, fp, p, pot);
          const FieldArray d = distance_transform(occ);
          const FieldArray u = potential_field(d, m.goal, fp, total);
          AStarPlanner planner(occ, u, p);
          const AStarResult want = planner.plan(
              m.start, m.goal,
              total ? Heuristic::attractive_bound(fp.attractive_gain) : Heuristic::grid_distance());
          SCOPED_TRACE(testing::Message() << "map " << n << " " << to_string(model) << " "
                                          << to_string(pot) << " xi " << fp.attractive_gain);
          ASSERT_EQ(h.status, want.status);
          EXPECT_EQ(h.cost, want.cost);
          EXPECT_EQ(h.expansions, want.expansions);
          EXPECT_TRUE(h.path == want.path);
          EXPECT_EQ(h.metrics.potential_cost, want.metrics.potential_cost);
          EXPECT_EQ(h.metrics.min_clearance, want.metrics.min_clearance);
          EXPECT_EQ(h.metrics.length, want.metrics.length);
          EXPECT_TRUE((h.potential_field() == u).all());
        }
      }
    }
  }
}

TEST(Hybrid, PotentialChoiceNames) {
  EXPECT_EQ(from_string<HybridPotential>("repulsive"), HybridPotential::REPULSIVE);
  EXPECT_THROW(from_string<HybridPotential>("attractive"), std::invalid_argument);
  const PaperMap m = paper_map(1);
  EXPECT_THROW(plan_hybrid(m.grid.occupancy(), {400, 0}, m.goal), std::out_of_range);
}

}  // namespace
}  // namespace hapf
