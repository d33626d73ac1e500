#include "hapf/astar.hpp"
#include "hapf/parallel.hpp"

#include <gtest/gtest.h>

#include <string>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

namespace hapf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kSqrt2 = std::sqrt(2.0);

AStarParams params(CostModel model, double lambda = 1.0) {
  AStarParams p;
  p.cost_model = model;
  p.potential_weight = lambda;
  return p;
}

// An independent oracle: plain Dijkstra over the same moves and edge costs.
double dijkstra(const OccupancyArray& occ, const FieldArray& u, Cell s, Cell t, const AStarParams& p) {
  const Index rows = occ.rows(), cols = occ.cols();
  std::vector<double> dist(static_cast<size_t>(rows * cols), kInf);
  using Item = std::pair<double, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  dist[static_cast<size_t>(s.row * cols + s.col)] = 0;
  q.push({0, s.row * cols + s.col});
  while (!q.empty()) {
    auto [d, v] = q.top();
    q.pop();
    if (d > dist[static_cast<size_t>(v)]) continue;
    const Index r = v / cols, c = v % cols;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if ((dr == 0 && dc == 0) || (p.connectivity == 4 && dr != 0 && dc != 0)) continue;
        const Index nr = r + dr, nc = c + dc;
        if (nr < 0 || nr >= rows || nc < 0 || nc >= cols || occ(nr, nc)) continue;
        if (dr != 0 && dc != 0 && !p.corner_cutting && (occ(r + dr, c) || occ(r, c + dc))) continue;
        const double L = (dr != 0 && dc != 0) ? kSqrt2 : 1.0;
        const double lam = p.potential_weight;
        double w = 0;
        if (p.cost_model == CostModel::ADDITIVE) w = L + lam * u(nr, nc);
        if (p.cost_model == CostModel::LENGTH_WEIGHTED) w = L * (1 + lam * u(nr, nc));
        if (p.cost_model == CostModel::TRAPEZOID) w = L * (1 + lam * (u(r, c) + u(nr, nc)) / 2);
        const Index n = nr * cols + nc;
        if (d + w < dist[static_cast<size_t>(n)]) {
          dist[static_cast<size_t>(n)] = d + w;
          q.push({d + w, n});
        }
      }
    }
  }
  return dist[static_cast<size_t>(t.row * cols + t.col)];
}

TEST(AStar, DiagonalOnAnEmptyGrid) {
  const OccupancyArray occ = OccupancyArray::Zero(3, 3);
  const FieldArray u = FieldArray::Zero(3, 3);
  const AStarResult r = plan_astar(occ, u, {0, 0}, {2, 2}, params(CostModel::LENGTH_WEIGHTED, 0));
  ASSERT_EQ(r.status, PlanStatus::REACHED);
  EXPECT_DOUBLE_EQ(r.cost, 2 * kSqrt2);
  EXPECT_DOUBLE_EQ(r.length, 2 * kSqrt2);
  ASSERT_EQ(r.path.rows(), 3);
  EXPECT_EQ(r.path(1, 0), 1);
  EXPECT_EQ(r.path(1, 1), 1);
}

TEST(AStar, HandComputedCostModels) {
  // 2 x 2, all free, U = [[1, 2], [3, 4]], from (0, 0) to (1, 1), lambda 1.
  const OccupancyArray occ = OccupancyArray::Zero(2, 2);
  FieldArray u(2, 2);
  u << 1, 2, 3, 4;
  // additive: diagonal sqrt2 + 4 beats (1 + 2) + (1 + 4) = 8.
  EXPECT_DOUBLE_EQ(plan_astar(occ, u, {0, 0}, {1, 1}, params(CostModel::ADDITIVE)).cost, kSqrt2 + 4);
  // length_weighted: diagonal sqrt2 * 5 = 7.07 beats 1 * 3 + 1 * 5 = 8.
  EXPECT_DOUBLE_EQ(plan_astar(occ, u, {0, 0}, {1, 1}, params(CostModel::LENGTH_WEIGHTED)).cost,
                   kSqrt2 * 5);
  // trapezoid: diagonal sqrt2 * (1 + 5/2) = 4.95 beats (1 + 1.5) + (1 + 3) = 6.5.
  EXPECT_DOUBLE_EQ(plan_astar(occ, u, {0, 0}, {1, 1}, params(CostModel::TRAPEZOID)).cost,
                   kSqrt2 * 3.5);
  // A heavy band across the middle row: the path pays for one crossing, as Dijkstra does.
  FieldArray v(3, 3);
  v << 0, 0, 0, 100, 100, 0, 0, 0, 0;
  const OccupancyArray open = OccupancyArray::Zero(3, 3);
  const AStarResult r = plan_astar(open, v, {2, 0}, {0, 0}, params(CostModel::ADDITIVE));
  EXPECT_DOUBLE_EQ(r.cost, dijkstra(open, v, {2, 0}, {0, 0}, params(CostModel::ADDITIVE)));
  EXPECT_EQ(r.status, PlanStatus::REACHED);
}

TEST(AStar, CornerCuttingRule) {
  OccupancyArray occ = OccupancyArray::Zero(2, 2);
  occ(0, 1) = 1;
  occ(1, 0) = 1;
  const FieldArray u = FieldArray::Zero(2, 2);
  AStarParams p = params(CostModel::LENGTH_WEIGHTED, 0);
  EXPECT_EQ(plan_astar(occ, u, {0, 0}, {1, 1}, p).status, PlanStatus::NO_PATH);
  p.corner_cutting = true;
  const AStarResult cut = plan_astar(occ, u, {0, 0}, {1, 1}, p);
  EXPECT_EQ(cut.status, PlanStatus::REACHED);
  EXPECT_DOUBLE_EQ(cut.cost, kSqrt2);
  // One blocked neighbour is enough to forbid the diagonal without corner cutting.
  OccupancyArray one = OccupancyArray::Zero(2, 2);
  one(0, 1) = 1;
  EXPECT_DOUBLE_EQ(plan_astar(one, u, {0, 0}, {1, 1}, params(CostModel::LENGTH_WEIGHTED, 0)).cost, 2.0);
}

TEST(AStar, FourConnectivityIsManhattan) {
  AStarParams p = params(CostModel::LENGTH_WEIGHTED, 0);
  p.connectivity = 4;
  const AStarResult r = plan_astar(OccupancyArray::Zero(5, 7), FieldArray::Zero(5, 7), {0, 0}, {4, 6}, p);
  EXPECT_DOUBLE_EQ(r.cost, 10.0);
  EXPECT_EQ(r.path.rows(), 11);
}

TEST(AStar, StatusesAndStartEqualsGoal) {
  OccupancyArray occ = OccupancyArray::Zero(3, 3);
  occ(1, 0) = occ(1, 1) = occ(1, 2) = 1;
  occ(0, 0) = 1;
  const FieldArray u = FieldArray::Zero(3, 3);
  EXPECT_EQ(plan_astar(occ, u, {0, 0}, {2, 2}).status, PlanStatus::START_BLOCKED);
  EXPECT_EQ(plan_astar(occ, u, {2, 2}, {1, 1}).status, PlanStatus::GOAL_BLOCKED);
  const AStarResult none = plan_astar(occ, u, {0, 2}, {2, 2});
  EXPECT_EQ(none.status, PlanStatus::NO_PATH);
  EXPECT_EQ(none.cost, kInf);
  EXPECT_EQ(none.path.rows(), 0);
  const AStarResult same = plan_astar(occ, u, {2, 1}, {2, 1});
  EXPECT_EQ(same.status, PlanStatus::REACHED);
  EXPECT_EQ(same.cost, 0.0);
  EXPECT_EQ(same.path.rows(), 1);
  EXPECT_THROW(plan_astar(occ, u, {3, 0}, {0, 0}), std::out_of_range);
  EXPECT_THROW(plan_astar(occ, u, {0, 0}, {0, -1}), std::out_of_range);
}

TEST(AStar, APlannerOnTheBuffersOfADestroyedOneFindsTheSameAsOnFreshOnes) {
  // Two maps of one size: planners on the second, one built while a planner of the first
  // still holds its buffers (fresh ones) and one after it is destroyed (its buffers).
  std::mt19937 rng(21);
  OccupancyArray first = OccupancyArray::Zero(30, 41);
  OccupancyArray second = OccupancyArray::Zero(30, 41);
  for (Index i = 0; i < first.size(); ++i) {
    first.data()[i] = rng() % 5 == 0;
    second.data()[i] = rng() % 4 == 0;
  }
  first(0, 0) = second(0, 0) = first(29, 40) = second(29, 40) = 0;
  const FieldArray u = FieldArray::Constant(30, 41, 0.25);
  AStarResult fresh;
  {
    AStarPlanner a(first, u);
    a.plan({0, 0}, {29, 40});
    AStarPlanner b(second, u);  // a still holds its buffers: b allocates
    fresh = b.plan({0, 0}, {29, 40});
  }
  for (int round = 0; round < 3; ++round) {
    { AStarPlanner a(first, u); a.plan({0, 0}, {29, 40}); a.plan({29, 40}, {0, 0}); }
    AStarPlanner b(second, u);  // a's buffers, stamps and all
    const AStarResult again = b.plan({0, 0}, {29, 40});
    EXPECT_EQ(again.status, fresh.status);
    EXPECT_EQ(again.cost, fresh.cost);
    EXPECT_EQ(again.expansions, fresh.expansions);
    EXPECT_EQ(again.path, fresh.path);
  }
}

TEST(AStar, ThePotentialIsCheckedWhereTheSearchReadsIt) {
  // A corridor along row 0 of a 3 x 40 map, walled off from rows 1-2: a NaN in the closed
  // part is never read and changes nothing; one on the corridor names its cell.
  OccupancyArray occ = OccupancyArray::Zero(3, 40);
  occ.row(1).setOnes();
  FieldArray u = FieldArray::Constant(3, 40, 0.5);
  const AStarResult clean = plan_astar(occ, u, {0, 0}, {0, 39});
  u(2, 20) = std::nan("");
  const AStarResult same = plan_astar(occ, u, {0, 0}, {0, 39});
  EXPECT_EQ(same.status, PlanStatus::REACHED);
  EXPECT_EQ(same.cost, clean.cost);
  u(0, 20) = -2.0;
  try {
    plan_astar(occ, u, {0, 0}, {0, 39});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("got -2 at (0, 20)"), std::string::npos) << e.what();
  }
  u(0, 20) = 0.5;
  u(0, 0) = kInf;  // the start's own value, read by the trapezoid model
  EXPECT_THROW(plan_astar(occ, u, {0, 0}, {0, 39}), std::invalid_argument);
}

TEST(AStar, PotentialAndParametersAreValidated) {
  const OccupancyArray occ = OccupancyArray::Zero(2, 2);
  FieldArray u = FieldArray::Zero(2, 2);
  u(1, 1) = -1;
  EXPECT_THROW(plan_astar(occ, u, {0, 0}, {0, 1}), std::invalid_argument);
  u(1, 1) = std::nan("");
  EXPECT_THROW(plan_astar(occ, u, {0, 0}, {0, 1}), std::invalid_argument);
  OccupancyArray blocked = occ;
  blocked(1, 1) = 1;
  u(1, 1) = kInf;  // an obstacle may carry any value: it is never entered
  EXPECT_NO_THROW(plan_astar(blocked, u, {0, 0}, {0, 1}));
  EXPECT_THROW(plan_astar(occ, FieldArray::Zero(2, 3), {0, 0}, {0, 1}), std::invalid_argument);
  AStarParams p;
  p.connectivity = 6;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.potential_weight = -1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.heuristic_weight = 0.5;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  EXPECT_EQ(from_string<CostModel>("trapezoid"), CostModel::TRAPEZOID);
  EXPECT_THROW(from_string<CostModel>("euclid"), std::invalid_argument);
}

TEST(AStar, RandomMapsMatchDijkstraAndPlannerReuse) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 120; ++trial) {
    const Index rows = 1 + static_cast<Index>(unit(rng) * 20);
    const Index cols = 1 + static_cast<Index>(unit(rng) * 20);
    OccupancyArray occ(rows, cols);
    FieldArray u(rows, cols);
    const double density = unit(rng) * 0.35;
    for (Index i = 0; i < occ.size(); ++i) {
      occ.data()[i] = unit(rng) < density;
      u.data()[i] = trial % 4 == 0 ? 0.0 : unit(rng) * 5;
    }
    AStarParams p = params(static_cast<CostModel>(trial % 3), unit(rng) * 3);
    p.connectivity = trial % 5 == 0 ? 4 : 8;
    p.corner_cutting = trial % 7 == 0;
    p.record_expanded = true;
    AStarPlanner planner(occ, u, p);
    for (int q = 0; q < 5; ++q) {
      const Cell s{static_cast<Index>(unit(rng) * rows), static_cast<Index>(unit(rng) * cols)};
      const Cell t{static_cast<Index>(unit(rng) * rows), static_cast<Index>(unit(rng) * cols)};
      if (occ(s.row, s.col) || occ(t.row, t.col)) continue;
      const AStarResult r = planner.plan(s, t);
      const double want = dijkstra(occ, u, s, t, p);
      SCOPED_TRACE(testing::Message() << "trial " << trial << " query " << q);
      if (std::isinf(want)) {
        EXPECT_EQ(r.status, PlanStatus::NO_PATH);
      } else {
        ASSERT_EQ(r.status, PlanStatus::REACHED);
        EXPECT_NEAR(r.cost, want, 1e-9 * std::max(1.0, want));
      }
      EXPECT_EQ(r.expanded.cast<Index>().sum(), r.expansions);
      EXPECT_LE(r.expansions, occ.size() - occ.cast<Index>().sum());
      // A fresh planner gives the same answer as the reused one.
      const AStarResult fresh = plan_astar(occ, u, s, t, p);
      EXPECT_EQ(fresh.cost, r.cost);
      EXPECT_EQ(fresh.path, r.path);
    }
  }
}

// A map whose g and stamp arrays are 2 MiB or more, so they come from mappings of their
// own (memory.hpp), and queries from border rows to border rows, where the search's
// prefetches two rows off stop: costs equal Dijkstra's, on a fresh state and on the
// spare a destroyed planner left.
TEST(AStar, LargeMapsOnMappedStateMatchDijkstra) {
  const Index rows = 640;
  const Index cols = 1024;  // 655 360 cells: g 5.2 MB, stamp 2.6 MB, moves 0.66 MB
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  OccupancyArray occ(rows, cols);
  FieldArray u(rows, cols);
  for (Index i = 0; i < occ.size(); ++i) {
    occ.data()[i] = unit(rng) < 0.2;
    u.data()[i] = unit(rng) * 2;
  }
  const std::vector<std::pair<Cell, Cell>> queries = {
      {{0, 0}, {rows - 1, cols - 1}}, {{rows - 1, 3}, {0, cols - 5}}, {{1, 500}, {rows - 2, 20}}};
  // The ends and their neighbours free, so that no end is walled in.
  for (const auto& [s, t] : queries) {
    for (const Cell& e : {s, t}) {
      for (Index r = std::max<Index>(0, e.row - 1); r <= std::min(rows - 1, e.row + 1); ++r) {
        for (Index c = std::max<Index>(0, e.col - 1); c <= std::min(cols - 1, e.col + 1); ++c) occ(r, c) = 0;
      }
    }
  }
  const AStarParams p = params(CostModel::LENGTH_WEIGHTED, 0.7);
  std::vector<double> first;
  {
    AStarPlanner planner(occ, u, p);
    for (const auto& [s, t] : queries) {
      const AStarResult r = planner.plan(s, t);
      ASSERT_EQ(r.status, PlanStatus::REACHED);
      const double want = dijkstra(occ, u, s, t, p);
      EXPECT_NEAR(r.cost, want, 1e-9 * want);
      first.push_back(r.cost);
    }
  }
  AStarPlanner again(occ, u, p);  // the destroyed planner's state, stamps and all
  for (size_t i = 0; i < queries.size(); ++i) {
    EXPECT_EQ(again.plan(queries[i].first, queries[i].second).cost, first[i]);
  }
}

// Metrics on first read give plan_astar's own result and metrics, from the map as it was
// at the call; with the pool free (two threads) and with one thread.
TEST(AStar, MetricsOnReadEqualPlanAStarsAndReadTheMapAsItWas) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  for (const int threads : {2, 1}) {
    set_num_threads(threads);
    for (int trial = 0; trial < 40; ++trial) {
      const Index rows = 2 + static_cast<Index>(unit(rng) * 30);
      const Index cols = 2 + static_cast<Index>(unit(rng) * 90);  // across the 64-cell words
      OccupancyArray occ(rows, cols);
      FieldArray u(rows, cols);
      for (Index i = 0; i < occ.size(); ++i) {
        occ.data()[i] = unit(rng) < 0.25 ? static_cast<std::uint8_t>(1 + trial % 3) : 0;
        u.data()[i] = unit(rng) * 2;
      }
      const Cell s{0, 0};
      const Cell t{rows - 1, cols - 1};
      occ(s.row, s.col) = 0;
      occ(t.row, t.col) = 0;
      AStarParams p = params(static_cast<CostModel>(trial % 3), 0.5);
      const AStarResult want = plan_astar(occ, u, s, t, p);
      AStarResult got = plan_astar_metrics_on_read(occ, u, s, t, p);
      SCOPED_TRACE(testing::Message() << "threads " << threads << " trial " << trial);
      ASSERT_EQ(got.status, want.status);
      EXPECT_EQ(got.cost, want.cost);
      EXPECT_EQ(got.path, want.path);
      EXPECT_EQ(got.expansions, want.expansions);
      EXPECT_EQ(got.deferred_metrics != nullptr, want.status == PlanStatus::REACHED);
      occ.setOnes();  // later changes do not reach the metrics
      u.setZero();
      const PathMetrics& m = got.path_metrics();
      EXPECT_EQ(m.length, want.metrics.length);
      EXPECT_EQ(m.min_clearance, want.metrics.min_clearance);
      EXPECT_EQ(m.mean_clearance, want.metrics.mean_clearance);
      EXPECT_EQ(m.smoothness, want.metrics.smoothness);
      EXPECT_EQ(m.potential_cost, want.metrics.potential_cost);
      EXPECT_EQ(m.collision_free, want.metrics.collision_free);
    }
  }
  // A map of 1 Mi cells or more, where the map is packed beside the search.
  for (const int threads : {2, 1}) {
    set_num_threads(threads);
    OccupancyArray occ = OccupancyArray::Zero(1024, 1030);
    occ.block(100, 0, 4, 900).setOnes();
    occ.block(500, 130, 4, 900).setOnes();
    const FieldArray u = FieldArray::Constant(1024, 1030, 0.25);
    const AStarResult want = plan_astar(occ, u, {5, 5}, {1000, 1000});
    const AStarResult got = plan_astar_metrics_on_read(occ, u, {5, 5}, {1000, 1000});
    occ.setZero();
    ASSERT_EQ(got.status, PlanStatus::REACHED);
    EXPECT_EQ(got.path, want.path);
    EXPECT_EQ(got.path_metrics().min_clearance, want.metrics.min_clearance);
    EXPECT_EQ(got.path_metrics().mean_clearance, want.metrics.mean_clearance);
    EXPECT_EQ(got.path_metrics().potential_cost, want.metrics.potential_cost);
    EXPECT_GT(want.metrics.min_clearance, 0.0);
  }
  set_num_threads(0);
  OccupancyArray occ = OccupancyArray::Zero(4, 5);
  const FieldArray u = FieldArray::Zero(4, 5);
  AStarParams p;
  p.compute_metrics = false;
  EXPECT_EQ(plan_astar_metrics_on_read(occ, u, {0, 0}, {3, 4}, p).deferred_metrics, nullptr);
  occ.col(2).setOnes();
  EXPECT_EQ(plan_astar_metrics_on_read(occ, u, {0, 0}, {3, 4}).status, PlanStatus::NO_PATH);
  EXPECT_THROW(plan_astar_metrics_on_read(occ, u, {0, 0}, {4, 4}), std::out_of_range);
  EXPECT_THROW(plan_astar_metrics_on_read(occ, FieldArray::Zero(4, 4), {0, 0}, {3, 4}),
               std::invalid_argument);
}

TEST(AStar, WeightedHeuristicIsBounded) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  OccupancyArray occ(40, 40);
  for (Index i = 0; i < occ.size(); ++i) occ.data()[i] = unit(rng) < 0.25;
  occ(0, 0) = occ(39, 39) = 0;
  const FieldArray u = FieldArray::Zero(40, 40);
  AStarParams p = params(CostModel::LENGTH_WEIGHTED, 0);
  const AStarResult optimal = plan_astar(occ, u, {0, 0}, {39, 39}, p);
  ASSERT_EQ(optimal.status, PlanStatus::REACHED);  // the seeded map has a path
  p.heuristic_weight = 2.0;
  const AStarResult weighted = plan_astar(occ, u, {0, 0}, {39, 39}, p);
  ASSERT_EQ(weighted.status, PlanStatus::REACHED);
  EXPECT_GE(weighted.cost, optimal.cost - 1e-12);
  EXPECT_LE(weighted.cost, 2.0 * optimal.cost + 1e-12);
}

// Weight 1 searches with the radix heap, any other weight with the 4-ary heap
// (open_list.hpp). At 1 + 1e-12 both must find the optimum; the order of near-ties can
// differ, so the paths may be other optimal ones.
TEST(AStar, RadixAndFourAryOpenListsFindTheSameOptimum) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 40; ++trial) {
    OccupancyArray occ(48, 64);
    for (Index i = 0; i < occ.size(); ++i) occ.data()[i] = unit(rng) < 0.2;
    occ(0, 0) = occ(47, 63) = 0;
    FieldArray u(48, 64);
    for (Index i = 0; i < u.size(); ++i) u.data()[i] = trial % 2 ? 0.0 : 5.0 * unit(rng);
    for (CostModel model : {CostModel::ADDITIVE, CostModel::LENGTH_WEIGHTED, CostModel::TRAPEZOID}) {
      AStarParams p = params(model, 1.0);
      const AStarResult radix = plan_astar(occ, u, {0, 0}, {47, 63}, p);
      p.heuristic_weight = 1.0 + 1e-12;
      const AStarResult heap = plan_astar(occ, u, {0, 0}, {47, 63}, p);
      ASSERT_EQ(radix.status, heap.status) << trial;
      if (radix.status == PlanStatus::REACHED) {
        EXPECT_NEAR(radix.cost, heap.cost, 1e-9 * radix.cost) << trial << " " << to_string(model);
      }
    }
  }
}

TEST(AStar, BoundedWork) {
  const OccupancyArray occ = OccupancyArray::Zero(50, 50);
  FieldArray u = FieldArray::Constant(50, 50, 3.0);
  AStarParams p;
  p.max_expansions = 5;
  const AStarResult capped = plan_astar(occ, u, {0, 0}, {49, 49}, p);
  EXPECT_EQ(capped.status, PlanStatus::EXPANSION_LIMIT);
  EXPECT_EQ(capped.expansions, 5);
  p = {};
  p.time_limit = 1e-9;
  EXPECT_EQ(plan_astar(occ, u, {0, 0}, {49, 49}, p).status, PlanStatus::TIME_LIMIT);
  p = {};
  p.max_expansions = -1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace hapf
