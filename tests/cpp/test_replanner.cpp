#include "hapf/replanner.hpp"

#include "hapf/distance_transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace hapf {
namespace {

// plan_astar from scratch on the map's current occupancy and potential.
AStarResult from_scratch(const DynamicMap& map, const Cell& start, const Cell& goal,
                         const FieldParams& fp, const AStarParams& ap, bool total) {
  const FieldArray u = potential_field(distance_transform(map.occupancy()), goal, fp, total);
  AStarParams p = ap;
  p.compute_metrics = false;
  return plan_astar(map.occupancy(), u, start, goal, p);
}

void expect_same_cost(const ReplanResult& got, const AStarResult& want, const char* what) {
  ASSERT_EQ(got.status, want.status) << what;
  if (want.status != PlanStatus::REACHED) return;
  EXPECT_NEAR(got.cost, want.cost, 1e-9 * want.cost) << what;
  EXPECT_EQ(got.path(0, 0), want.path(0, 0));
  EXPECT_EQ(got.path(got.path.rows() - 1, 1), want.path(want.path.rows() - 1, 1));
}

constexpr ReplanSearch kSearches[] = {ReplanSearch::LPA_STAR, ReplanSearch::DSTAR_LITE};

TEST(Replanner, RepairsSmallChangesAndStartsAfreshAfterLargeOnes) {
  for (const ReplanSearch search : kSearches) {
  SCOPED_TRACE(to_string(search));
  FieldParams fp = FieldParams::paper_table2();
  fp.influence_distance = 3.0;
  // 30 x 60 with a wall at column 20 open only at the bottom: the first search expands
  // most of the left part.
  OccupancyArray occ = OccupancyArray::Zero(30, 60);
  occ.block(0, 20, 27, 1).setOnes();
  DynamicMap map(occ, 3.0);
  Replanner planner(map, {5, 50}, fp, {}, HybridPotential::TOTAL, search);
  const ReplanResult first = planner.plan({5, 2});
  EXPECT_EQ(first.status, PlanStatus::REACHED);
  EXPECT_FALSE(first.repaired);
  EXPECT_GT(*first.expansions, 200);
  expect_same_cost(first, from_scratch(map, {5, 2}, {5, 50}, fp, {}, true), "first");
  // One cell on the route near the gap: a repair, touching at most (1 + 2 * (3 + 1))^2 cells.
  // (D* Lite also takes the start one step along its path; LPA* would re-root its search
  // there, which on this open map raises most of it: see the re-rooting test below.)
  CellList one(1, 2);
  one << 28, 24;
  map.set_occupied(one);
  const Cell next = search == ReplanSearch::DSTAR_LITE ? Cell{first.path(1, 0), first.path(1, 1)}
                                                       : Cell{5, 2};
  const ReplanResult second = planner.plan(next);
  EXPECT_TRUE(second.repaired);
  EXPECT_GT(second.updated_cells, 0);
  EXPECT_LE(second.updated_cells, 81);
  expect_same_cost(second, from_scratch(map, next, {5, 50}, fp, {}, true), "one cell");
  // The gap closed: no path. Then the wall gone: a repair finds the way again.
  CellList gap(3, 2);
  gap << 27, 20, 28, 20, 29, 20;
  map.set_occupied(gap);
  EXPECT_EQ(planner.plan({6, 2}).status, PlanStatus::NO_PATH);
  CellList wall(30, 2);
  for (Index r = 0; r < 30; ++r) wall.row(r) << r, 20;
  map.set_free(wall);
  const ReplanResult reopened = planner.plan({6, 3});
  expect_same_cost(reopened, from_scratch(map, {6, 3}, {5, 50}, fp, {}, true), "reopened");
  // On a new planner, whose one search expanded E cells and reached E plus its frontier:
  // a change whose box is the whole map holds them all, so it starts afresh.
  Replanner again(map, {5, 50}, fp, {}, HybridPotential::TOTAL, search);
  ASSERT_FALSE(again.plan({6, 3}).repaired);
  CellList corners(2, 2);
  corners << 0, 0, 29, 59;
  map.set_occupied(corners);
  const ReplanResult open = again.plan({6, 3});
  EXPECT_FALSE(open.repaired);
  EXPECT_EQ(open.updated_cells, 0);
  expect_same_cost(open, from_scratch(map, {6, 3}, {5, 50}, fp, {}, true), "open");
  // Blocked ends, and bad input.
  CellList at_start(1, 2);
  at_start << 6, 3;
  map.set_occupied(at_start);
  EXPECT_EQ(planner.plan({6, 3}).status, PlanStatus::START_BLOCKED);
  EXPECT_THROW(planner.plan({30, 0}), std::out_of_range);
  AStarParams weighted;
  weighted.heuristic_weight = 2.0;
  EXPECT_THROW(Replanner(map, {5, 50}, fp, weighted), std::invalid_argument);
  EXPECT_THROW(Replanner(map, {5, 60}, fp), std::out_of_range);
  if (search == ReplanSearch::LPA_STAR) {
    EXPECT_THROW(planner.cost_to_goal(), std::invalid_argument);
  } else {
    EXPECT_EQ(planner.cost_to_goal()(5, 50), 0.0);
  }
  }
}

TEST(Replanner, LpaStarReRootsItsSearchWhereTheStartMovesAlongItsPath) {
  // A corridor 3 cells wide: every cell's cheapest way from the start runs along it, so
  // after a move along the path nearly the whole search tree hangs below the new start.
  FieldParams fp = FieldParams::paper_table2();
  fp.influence_distance = 2.0;
  OccupancyArray occ = OccupancyArray::Ones(5, 80);
  occ.block(1, 0, 3, 80).setZero();
  DynamicMap map(occ, 2.0);
  const Cell goal{2, 78};
  Replanner planner(map, goal, fp);
  const ReplanResult first = planner.plan({2, 1});
  ASSERT_EQ(first.status, PlanStatus::REACHED);
  Index at = 0;
  for (int move = 0; move < 5; ++move) {
    at += 3;
    const Cell start{first.path(at, 0), first.path(at, 1)};
    const ReplanResult r = planner.plan(start);
    EXPECT_TRUE(r.repaired);
    EXPECT_LT(*r.expansions, *first.expansions / 4);
    expect_same_cost(r, from_scratch(map, start, goal, fp, {}, true), "moved");
  }
  // A block ahead, then a move: still the cheapest (repaired or not: the block raises the
  // cost of everything behind it, which here is most of the search).
  CellList block(2, 2);
  block << 1, 40, 2, 40;
  map.set_occupied(block);
  const Cell start{first.path(at + 2, 0), first.path(at + 2, 1)};
  const ReplanResult r = planner.plan(start);
  expect_same_cost(r, from_scratch(map, start, goal, fp, {}, true), "blocked ahead");
  // A start the search never reached (behind a fresh wall it cannot re-root at): afresh.
  CellList wall(3, 2);
  wall << 1, 60, 2, 60, 3, 60;
  map.set_occupied(wall);
  const ReplanResult cut = planner.plan({2, 70});
  EXPECT_EQ(cut.status, PlanStatus::REACHED);
  expect_same_cost(cut, from_scratch(map, {2, 70}, goal, fp, {}, true), "behind the wall");
}

TEST(Replanner, ANearTieWithTheStartsKeyLeavesNoStaleCost) {
  // Found by fuzz_replanner: after the second wall cell, a vertex on the start's old path
  // had a key equal to the start's in exact arithmetic and an ulp above it in doubles.
  FieldParams fp = FieldParams::paper_table2();
  fp.influence_distance = 4.0;
  AStarParams ap;
  ap.potential_weight = 0.7;
  for (const ReplanSearch search : kSearches) {
  SCOPED_TRACE(to_string(search));
  DynamicMap map(OccupancyArray::Zero(13, 4), 4.0);
  Replanner planner(map, {10, 3}, fp, ap, HybridPotential::REPULSIVE, search);
  CellList cell(1, 2);
  cell << 8, 2;
  map.set_occupied(cell);
  expect_same_cost(planner.plan({1, 3}), from_scratch(map, {1, 3}, {10, 3}, fp, ap, false), "one");
  cell << 9, 1;
  map.set_occupied(cell);
  expect_same_cost(planner.plan({1, 3}), from_scratch(map, {1, 3}, {10, 3}, fp, ap, false), "two");
  }
}

TEST(Replanner, ARepairDearerThanAFreshSearchIsDroppedForOne) {
  // A wall with a one-cell gap on the straight way: the first search goes through it and
  // expands few cells. Closing the gap changes few cells (a repair is tried), but raises
  // the cost of everything behind it: past the fresh search's expansions, the repair is
  // dropped for a fresh search.
  FieldParams fp = FieldParams::paper_table2();
  fp.influence_distance = 1.0;
  AStarParams ap;
  ap.potential_weight = 0.0;
  for (const ReplanSearch search : kSearches) {
  SCOPED_TRACE(to_string(search));
  OccupancyArray occ = OccupancyArray::Zero(40, 60);
  occ.block(0, 30, 36, 1).setOnes();
  occ(10, 30) = 0;
  DynamicMap map(occ, 1.0);
  Replanner planner(map, {10, 55}, fp, ap, HybridPotential::TOTAL, search);
  const ReplanResult first = planner.plan({10, 5});
  ASSERT_EQ(first.status, PlanStatus::REACHED);
  CellList gap(1, 2);
  gap << 10, 30;
  map.set_occupied(gap);
  const ReplanResult r = planner.plan({10, 5});
  EXPECT_FALSE(r.repaired);
  EXPECT_GT(r.updated_cells, 0);  // a repair was begun
  EXPECT_GT(*r.expansions, *first.expansions);
  expect_same_cost(r, from_scratch(map, {10, 5}, {10, 55}, fp, ap, true), "round the wall");
  }
}

TEST(Replanner, RandomEditsMatchAStarFromScratchForEveryModelAndConnectivity) {
  std::mt19937 rng(11);
  FieldParams fp = FieldParams::paper_table2();
  fp.influence_distance = 6.0;
  for (const ReplanSearch search : kSearches) {
  for (const CostModel model : {CostModel::ADDITIVE, CostModel::LENGTH_WEIGHTED, CostModel::TRAPEZOID}) {
    for (const int connectivity : {4, 8}) {
      for (const bool total : {true, false}) {
        OccupancyArray occ = OccupancyArray::Zero(24, 32);
        for (Index i = 0; i < occ.size(); ++i) occ.data()[i] = rng() % 7 == 0;
        const Cell goal{static_cast<Index>(rng() % 24), static_cast<Index>(rng() % 32)};
        occ(goal.row, goal.col) = 0;
        DynamicMap map(occ, 6.0);
        AStarParams ap;
        ap.cost_model = model;
        ap.connectivity = connectivity;
        ap.potential_weight = 0.5;
        Replanner planner(map, goal, fp, ap, total ? HybridPotential::TOTAL : HybridPotential::REPULSIVE,
                          search);
        Cell start{static_cast<Index>(rng() % 24), static_cast<Index>(rng() % 32)};
        int repaired = 0;
        for (int step = 0; step < 25; ++step) {
          // A 2 x 2 block set or cleared, never on the goal; the start drifts.
          CellList batch(4, 2);
          const Index r = rng() % 23;
          const Index c = rng() % 31;
          Index n = 0;
          for (Index i = 0; i < 4; ++i) {
            const Cell cell{r + i / 2, c + i % 2};
            if (cell == goal) continue;
            batch(n, 0) = cell.row;
            batch(n, 1) = cell.col;
            ++n;
          }
          map.set_cells(batch.topRows(n), rng() % 2 == 0);
          if (rng() % 3 == 0) start = {std::min<Index>(23, start.row + 1), start.col};
          const ReplanResult got = planner.plan(start);
          repaired += got.repaired;
          expect_same_cost(got, from_scratch(map, start, goal, fp, ap, total),
                           (std::string(to_string(search)) + "/" + to_string(model) + "/" +
                            std::to_string(connectivity)).c_str());
        }
        EXPECT_GT(repaired, 5);
      }
    }
  }
  }
}

}  // namespace
}  // namespace hapf
