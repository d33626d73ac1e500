#include "hapf/hybrid.hpp"

#include "hapf/distance_transform.hpp"
#include "hapf/field_pool.hpp"
#include "hapf/paper_maps.hpp"
#include "hapf/parallel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace hapf {
namespace {

// The same search result to the last bit: status, cost, expansions, path and metrics.
void expect_same_result(const AStarResult& got, const AStarResult& want) {
  ASSERT_EQ(got.status, want.status);
  EXPECT_EQ(got.cost, want.cost);
  EXPECT_EQ(got.expansions, want.expansions);
  EXPECT_TRUE(got.path == want.path);
  EXPECT_EQ(got.metrics.length, want.metrics.length);
  EXPECT_EQ(got.metrics.min_clearance, want.metrics.min_clearance);
  EXPECT_EQ(got.metrics.mean_clearance, want.metrics.mean_clearance);
  EXPECT_EQ(got.metrics.smoothness, want.metrics.smoothness);
  EXPECT_EQ(got.metrics.potential_cost, want.metrics.potential_cost);
  EXPECT_EQ(got.metrics.collision_free, want.metrics.collision_free);
}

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
          expect_same_result(h, want);
          EXPECT_TRUE((h.potential_field() == u).all());
        }
      }
    }
  }
}

// With a set thread count a map of 64k cells or more takes the overlapped path (the
// search makes rows final as it reaches them while a pool thread fills the rest); one
// thread takes the plain one. Both give the same result to the last bit: status, cost,
// expansions, path, metrics and the whole distance transform.
TEST(Hybrid, OverlappedTransformAndSearchEqualThePlainOnes) {
  struct Case {
    int map;
    int scale;
  };
  for (const Case c : {Case{1, 1}, Case{2, 1}, Case{1, 2}}) {
    const PaperMap m = paper_map(c.map);
    const OccupancyArray& small = m.grid.occupancy();
    OccupancyArray occ(small.rows() * c.scale, small.cols() * c.scale);
    for (Index r = 0; r < occ.rows(); ++r) {
      for (Index col = 0; col < occ.cols(); ++col) occ(r, col) = small(r / c.scale, col / c.scale);
    }
    const Cell start{m.start.row * c.scale, m.start.col * c.scale};
    const Cell goal{m.goal.row * c.scale, m.goal.col * c.scale};
    for (HybridPotential pot : {HybridPotential::TOTAL, HybridPotential::REPULSIVE}) {
      SCOPED_TRACE(testing::Message() << "map " << c.map << " x" << c.scale << " " << to_string(pot));
      set_num_threads(1);
      ASSERT_FALSE(BandedDistanceTransform::runs_in_parallel(occ));
      const HybridResult want = plan_hybrid(occ, start, goal, FieldParams::paper_table2(), {}, pot);
      set_num_threads(2);
      ASSERT_TRUE(BandedDistanceTransform::runs_in_parallel(occ));
      for (int repeat = 0; repeat < 3; ++repeat) {  // the threads meet differently each time
        // The distance buffer the plan takes from the pool holds zeros: U is +inf there
        // (Table 2 has no offset), so reading a row before it is final throws.
        clear_field_pool();
        FieldArray poison = FieldArray::Zero(occ.rows(), occ.cols());
        recycle_field(poison);
        ASSERT_EQ(field_pool_bytes(), static_cast<std::size_t>(occ.size()) * sizeof(double));
        const HybridResult got = plan_hybrid(occ, start, goal, FieldParams::paper_table2(), {}, pot);
        expect_same_result(got, want);
        EXPECT_TRUE((got.distance == want.distance).all());
      }
      set_num_threads(0);
    }
  }
}

// The search alone, through the gate and with no other thread: every row it reads is
// made final first (unread rows keep the zeros, where U would be +inf and throw), and
// it finds what the search on the whole transform finds.
TEST(Hybrid, GatedSearchMakesEveryRowItReadsFinal) {
  struct Query {
    OccupancyArray occ;
    Cell start;
    Cell goal;
    bool local;  // the search stays in the top band: the rows below stay unread
  };
  std::vector<Query> queries;
  for (int n : {1, 2}) {
    const PaperMap m = paper_map(n);
    queries.push_back({m.grid.occupancy(), m.start, m.goal, false});
  }
  OccupancyArray tall = OccupancyArray::Zero(1200, 100);
  tall.block(2, 40, 8, 5).setOnes();
  queries.push_back({tall, Cell{5, 5}, Cell{5, 90}, true});
  // Down across every band, and up across every band.
  queries.push_back({tall, Cell{5, 50}, Cell{1190, 50}, false});
  queries.push_back({tall, Cell{1190, 50}, Cell{5, 50}, false});
  for (const Query& q : queries) {
    const FieldParams fp = FieldParams::paper_table2();
    const CellPotential potential(q.goal, fp, true);
    const Heuristic heuristic = Heuristic::attractive_bound(fp.attractive_gain);
    const FieldArray d = distance_transform(q.occ);
    const OccupancyMap occ_map(q.occ.data(), q.occ.rows(), q.occ.cols());
    AStarParams quiet;
    quiet.compute_metrics = false;
    AStarPlanner plain(occ_map, FieldMap(d.data(), d.rows(), d.cols()), potential, quiet);
    const AStarResult want = plain.plan(q.start, q.goal, heuristic);
    FieldArray out = FieldArray::Zero(q.occ.rows(), q.occ.cols());
    BandedDistanceTransform bands(q.occ, out);
    AStarPlanner gated(occ_map, FieldMap(out.data(), out.rows(), out.cols()), potential, quiet);
    gated.set_row_gate(&bands);
    const AStarResult got = gated.plan(q.start, q.goal, heuristic);
    SCOPED_TRACE(testing::Message() << q.occ.rows() << " x " << q.occ.cols());
    ASSERT_EQ(got.status, PlanStatus::REACHED);
    expect_same_result(got, want);
    if (q.local) EXPECT_TRUE((out.bottomRows(100) == 0.0).all());  // never computed
    bands.complete(0);
    EXPECT_TRUE((out == d).all());
  }
}

// A goal that cannot be reached (walled off): the search ends with NO_PATH, and the
// transform is still complete.
TEST(Hybrid, OverlappedPathWithoutAPathCompletesTheTransform) {
  OccupancyArray occ = OccupancyArray::Zero(300, 300);
  occ.col(150).setOnes();
  set_num_threads(2);
  const HybridResult r = plan_hybrid(occ, Cell{10, 10}, Cell{10, 290});
  set_num_threads(0);
  EXPECT_EQ(r.status, PlanStatus::NO_PATH);
  EXPECT_TRUE((r.distance == distance_transform(occ)).all());
}

TEST(Hybrid, PotentialChoiceNames) {
  EXPECT_EQ(from_string<HybridPotential>("repulsive"), HybridPotential::REPULSIVE);
  EXPECT_THROW(from_string<HybridPotential>("attractive"), std::invalid_argument);
  const PaperMap m = paper_map(1);
  EXPECT_THROW(plan_hybrid(m.grid.occupancy(), {400, 0}, m.goal), std::out_of_range);
}

}  // namespace
}  // namespace hapf
