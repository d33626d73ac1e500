#include "hapf/heuristics.hpp"

#include "hapf/astar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace hapf {
namespace {

TEST(Heuristics, GridDistanceIsOctileOrManhattan) {
  const Cell goal{10, 20};
  const BoundHeuristic octile(Heuristic::grid_distance(), goal, 8, CostModel::LENGTH_WEIGHTED, 1.0, 1.0);
  const BoundHeuristic manhattan(Heuristic::grid_distance(), goal, 4, CostModel::ADDITIVE, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(octile(13, 27), 4.0 + 3.0 * kSqrt2);
  EXPECT_DOUBLE_EQ(manhattan(13, 27), 10.0);
  EXPECT_EQ(octile(10, 20), 0.0);
  const BoundHeuristic weighted(Heuristic::grid_distance(), goal, 4, CostModel::ADDITIVE, 1.0, 2.5);
  EXPECT_DOUBLE_EQ(weighted(13, 27), 25.0);
  EXPECT_TRUE(octile.consistent());
  EXPECT_FALSE(weighted.consistent());
}

// Consistency, h(a) <= cost(a -> b) + h(b), on the cheapest edge a potential >= xi D^2 / 2
// allows: the potential exactly at its bound.
TEST(Heuristics, AttractiveBoundIsConsistentOnTheTightestPotential) {
  std::mt19937 rng(3);
  const Cell goal{40, 50};
  for (CostModel model : {CostModel::ADDITIVE, CostModel::LENGTH_WEIGHTED, CostModel::TRAPEZOID}) {
    for (double xi : {0.0025, 0.1, 2.0}) {
      const double lambda = 0.5 + static_cast<double>(rng() % 4);
      const BoundHeuristic h(Heuristic::attractive_bound(xi), goal, 8, model, lambda, 1.0);
      const auto u = [&](Index r, Index c) {
        const double dr = static_cast<double>(r - goal.row), dc = static_cast<double>(c - goal.col);
        return 0.5 * xi * (dr * dr + dc * dc);
      };
      for (int trial = 0; trial < 4000; ++trial) {
        const Index r = static_cast<Index>(rng() % 100), c = static_cast<Index>(rng() % 120);
        const int k = static_cast<int>(rng() % 8);
        const Index nr = r + kMoves[k].dr, nc = c + kMoves[k].dc;
        const double step = with_cost_model(model, [&](auto tag) {
          return edge_cost<decltype(tag)::value>(kMoves[k].length, lambda, u(r, c), u(nr, nc));
        });
        EXPECT_LE(h(r, c), step + h(nr, nc) + 1e-9 * (1.0 + h(r, c)))
            << to_string(model) << " xi " << xi << " at (" << r << ", " << c << ") move " << k;
      }
      EXPECT_EQ(h(goal.row, goal.col), 0.0);
    }
  }
}

TEST(Heuristics, TheAttractiveGainIsChecked) {
  EXPECT_EQ(Heuristic::attractive_bound(0.0).attractive_gain(), 0.0);
  EXPECT_EQ(Heuristic::grid_distance().attractive_gain(), 0.0);
  EXPECT_THROW(Heuristic::attractive_bound(-1.0), std::invalid_argument);
  EXPECT_THROW(Heuristic::attractive_bound(std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  EXPECT_THROW(Heuristic::attractive_bound(std::numeric_limits<double>::infinity()),
               std::invalid_argument);
}

// The pairwise bound against the cheapest paths themselves (plan_astar from one cell to the
// other) on the tightest potential, xi D^2 / 2 about the goal, with a few obstacles.
TEST(Heuristics, PairwiseBoundIsALowerBoundAndAMetric) {
  std::mt19937 rng(5);
  const Index rows = 40, cols = 48;
  const Cell goal{18, 25};
  OccupancyArray occ = OccupancyArray::Zero(rows, cols);
  for (Index r = 5; r < 30; ++r) occ(r, 12) = 1;  // a wall, so that some paths bend
  for (CostModel model : {CostModel::ADDITIVE, CostModel::LENGTH_WEIGHTED, CostModel::TRAPEZOID}) {
    for (int connectivity : {4, 8}) {
      const double xi = 0.05, lambda = 1.5;
      FieldArray u(rows, cols);
      for (Index r = 0; r < rows; ++r) {
        for (Index c = 0; c < cols; ++c) {
          const double dr = static_cast<double>(r - goal.row), dc = static_cast<double>(c - goal.col);
          u(r, c) = 0.5 * xi * (dr * dr + dc * dc);
        }
      }
      AStarParams ap;
      ap.cost_model = model;
      ap.connectivity = connectivity;
      ap.potential_weight = lambda;
      ap.compute_metrics = false;
      const PairwiseBound bound(Heuristic::attractive_bound(xi), goal, connectivity, model, lambda);
      const BoundHeuristic toward(Heuristic::attractive_bound(xi), goal, connectivity, model, lambda, 1.0);
      const auto random_free = [&] {
        for (;;) {
          const Cell c{static_cast<Index>(rng() % rows), static_cast<Index>(rng() % cols)};
          if (!occ(c.row, c.col)) return c;
        }
      };
      double strictly_above = 0;
      for (int trial = 0; trial < 60; ++trial) {
        const Cell a = random_free(), b = random_free(), m = random_free();
        const auto pa = bound.point(a.row, a.col), pb = bound.point(b.row, b.col),
                   pm = bound.point(m.row, m.col);
        const double ab = bound(pa, pb);
        EXPECT_DOUBLE_EQ(ab, bound(pb, pa));
        EXPECT_LE(ab, bound(pa, pm) + bound(pm, pb) + 1e-9 * ab);  // the triangle inequality
        for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
          const AStarResult r = plan_astar(occ, u, from, to, ap);
          ASSERT_EQ(r.status, PlanStatus::REACHED);
          EXPECT_LE(ab, r.cost * (1 + 1e-12)) << to_string(model) << " " << connectivity;
        }
        // Never weaker than the difference of the forward bounds to the goal.
        EXPECT_GE(ab * (1 + 1e-12), std::fabs(toward(a.row, a.col) - toward(b.row, b.col)));
        if (ab > std::fabs(toward(a.row, a.col) - toward(b.row, b.col)) + 1.0) ++strictly_above;
      }
      EXPECT_GT(strictly_above, 10);  // across rays it charges for the angle
      // The bound to the goal itself is the forward attractive bound.
      EXPECT_DOUBLE_EQ(bound(bound.point(3, 40), bound.point(goal.row, goal.col)), toward(3, 40));
    }
  }
}

}  // namespace
}  // namespace hapf
