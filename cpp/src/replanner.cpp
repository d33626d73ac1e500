#include "hapf/replanner.hpp"

#include "hapf/budget.hpp"
#include "hapf/grid_graph.hpp"
#include "hapf/memory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hapf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

Replanner::Replanner(const DynamicMap& map, const Cell& goal, const FieldParams& field_params,
                     const AStarParams& astar_params, HybridPotential potential, ReplanSearch search)
    : map_(map),
      goal_(goal),
      params_(astar_params),
      potential_(potential),
      fields_((astar_params.validate(), field_params.validate(),
               require_memory(map.rows(), map.cols(), kBytesPerCell, "Replanner"), map),
              goal, field_params),
      search_(search),
      // The attractive part needs U >= U_att on free cells: true of the total field only.
      toward_goal_(potential == HybridPotential::TOTAL ? Heuristic::attractive_bound(field_params.attractive_gain)
                                                       : Heuristic::grid_distance(),
                   goal, astar_params.connectivity, astar_params.cost_model, astar_params.potential_weight, 1.0),
      bound_(potential == HybridPotential::TOTAL ? Heuristic::attractive_bound(field_params.attractive_gain)
                                                 : Heuristic::grid_distance(),
             goal, astar_params.connectivity, astar_params.cost_model, astar_params.potential_weight) {
  if (params_.heuristic_weight != 1.0) {
    throw std::invalid_argument(
        "Replanner: heuristic_weight must be 1 (an incremental search needs a consistent heuristic), got " +
        std::to_string(params_.heuristic_weight));
  }
  g_ = FieldArray::Constant(map.rows(), map.cols(), kInf);
  rhs_ = FieldArray::Constant(map.rows(), map.cols(), kInf);
  key_.assign(static_cast<size_t>(map.rows() * map.cols()), kNotQueued);
  version_ = map.version();
}

const FieldArray& Replanner::cost_to_goal() const {
  if (search_ != ReplanSearch::DSTAR_LITE) {
    throw std::invalid_argument(
        "Replanner.cost_to_goal: only a 'dstar_lite' search keeps costs to the goal; this one is 'lpa_star'");
  }
  return g_;
}

template <bool Forward>
double Replanner::h(Index id) const {
  const Index cols = map_.cols();
  if constexpr (Forward) {
    return toward_goal_(id / cols, id % cols);  // to the goal, which never moves
  } else {
    return bound_(start_point_, bound_.point(id / cols, id % cols));  // to the start
  }
}

template <bool Forward>
Replanner::Key Replanner::calculate_key(Index id) const {
  const double m = std::min(g_.data()[id], rhs_.data()[id]);
  return {m + h<Forward>(id) + km_, m};
}

template <bool Forward>
void Replanner::update_vertex(Index id) {
  if (g_.data()[id] != rhs_.data()[id]) {
    // Insert or update: the new entry supersedes any earlier one (lazy deletion). Why the
    // check: a queued cell whose key did not change already has its entry.
    const auto i = static_cast<size_t>(id);
    const Key key = calculate_key<Forward>(id);
    if (key.k1 == key_[i].k1 && key.k2 == key_[i].k2) return;
    queued_count_ += !queued(i);
    key_[i] = key;
    heap_.push({key.k1, key.k2, id});
  } else {
    dequeue(static_cast<size_t>(id));
  }
}

void Replanner::compact_heap() {
  std::vector<Entry> live;
  live.reserve(static_cast<size_t>(queued_count_));
  heap_.for_each([&](const Entry& e) {
    const auto i = static_cast<size_t>(e.id);
    if (e.k1 == key_[i].k1 && e.k2 == key_[i].k2) {
      live.push_back(e);
      key_[i].k2 = -1.0;  // taken: a duplicate entry of the same key is dropped
    }
  });
  for (const Entry& e : live) key_[static_cast<size_t>(e.id)].k2 = e.k2;
  heap_.clear();
  for (const Entry& e : live) heap_.push(e);
}

bool Replanner::top(Entry& entry) {
  // Why the rebuild: lazy deletion leaves stale entries, and every push and pop pays for
  // them; an open list mostly stale is rebuilt from its live entries (linear in its size).
  if (heap_.size() > 4 * static_cast<size_t>(queued_count_) + 1024) compact_heap();
  while (!heap_.empty()) {
    const Entry front = heap_.top();
    const auto i = static_cast<size_t>(front.id);
    if (front.k1 == key_[i].k1 && front.k2 == key_[i].k2) {  // never true of a cell not queued
      entry = front;
      return true;
    }
    heap_.pop();
  }
  return false;
}

template <bool Forward>
void Replanner::reset(Index start) {
  g_.setConstant(kInf);
  rhs_.setConstant(kInf);
  std::fill(key_.begin(), key_.end(), kNotQueued);
  queued_count_ = 0;
  heap_.clear();
  km_ = 0.0;
  last_start_ = start;
  start_point_ = bound_.point(start / map_.cols(), start % map_.cols());
  const Index source = Forward ? start : goal_.row * map_.cols() + goal_.col;
  rhs_.data()[source] = 0.0;
  update_vertex<Forward>(source);
}

template <CostModel Model>
double Replanner::cost(Index from, Index to, double length) const {
  const double* u = (potential_ == HybridPotential::TOTAL ? fields_.total() : fields_.repulsive()).data();
  return edge_cost<Model>(length, params_.potential_weight, u[from], u[to]);
}

GridGraph Replanner::grid_graph() const {
  return GridGraph(OccupancyMap(map_.occupancy().data(), map_.rows(), map_.cols()),
                   params_.connectivity, params_.corner_cutting);
}

template <bool Forward, CostModel Model>
double Replanner::best_parent(const GridGraph& graph, Index id, Index* parent) const {
  // rhs: D* Lite, min over successors s of c(id, s) + g(s); LPA*, min over predecessors p
  // of g(p) + c(p, id). Both enumerate the neighbours the moves reach (grid_graph.hpp:
  // u -> v is allowed exactly when v -> u is).
  double best = kInf;
  Index arg = -1;
  if (!graph.is_free(id)) return best;
  const Index cols = map_.cols();
  const double* g = g_.data();
  graph.for_each_successor(id, id / cols, id % cols, [&](int k, Index s, Index, Index) {
    if (!(g[s] < kInf)) return;  // no way through s (and no cost to compute)
    const double value = Forward ? g[s] + cost<Model>(s, id, kMoves[k].length)
                                 : cost<Model>(id, s, kMoves[k].length) + g[s];
    if (value < best) {
      best = value;
      arg = s;
    }
  });
  if (parent) *parent = arg;
  return best;
}

template <bool Forward, CostModel Model>
Replanner::SearchEnd Replanner::compute_shortest_path(std::int64_t& expansions, std::int64_t cap) {
  const GridGraph graph = grid_graph();
  const Budget budget = Budget::expansions(params_.max_expansions, params_.time_limit);
  const Index cols = map_.cols();
  const Index goal = goal_.row * cols + goal_.col;
  // The search runs from its source (the vertex with the pinned rhs) to its target.
  const Index source = Forward ? last_start_ : goal;
  const Index target = Forward ? goal : last_start_;
  double* g = g_.data();
  double* rhs = rhs_.data();
  const auto less = [](const Key& a, const Key& b) {
    return a.k1 < b.k1 || (a.k1 == b.k1 && a.k2 < b.k2);
  };
  Entry entry{};
  // ComputeShortestPath: while the queue's top is below the target's key or the target is
  // inconsistent. Why != and not D* Lite's Figure 4 >: an overconsistent target left in the
  // queue would have a g that the path trace cannot rely on (the basic version's
  // condition, Figure 3, under which the trace is optimal).
  // Why a tolerance on the target's key: keys are sums of rounded costs, and a vertex
  // whose exact k1 ties the target's (on the target's own optimal path, with k2 below it)
  // can come out an ulp above it; stopping there would leave its stale g on the path
  // (found by the fuzzer). Going on through such near-ties only does more of the work
  // the exact search would do.
  const auto before_target = [&](const Key& k) {
    const Key kt = calculate_key<Forward>(target);
    return k.k1 <= kt.k1 + 1e-9 * std::max(1.0, std::fabs(kt.k1)) || less(k, kt);
  };
  // The edge between u and its neighbour s, in the direction the search's costs run.
  const auto edge = [&](Index u, Index s, int k) {
    return Forward ? cost<Model>(u, s, kMoves[k].length) : cost<Model>(s, u, kMoves[k].length);
  };
  while (top(entry) && (before_target(Key{entry.k1, entry.k2}) || rhs[target] != g[target])) {
    if (cap > 0 && expansions >= cap) return {std::nullopt, true};
    if (const auto spent = budget.exhausted(expansions)) return {spent, false};
    ++expansions;
    const Index u = entry.id;
    const Key k_new = calculate_key<Forward>(u);
    if (less(Key{entry.k1, entry.k2}, k_new)) {  // the key was stale (k_m grew): requeue
      update_vertex<Forward>(u);
      continue;
    }
    dequeue(static_cast<size_t>(u));
    if (g[u] > rhs[u]) {
      // Overconsistent: settle g, and offer it to every neighbour it can lead to.
      g[u] = rhs[u];
      graph.for_each_successor(u, u / cols, u % cols, [&](int k, Index s, Index, Index) {
        if (s == source) return;
        const double via = g[u] + edge(u, s, k);
        if (via < rhs[s]) {
          rhs[s] = via;
          update_vertex<Forward>(s);
        }
      });
    } else {
      // Underconsistent: raise g, and recompute every vertex whose rhs came through it.
      const double g_old = g[u];
      g[u] = kInf;
      graph.for_each_successor(u, u / cols, u % cols, [&](int k, Index s, Index, Index) {
        if (s != source && rhs[s] == g_old + edge(u, s, k)) {
          rhs[s] = best_parent<Forward, Model>(graph, s, nullptr);
        }
        update_vertex<Forward>(s);
      });
      if (u != source) rhs[u] = best_parent<Forward, Model>(graph, u, nullptr);
      update_vertex<Forward>(u);
    }
  }
  return {std::nullopt, false};
}

ReplanResult Replanner::plan(const Cell& start) {
  require_in_bounds(map_.rows(), map_.cols(), start, "start");
  return with_cost_model(params_.cost_model, [&](auto model) {
    return search_ == ReplanSearch::LPA_STAR ? plan_with<true, decltype(model)::value>(start)
                                             : plan_with<false, decltype(model)::value>(start);
  });
}

template <bool Forward, CostModel Model>
ReplanResult Replanner::plan_with(const Cell& start_cell) {
  const Index cols = map_.cols();
  const Index start = start_cell.row * cols + start_cell.col;
  const Index goal = goal_.row * cols + goal_.col;
  const OccupancyArray& occ = map_.occupancy();
  const GridGraph graph = grid_graph();
  double* g = g_.data();
  double* rhs = rhs_.data();
  ReplanResult result;
  result.cost = kInf;
  result.length = kInf;
  // Step 1: the fields, and the cells whose edges may have changed.
  const CellBox affected = map_.changed_since(version_).grown(1, map_.rows(), map_.cols());
  fields_.update();
  version_ = map_.version();
  if (occ.data()[start] || occ.data()[goal]) {
    // Why afresh next time: the changes above were not applied to the search.
    fresh_ = true;
    result.status = occ.data()[start] ? PlanStatus::START_BLOCKED : PlanStatus::GOAL_BLOCKED;
    return result;
  }
  // Step 2: repair, unless that would touch more cells than a fresh search expanded, or
  // (LPA*) the new start has no settled cost from the old one to re-root the search at.
  // Why count only the cells the search has reached: the box of a change is large (the
  // repulsion's reach around it), but a cell with g = rhs = inf keeps rhs = inf unless it
  // was freed, and then it is cheap to look at.
  // The scan also keeps, per row, the columns of the reached cells, over the box grown by
  // one (a freed cell on its edge may have a reached neighbour outside it): only they and
  // their neighbours can have an rhs to recompute in step 3.
  std::int64_t touched = 0;
  const CellBox scan = affected.grown(1, map_.rows(), map_.cols());
  const auto scan_rows = static_cast<size_t>(std::max<Index>(0, scan.row1 - scan.row0));
  std::vector<Index> first(scan_rows, scan.col1);
  std::vector<Index> last(scan_rows, scan.col0 - 1);
  if (!fresh_) {
    for (Index r = scan.row0; r < scan.row1; ++r) {
      const double* gr = g + r * cols;
      const double* rr = rhs + r * cols;
      const auto i = static_cast<size_t>(r - scan.row0);
      for (Index c = scan.col0; c < scan.col1; ++c) {
        if ((gr[c] < kInf) | (rr[c] < kInf)) {
          ++touched;
          first[i] = std::min(first[i], c);
          last[i] = c;
        }
      }
    }
  }
  bool restart = fresh_ || touched > std::max<std::int64_t>(fresh_expansions_, 1);
  if (Forward && !restart && start != last_start_ && !(std::min(g[start], rhs[start]) < kInf)) {
    restart = true;
  }
  if (restart) {
    reset<Forward>(start);
  } else {
    if (start != last_start_) {
      const Index old = last_start_;
      if constexpr (Forward) {
        // Re-root: pin the new start's rhs at its cost from the old root. Costs from the
        // old root through the new start are then still right (a suffix of an optimal path
        // is optimal), and the rest is raised or lowered by the search itself. Why no shift
        // of every g: the costs stay offset by the same constant, and so keep their order.
        last_start_ = start;
        rhs[start] = std::min(g[start], rhs[start]);
        update_vertex<Forward>(start);
        rhs[old] = best_parent<Forward, Model>(graph, old, nullptr);
        update_vertex<Forward>(old);
      } else {
        last_start_ = start;
        start_point_ = bound_.point(start / cols, start % cols);
        km_ += h<Forward>(old);  // h is symmetric: h(s_last, s_start)
      }
    }
    // Step 3: every changed cell's rhs from its neighbours, then UpdateVertex. Why only
    // cells within a step of a reached one: any other has g = rhs = inf and no neighbour
    // with a finite g, so its rhs stays inf whatever its edges now cost.
    const Index source = Forward ? last_start_ : goal;
    for (Index r = affected.row0; r < affected.row1; ++r) {
      const auto i = static_cast<size_t>(r - scan.row0);
      Index lo = scan.col1;
      Index hi = scan.col0 - 1;
      for (size_t j = (i > 0 ? i - 1 : i); j <= std::min(i + 1, scan_rows - 1); ++j) {
        lo = std::min(lo, first[j] - 1);
        hi = std::max(hi, last[j] + 1);
      }
      lo = std::max(lo, affected.col0);
      hi = std::min(hi, affected.col1 - 1);
      for (Index c = lo; c <= hi; ++c) {
        const Index u = r * cols + c;
        if (u == source) continue;
        rhs[u] = best_parent<Forward, Model>(graph, u, nullptr);
        update_vertex<Forward>(u);
      }
    }
    result.updated_cells = affected.size();
    result.repaired = true;
  }
  // Step 4: the search. A repair may expand at most what the last fresh search did.
  std::int64_t expansions = 0;
  SearchEnd end = compute_shortest_path<Forward, Model>(
      expansions, restart ? 0 : std::max<std::int64_t>(fresh_expansions_, 64));
  bool fresh = restart;
  if (end.capped) {
    // Why: a change can raise the costs of a large region behind it, and the repair then
    // re-expands it cell by cell, more than once; past the cost of a fresh search, one
    // is cheaper.
    reset<Forward>(start);
    result.repaired = false;
    std::int64_t more = 0;
    end = compute_shortest_path<Forward, Model>(more, 0);
    expansions += more;
    fresh = true;
    fresh_expansions_ = more;
  } else if (restart) {
    fresh_expansions_ = expansions;
  }
  if (fresh) fresh_ = end.spent.has_value();  // an interrupted fresh search is no base for repairs
  result.expansions = expansions;
  const std::optional<PlanStatus> spent = end.spent;
  if (spent) {
    result.status = *spent;
    return result;
  }
  const Index target = Forward ? goal : start;
  if (start != goal && !(rhs[target] < kInf)) {
    result.status = PlanStatus::NO_PATH;
    return result;
  }
  // Step 5: the path. D* Lite: from the start, always to the successor minimising
  // c(s, s') + g(s'). LPA*: from the goal back, always to the predecessor minimising
  // g(p) + c(p, s), then reversed.
  std::vector<Index> path{Forward ? goal : start};
  for (Index s = path.back(); s != (Forward ? start : goal);) {
    Index next = -1;
    best_parent<Forward, Model>(graph, s, &next);
    if (next < 0 || static_cast<Index>(path.size()) > occ.size()) {
      throw std::logic_error("Replanner: the path trace did not reach its end");
    }
    path.push_back(next);
    s = next;
  }
  if (Forward) std::reverse(path.begin(), path.end());
  double total = 0.0;
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const Index a = path[i - 1], b = path[i];
    const double step = (a / cols != b / cols) && (a % cols != b % cols) ? kSqrt2 : 1.0;
    total += cost<Model>(a, b, step);
    length += step;
  }
  result.status = PlanStatus::REACHED;
  result.cost = total;
  result.length = length;
  result.path.resize(static_cast<Index>(path.size()), 2);
  for (size_t i = 0; i < path.size(); ++i) {
    result.path(static_cast<Index>(i), 0) = path[i] / cols;
    result.path(static_cast<Index>(i), 1) = path[i] % cols;
  }
  return result;
}

}  // namespace hapf
