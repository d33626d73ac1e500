#include "hapf/heuristics.hpp"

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

}  // namespace
}  // namespace hapf
