#include "hapf/navfn.hpp"

#include "hapf/budget.hpp"
#include "hapf/checked_potential.hpp"
#include "hapf/compiler_hints.hpp"
#include "hapf/distance_transform.hpp"
#include "hapf/field_pool.hpp"
#include "hapf/memory.hpp"
#include "hapf/open_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace hapf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The bits of a g >= 0, as open_entry keeps f: equal bits are an equal value.
std::uint64_t key_bits(double g) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &g, sizeof g);
  return bits;
}

// Step 1: Dijkstra from the goal over predecessors, on `open`. Returns the status of the field:
// REACHED when it is complete, or the budget's status.
template <CostModel Model, typename OpenList>
PlanStatus dijkstra(const GridGraph& graph, const double* pot, double lambda, Index goal_id,
                    const Budget& budget, double* g, std::int64_t& expansions, OpenList& open) {
  open.reserve(1024);
  g[goal_id] = 0.0;
  open.push(open_entry(0.0, 0.0, static_cast<std::uint32_t>(goal_id)));
  const Index cols = graph.cols();
  while (!open.empty()) {
    // Step 1a: pop the cell of least g; skip a superseded entry.
    // Why no closed set: an entry's f is the g its push set, and a cell is pushed again
    // only with a strictly lower g, so the one entry whose f is g[v] is the live one and
    // pops first; every other entry of v has a higher f and pops after it, superseded.
    // A settled cell is never relaxed again either: its g is at most the popped one, and
    // an edge costs at least 0. So the order, the expansions and g are those of a search
    // with a closed set, without its byte a cell to clear and read.
    const OpenEntry entry = open.pop();
    const Index v = entry.cell();
    if (entry.f != key_bits(g[v])) continue;
    if (const auto spent = budget.exhausted(expansions)) return *spent;
    ++expansions;
    // Step 1b: relax every predecessor u of v: g(u) = min(g(u), g(v) + c(u -> v)).
    // A 32-bit division: the cell index fits (checked by plan_navfn).
    const Index r = static_cast<std::uint32_t>(v) / static_cast<std::uint32_t>(cols);
    const Index c = v - r * cols;
    const double g_v = g[v];
    const double u_v = pot[v];
    graph.for_each_predecessor(v, r, c, [&](int k, Index u, Index, Index) HAPF_ALWAYS_INLINE {
      const double through = g_v + edge_cost<Model>(kMoves[k].length, lambda, pot[u], u_v);
      if (through < g[u]) {
        g[u] = through;
        open.push(open_entry(through, through, static_cast<std::uint32_t>(u)));
      }
    });
  }
  return PlanStatus::REACHED;
}

// The most buckets of a UnitBucketRing (1.5 MiB of empty vectors); a larger edge cost
// takes the radix heap.
constexpr double kMaxRingBuckets = 65536.0;

// Step 1 with the open list that suits the field: Dijkstra's popped keys never decrease,
// and every edge costs at least its length (>= 1) and at most the cost of a diagonal step
// between two cells of the largest potential, so a ring of unit buckets holds the open
// cells whenever it has more buckets than that cost plus one (open_list.hpp).
template <CostModel Model>
PlanStatus cost_to_goal(const GridGraph& graph, const CheckedPotential& checked, double lambda,
                        Index goal_id, const Budget& budget, double* g, std::int64_t& expansions) {
  const double* pot = checked.view().data();
  const double u_max = checked.free_bound();
  const double max_edge = edge_cost<Model>(kSqrt2, lambda, u_max, u_max);
  if (max_edge + 2.0 <= kMaxRingBuckets) {
    std::size_t buckets = 2;
    while (static_cast<double>(buckets) < max_edge + 2.0) buckets *= 2;
    UnitBucketRing open(buckets);
    return dijkstra<Model>(graph, pot, lambda, goal_id, budget, g, expansions, open);
  }
  RadixHeap open;
  return dijkstra<Model>(graph, pot, lambda, goal_id, budget, g, expansions, open);
}

// The lowest neighbour by step cost plus field (NEIGHBOUR) or by field alone (NavFn's
// fallback); -1 when no neighbour has a finite field.
template <typename Score>
Index best_neighbour(const GridGraph& graph, Index id, Score score) {
  Index best = -1;
  double best_value = kInf;
  graph.for_each_successor(id, id / graph.cols(), id % graph.cols(), [&](int k, Index next, Index, Index) {
    const double value = score(k, next);
    if (value < best_value) {  // strict: ties go to the first move
      best_value = value;
      best = next;
    }
  });
  return best;
}

// g at a real position by bilinear interpolation, or NaN when a cell of the four is not finite.
double interpolate(const FieldArray& g, double r, double c) {
  const Index r0 = static_cast<Index>(std::floor(r));
  const Index c0 = static_cast<Index>(std::floor(c));
  const Index r1 = std::min<Index>(r0 + 1, g.rows() - 1);
  const Index c1 = std::min<Index>(c0 + 1, g.cols() - 1);
  if (r0 < 0 || c0 < 0) return std::numeric_limits<double>::quiet_NaN();
  const double a = g(r0, c0), b = g(r0, c1), d = g(r1, c0), e = g(r1, c1);
  if (!(std::isfinite(a) && std::isfinite(b) && std::isfinite(d) && std::isfinite(e))) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double tr = r - static_cast<double>(r0), tc = c - static_cast<double>(c0);
  return (1 - tr) * ((1 - tc) * a + tc * b) + tr * ((1 - tc) * d + tc * e);
}

}  // namespace

NavfnResult::~NavfnResult() {
  recycle_field(cost_to_goal);  // a moved-from result holds an empty array, which the pool ignores
}

NavfnResult plan_navfn(OccupancyView occupancy, FieldView potential, const Cell& start,
                       const Cell& goal, const NavfnParams& params) {
  params.validate();
  require_non_empty(occupancy.rows(), occupancy.cols(), "occupancy");
  require_in_bounds(occupancy.rows(), occupancy.cols(), start, "start");
  require_in_bounds(occupancy.rows(), occupancy.cols(), goal, "goal");
  if (occupancy.rows() * occupancy.cols() > static_cast<Index>(std::numeric_limits<std::uint32_t>::max())) {
    throw std::invalid_argument("occupancy has more than 2^32 - 1 cells");  // the open list's cell index
  }
  require_memory(occupancy.rows(), occupancy.cols(), 8.0 + 8.0, "plan_navfn");
  OccupancyArray occ_storage;
  FieldArray pot_storage;
  const OccupancyMap occ = packed_view(occupancy, occ_storage);
  const CheckedPotential checked = CheckedPotential::check(occ, packed_view(potential, pot_storage));
  const GridGraph graph(occ, params.connectivity, params.corner_cutting);
  NavfnResult result;
  result.cost = kInf;
  result.length = kInf;
  result.expansions = 0;
  result.iterations = 0;
  if (occ(start.row, start.col) != 0) {
    result.status = PlanStatus::START_BLOCKED;
    return result;
  }
  if (occ(goal.row, goal.col) != 0) {
    result.status = PlanStatus::GOAL_BLOCKED;
    return result;
  }

  // Step 1: the field.
  // From the field pool: a kept buffer is already mapped, where a fresh one faults in a
  // page at a time (field_pool.hpp); every cell is written here.
  result.cost_to_goal = pooled_field(occ.rows(), occ.cols());
  result.cost_to_goal.setConstant(kInf);
  double* g = result.cost_to_goal.data();
  const double* pot = checked.view().data();
  const double lambda = params.potential_weight;
  const Budget budget = Budget::expansions(params.max_expansions, params.time_limit);
  std::int64_t expansions = 0;
  const PlanStatus field = with_cost_model(params.cost_model, [&](auto tag) {
    constexpr CostModel kModel = decltype(tag)::value;
    return cost_to_goal<kModel>(graph, checked, lambda, graph.id(goal), budget, g, expansions);
  });
  result.expansions = expansions;
  if (field != PlanStatus::REACHED) {
    result.status = field;
    return result;
  }
  const Index start_id = graph.id(start);
  const Index goal_id = graph.id(goal);
  if (!std::isfinite(g[start_id])) {
    result.status = PlanStatus::NO_PATH;
    return result;
  }

  // Step 2: the descent. g falls by at least a step's length at every neighbour step, so
  // a descent ends within as many steps as there are cells; the bound is a guard.
  std::vector<Eigen::RowVector2d> route{{static_cast<double>(start.row), static_cast<double>(start.col)}};
  std::int64_t steps = 0;
  const std::int64_t max_steps = 4 * occ.rows() * occ.cols();
  const auto step_to = [&](Index id) {
    route.emplace_back(static_cast<double>(id / graph.cols()), static_cast<double>(id % graph.cols()));
    ++steps;
  };
  PlanStatus status = PlanStatus::REACHED;
  if (params.descent == NavfnDescent::NEIGHBOUR) {
    for (Index u = start_id; u != goal_id && status == PlanStatus::REACHED;) {
      const Index next = with_cost_model(params.cost_model, [&](auto tag) {
        constexpr CostModel kModel = decltype(tag)::value;
        return best_neighbour(graph, u, [&](int k, Index v) {
          return edge_cost<kModel>(kMoves[k].length, lambda, pot[u], pot[v]) + g[v];
        });
      });
      if (next < 0 || steps >= max_steps) status = PlanStatus::MAX_ITERATIONS;  // cannot happen on an exact field
      else step_to(u = next);
    }
  } else {
    Eigen::RowVector2d p = route.back();
    Index cell = start_id;
    const double h = params.gradient_step;
    while (cell != goal_id && status == PlanStatus::REACHED) {
      if (steps >= max_steps) {
        status = PlanStatus::MAX_ITERATIONS;
        break;
      }
      // Central differences of the interpolated field, half a step apart.
      const double here = interpolate(result.cost_to_goal, p(0), p(1));
      const double gr = interpolate(result.cost_to_goal, p(0) + 0.5, p(1)) -
                        interpolate(result.cost_to_goal, p(0) - 0.5, p(1));
      const double gc = interpolate(result.cost_to_goal, p(0), p(1) + 0.5) -
                        interpolate(result.cost_to_goal, p(0), p(1) - 0.5);
      const double norm = std::hypot(gr, gc);
      bool moved = false;
      if (std::isfinite(here) && std::isfinite(norm) && norm > 0.0) {
        const Eigen::RowVector2d next = p - h * Eigen::RowVector2d(gr, gc) / norm;
        const Index nr = static_cast<Index>(std::lround(next(0)));
        const Index nc = static_cast<Index>(std::lround(next(1)));
        const double there = interpolate(result.cost_to_goal, next(0), next(1));
        // A step must descend, and it and its samples every quarter step must lie on free
        // cells that reach the goal (so that it cannot clip an obstacle's corner).
        const auto reaches = [&](const Eigen::RowVector2d& q) {
          const Index qr = static_cast<Index>(std::lround(q(0)));
          const Index qc = static_cast<Index>(std::lround(q(1)));
          return in_bounds(occ.rows(), occ.cols(), {qr, qc}) && std::isfinite(g[qr * graph.cols() + qc]);
        };
        bool clear = std::isfinite(there) && there < here;
        for (double t : {0.25, 0.5, 0.75, 1.0}) clear = clear && reaches(p + t * (next - p));
        if (clear) {
          p = next;
          cell = nr * graph.cols() + nc;
          route.push_back(p);
          ++steps;
          moved = true;
        }
      }
      if (!moved) {  // NavFn's fallback: the lowest neighbour of the nearest cell
        const Index next = best_neighbour(graph, cell, [&](int, Index v) { return g[v]; });
        if (next < 0 || !(g[next] < g[cell])) {
          status = PlanStatus::MAX_ITERATIONS;
          break;
        }
        // Back to the cell's centre first: from there a graph move keeps the corner rule.
        const Eigen::RowVector2d centre(static_cast<double>(cell / graph.cols()),
                                        static_cast<double>(cell % graph.cols()));
        if (p != centre) route.push_back(centre);
        step_to(cell = next);
        p = route.back();
      }
    }
    const Eigen::RowVector2d target(static_cast<double>(goal.row), static_cast<double>(goal.col));
    if (status == PlanStatus::REACHED && route.back() != target) route.push_back(target);
  }
  result.iterations = steps;
  result.status = status;
  if (status != PlanStatus::REACHED) return result;
  result.cost = g[start_id];
  result.path.resize(static_cast<Index>(route.size()), 2);
  for (std::size_t i = 0; i < route.size(); ++i) result.path.row(static_cast<Index>(i)) = route[i];
  result.length = 0.0;
  for (Index i = 1; i < result.path.rows(); ++i) {
    result.length += (result.path.row(i) - result.path.row(i - 1)).norm();
  }
  if (params.compute_metrics) {
    result.metrics = path_metrics(result.path, distance_transform(occ), checked.view());
  }
  return result;
}

NavfnResult plan_navfn_metrics_on_read(OccupancyView occupancy, FieldView potential, const Cell& start,
                                       const Cell& goal, const NavfnParams& params) {
  NavfnParams search = params;
  search.compute_metrics = false;
  NavfnResult result = plan_navfn(occupancy, potential, start, goal, search);
  if (params.compute_metrics && result.status == PlanStatus::REACHED) {
    result.deferred_metrics = DeferredMetrics::of_path(result.path, occupancy, potential);
  }
  return result;
}

}  // namespace hapf
