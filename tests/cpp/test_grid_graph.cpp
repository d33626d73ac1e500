#include "hapf/grid_graph.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <tuple>
#include <vector>

namespace hapf {
namespace {

using Edge = std::tuple<Index, Index, int>;  // from, to, move

// Brute force: every pair of cells one king's step apart, by the rules written out.
std::set<Edge> brute_edges(const OccupancyArray& occ, int connectivity, bool corner_cutting) {
  std::set<Edge> edges;
  const Index rows = occ.rows(), cols = occ.cols();
  for (Index r = 0; r < rows; ++r) {
    for (Index c = 0; c < cols; ++c) {
      if (occ(r, c)) continue;
      for (int k = 0; k < 8; ++k) {
        const Move m = kMoves[k];
        if (connectivity == 4 && m.dr != 0 && m.dc != 0) continue;
        const Index nr = r + m.dr, nc = c + m.dc;
        if (nr < 0 || nc < 0 || nr >= rows || nc >= cols || occ(nr, nc)) continue;
        if (m.dr != 0 && m.dc != 0 && !corner_cutting && (occ(nr, c) || occ(r, nc))) continue;
        edges.insert({r * cols + c, nr * cols + nc, k});
      }
    }
  }
  return edges;
}

TEST(GridGraph, MovesAreStraightFirstAndComeInOppositePairs) {
  for (int k = 0; k < 8; ++k) {
    const Move m = kMoves[k];
    EXPECT_EQ(is_diagonal(k), m.dr != 0 && m.dc != 0);
    EXPECT_DOUBLE_EQ(m.length, std::hypot(m.dr, m.dc));
    const Move o = kMoves[GridGraph::opposite(k)];
    EXPECT_EQ(o.dr, -m.dr);
    EXPECT_EQ(o.dc, -m.dc);
  }
}

TEST(GridGraph, SuccessorsAndPredecessorsMatchBruteForceOnRandomMaps) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    const Index rows = 1 + static_cast<Index>(rng() % 9), cols = 1 + static_cast<Index>(rng() % 9);
    OccupancyArray occ(rows, cols);
    for (Index i = 0; i < occ.size(); ++i) occ.data()[i] = rng() % 3 == 0;
    for (int connectivity : {4, 8}) {
      for (bool corner_cutting : {false, true}) {
        const GridGraph g(OccupancyMap(occ.data(), rows, cols), connectivity, corner_cutting);
        std::set<Edge> out, in;
        for (Index r = 0; r < rows; ++r) {
          for (Index c = 0; c < cols; ++c) {
            const Index id = g.id({r, c});
            if (!g.is_free(id)) continue;
            int last_move = -1;  // the moves come in kMoves order, inner cells and border ones alike
            g.for_each_successor(id, r, c, [&](int k, Index next, Index nr, Index nc) {
              EXPECT_EQ(next, nr * cols + nc);
              EXPECT_GT(k, last_move);
              last_move = k;
              out.insert({id, next, k});
            });
            g.for_each_predecessor(id, r, c, [&](int k, Index prev, Index pr, Index pc) {
              EXPECT_EQ(prev, pr * cols + pc);
              EXPECT_EQ(pr + kMoves[k].dr, r);  // move k leads from prev into id
              EXPECT_EQ(pc + kMoves[k].dc, c);
              in.insert({prev, id, k});
            });
          }
        }
        const std::set<Edge> want = brute_edges(occ, connectivity, corner_cutting);
        EXPECT_EQ(out, want) << trial;
        EXPECT_EQ(in, want) << trial;
      }
    }
  }
}

TEST(GridGraph, CornerRuleOnAHandMadeMap) {
  // . #
  // . .
  OccupancyArray occ(2, 2);
  occ << 0, 1, 0, 0;
  const GridGraph strict(OccupancyMap(occ.data(), 2, 2), 8, false);
  const GridGraph cutting(OccupancyMap(occ.data(), 2, 2), 8, true);
  std::vector<Index> a, b;
  // From (0, 0): straight to (1, 0); the diagonal to (1, 1) passes (0, 1), an obstacle.
  strict.for_each_successor(0, 0, 0, [&](int, Index n, Index, Index) { a.push_back(n); });
  cutting.for_each_successor(0, 0, 0, [&](int, Index n, Index, Index) { b.push_back(n); });
  EXPECT_EQ(a, (std::vector<Index>{2}));
  EXPECT_EQ(b, (std::vector<Index>{2, 3}));
}

TEST(GridGraph, EdgeCostsOfTheThreeModels) {
  EXPECT_DOUBLE_EQ(edge_cost<CostModel::ADDITIVE>(kSqrt2, 2.0, 5.0, 3.0), kSqrt2 + 6.0);
  EXPECT_DOUBLE_EQ(edge_cost<CostModel::LENGTH_WEIGHTED>(kSqrt2, 2.0, 5.0, 3.0), kSqrt2 * 7.0);
  EXPECT_DOUBLE_EQ(edge_cost<CostModel::TRAPEZOID>(kSqrt2, 2.0, 5.0, 3.0), kSqrt2 * 9.0);
  // With lambda = 0 every model costs the length.
  for (double l : {1.0, kSqrt2}) {
    EXPECT_EQ(edge_cost<CostModel::ADDITIVE>(l, 0.0, 9.0, 4.0), l);
    EXPECT_EQ(edge_cost<CostModel::LENGTH_WEIGHTED>(l, 0.0, 9.0, 4.0), l);
    EXPECT_EQ(edge_cost<CostModel::TRAPEZOID>(l, 0.0, 9.0, 4.0), l);
  }
  for (CostModel m : {CostModel::ADDITIVE, CostModel::LENGTH_WEIGHTED, CostModel::TRAPEZOID}) {
    EXPECT_EQ(with_cost_model(m, [](auto tag) { return decltype(tag)::value; }), m);
  }
}

}  // namespace
}  // namespace hapf
