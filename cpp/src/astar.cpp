#include "hapf/astar.hpp"

#include "hapf/budget.hpp"
#include "hapf/distance_transform.hpp"
#include "hapf/memory.hpp"
#include "hapf/open_list.hpp"
#include "hapf/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hapf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The message for a bad potential value the search read: its value and its cell.
[[noreturn]] void throw_bad_potential(double u, Index cell, Index cols) {
  std::ostringstream msg;
  msg << "potential must be finite and >= 0 on free cells, got " << u << " at (" << cell / cols
      << ", " << cell % cols << ")";
  throw std::invalid_argument(msg.str());
}

// Asks for the cache line at p ahead of its use; a hint, nothing without the builtin.
inline void prefetch(const void* p) {
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

}  // namespace

AStarPlanner::AStarPlanner(CheckedPotential potential, const AStarParams& params,
                           std::optional<FieldMap> distance)
    : AStarPlanner(potential.occupancy(), potential.view(), params, distance) {}

AStarPlanner::AStarPlanner(OccupancyMap occupancy, FieldMap distance,
                           const CellPotential& potential, const AStarParams& params)
    : AStarPlanner(occupancy, distance, params, distance) {
  computed_ = potential;
}

AStarPlanner::AStarPlanner(OccupancyMap occupancy, FieldMap potential, const AStarParams& params,
                           std::optional<FieldMap> distance)
    : occupancy_(occupancy),
      potential_(potential),
      distance_view_(distance),
      params_(params),
      rows_(occupancy_.rows()),
      cols_(occupancy_.cols()) {
  require_non_empty(rows_, cols_, "occupancy");
  if (potential.rows() != rows_ || potential.cols() != cols_) {
    throw std::invalid_argument("potential shape (" + std::to_string(potential.rows()) + ", " +
                                std::to_string(potential.cols()) + ") differs from occupancy shape (" +
                                std::to_string(rows_) + ", " + std::to_string(cols_) + ")");
  }
  params_.validate();
  if (distance && (distance->rows() != rows_ || distance->cols() != cols_)) {
    throw std::invalid_argument("distance shape differs from occupancy shape");
  }
  // Open-list entries hold 32-bit cell indices.
  if (rows_ * cols_ > static_cast<Index>(std::numeric_limits<std::uint32_t>::max())) {
    throw std::invalid_argument("occupancy has more than 2^32 - 1 cells");
  }
  // Why a spare: a fresh planner's stamps must start at zero, and zeroing them (or the
  // kernel's faulting in zeroed pages) was 8 % of a one-shot query on map 1 at x4; the
  // plain way to call plan_astar, query after query on maps of one size, then pays it
  // once per thread. The stamps stay valid: the generation goes on from the last planner.
  Spare& kept = spare();
  if (kept.cells == rows_ * cols_ && kept.state.node) {
    state_ = std::move(kept.state);
    kept.cells = 0;
    return;
  }
  require_memory(rows_, cols_, 16.0, "AStarPlanner");  // a Node: g (8), stamp (4), move (1), padding
  // Why huge pages: an expansion reads three rows of nodes and of the potential, and at
  // 2400 columns a row of g was 19 KB, so the search's region of map 1 at x4 spans more
  // 4 KiB pages than the TLB holds; 2 MiB pages cut the misses. Why only up to 4 Mi
  // cells (64 MiB of state, kept as the thread's spare): a huge page commits 2 MiB where
  // the search touches a cell, and the kernel may compact memory to find it; on the
  // largest maps that nearly doubled a plan's resident memory for no clear gain.
  constexpr Index kHugeCells = Index{4} << 20;
  const auto n = static_cast<size_t>(rows_ * cols_);
  const bool huge = rows_ * cols_ <= kHugeCells;
  state_.node = zeroed_array<Node>(n, huge);
}

AStarPlanner::~AStarPlanner() {
  if (!state_.node || rows_ * cols_ > kSpareCells) return;
  Spare& kept = spare();
  kept.state = std::move(state_);
  kept.cells = rows_ * cols_;
}

AStarPlanner::Spare& AStarPlanner::spare() {
  thread_local Spare kept;
  return kept;
}

AStarPlanner::AStarPlanner(const OccupancyArray& occupancy, const FieldArray& potential,
                           const AStarParams& params)
    : AStarPlanner(OccupancyMap(occupancy.data(), occupancy.rows(), occupancy.cols()),
                   FieldMap(potential.data(), potential.rows(), potential.cols()), params) {}

void AStarPlanner::set_params(const AStarParams& params) {
  params.validate();
  params_ = params;
}

FieldView AStarPlanner::distance() {
  if (distance_view_) return *distance_view_;
  if (distance_owned_.size() == 0) distance_owned_ = distance_transform(occupancy_);
  return distance_owned_;
}

template <>
RadixHeap& AStarPlanner::open_list<RadixHeap>() {
  return state_.radix;
}

template <>
FourAryHeap& AStarPlanner::open_list<FourAryHeap>() {
  return state_.four_ary;
}

template <CostModel Model, typename OpenListType, bool Computed>
AStarPlanner::SearchEnd AStarPlanner::search(const GridGraph& graph, Index start_id, Index goal_id,
                                             const BoundHeuristic& h, std::uint32_t open_mark) {
  const std::uint32_t closed_mark = open_mark + 1;
  const double lambda = params_.potential_weight;
  // U at a cell: read from the field, or computed from the distance there (the same value).
  const double* pot = potential_.data();
  const CellPotential* computed = Computed ? &*computed_ : nullptr;
  const auto u_at = [pot, computed](Index id, Index row, Index col) {
    if constexpr (Computed) {
      return (*computed)(pot[id], row, col);  // pot views the distance
    } else {
      (void)computed, (void)row, (void)col;
      return pot[id];
    }
  };
  // The state in locals: stores through them cannot change them, so the compiler keeps
  // them in registers instead of reloading the members after every store.
  Node* node_at = state_.node.get();
  const Index cols = cols_;
  const std::uint8_t* occ = graph.occupancy_data();
  OpenListType& open = open_list<OpenListType>();
  open.clear();
  const auto push = [&](double f, double g, Index cell) {
    open.push(open_entry(f, g, static_cast<std::uint32_t>(cell)));
  };
  // Rows of a distance still being computed are made final before the search reads them:
  // a cell's neighbours lie in its own row and the two beside it.
  BandedDistanceTransform* const gate = row_gate_;
  const Index rows = rows_;
  if (gate) gate->ensure_row(start_id / cols);
  // The start's potential is read by the trapezoid model; the others' as they are reached.
  const double u_start = u_at(start_id, start_id / cols, start_id % cols);
  if (!(u_start >= 0.0 && u_start < kInf)) throw_bad_potential(u_start, start_id, cols);
  node_at[start_id].g = 0.0;
  node_at[start_id].stamp = open_mark;
  push(h(start_id / cols, start_id % cols), 0.0, start_id);
  const Budget budget = Budget::expansions(params_.max_expansions, params_.time_limit);
  std::int64_t expansions = 0;

  // Algorithm 2, lines 6-15.
  while (!open.empty()) {
    // Step 1: pop the open cell with the lowest f.
    const std::uint32_t cur32 = open.pop().cell();
    const Index cur = cur32;
    // A closed cell's entry was superseded: the cheaper entry of the same cell has the
    // same h, hence a smaller f, popped first and closed it. So entries need no g.
    if (node_at[cur].stamp == closed_mark) continue;
    // Step 2: the goal popped is optimal (consistent heuristic).
    if (cur == goal_id) {
      node_at[cur].stamp = closed_mark;
      return {PlanStatus::REACHED, expansions + 1};
    }
    // Bounded work: the budget is checked before an expansion.
    if (const auto spent = budget.exhausted(expansions)) return {*spent, expansions};
    node_at[cur].stamp = closed_mark;
    ++expansions;
    // Step 3: relax every neighbour the graph allows, with the model's edge cost.
    // A 32-bit division: the cell index fits (checked at construction), and it is
    // several times cheaper than a 64-bit one.
    const Index r = cur32 / static_cast<std::uint32_t>(cols);
    const Index c = cur - r * cols;
    if (gate) {  // row r was made final when this cell was first read
      if (r > 0) gate->ensure_row(r - 1);
      if (r + 1 < rows) gate->ensure_row(r + 1);
    }
    // Why two rows away: the cells expanded next are mostly this one's neighbours, whose
    // own neighbours lie up to two rows off, and a step to a new row misses the cache in
    // every array the search reads there (occupancy, nodes, potential). It pays on maps
    // larger than the cache; on small ones it costs nothing measurable.
    if (r >= 2) {
      const Index ahead = cur - 2 * cols;
      prefetch(occ + ahead);
      prefetch(node_at + ahead);  // stamp and g
      prefetch(pot + ahead);
    }
    if (r + 2 < rows) {
      const Index ahead = cur + 2 * cols;
      prefetch(occ + ahead);
      prefetch(node_at + ahead);  // stamp and g
      prefetch(pot + ahead);
    }
    const double u_here = u_at(cur, r, c);
    const double g_here = node_at[cur].g;
    graph.for_each_successor(cur, r, c, [&](int k, Index next, Index nr, Index nc) HAPF_ALWAYS_INLINE {
      const std::uint32_t mark = node_at[next].stamp;
      if (mark == closed_mark) return;
      const double u_next = u_at(next, nr, nc);
      if (!(u_next >= 0.0 && u_next < kInf)) throw_bad_potential(u_next, next, cols);
      const double tentative = g_here + edge_cost<Model>(kMoves[k].length, lambda, u_here, u_next);
      if (mark != open_mark || tentative < node_at[next].g) {
        Node& n = node_at[next];
        n.stamp = open_mark;
        n.g = tentative;
        n.from = static_cast<std::uint8_t>(k);
        push(tentative + h(nr, nc), tentative, next);
      }
    });
  }
  return {PlanStatus::NO_PATH, expansions};
}

AStarResult AStarPlanner::plan(const Cell& start, const Cell& goal, const Heuristic& heuristic) {
  require_in_bounds(rows_, cols_, start, "start");
  require_in_bounds(rows_, cols_, goal, "goal");
  AStarResult result;
  result.cost = kInf;
  result.length = kInf;
  result.expansions = 0;
  if (occupancy_(start.row, start.col) != 0) {
    result.status = PlanStatus::START_BLOCKED;
    return result;
  }
  if (occupancy_(goal.row, goal.col) != 0) {
    result.status = PlanStatus::GOAL_BLOCKED;
    return result;
  }

  // A new generation invalidates every entry of the previous query at once.
  if (++state_.generation >= (1u << 31)) {
    for (Index i = 0; i < rows_ * cols_; ++i) state_.node[i].stamp = 0;
    state_.generation = 1;
  }
  const std::uint32_t open_mark = 2 * state_.generation;
  const std::uint32_t closed_mark = open_mark + 1;
  const GridGraph graph(occupancy_, params_.connectivity, params_.corner_cutting);
  const BoundHeuristic h(heuristic, goal, params_.connectivity, params_.cost_model,
                         params_.potential_weight, params_.heuristic_weight);
  const Index start_id = graph.id(start);
  const Index goal_id = graph.id(goal);

  // The radix heap needs f never to decrease along the search: true of a consistent
  // heuristic, not of a weighted one.
  const SearchEnd end = with_cost_model(params_.cost_model, [&](auto model_tag) {
    constexpr CostModel kModel = decltype(model_tag)::value;
    if (computed_) {
      if (h.consistent()) {
        return search<kModel, RadixHeap, true>(graph, start_id, goal_id, h, open_mark);
      }
      return search<kModel, FourAryHeap, true>(graph, start_id, goal_id, h, open_mark);
    }
    if (h.consistent()) return search<kModel, RadixHeap, false>(graph, start_id, goal_id, h, open_mark);
    return search<kModel, FourAryHeap, false>(graph, start_id, goal_id, h, open_mark);
  });
  result.expansions = end.expansions;

  if (params_.record_expanded) {
    result.expanded.resize(rows_, cols_);
    for (Index i = 0; i < rows_ * cols_; ++i) {
      result.expanded.data()[i] = state_.node[i].stamp == closed_mark ? 1 : 0;
    }
  }
  if (end.status != PlanStatus::REACHED) {
    result.status = end.status;
    return result;
  }

  // Step 4: walk the recorded moves back from the goal.
  result.status = PlanStatus::REACHED;
  result.cost = state_.node[goal_id].g;
  const auto previous = [&](Index v) {
    const Move& m = kMoves[state_.node[v].from];
    return v - m.dr * cols_ - m.dc;
  };
  Index count = 1;
  for (Index v = goal_id; v != start_id; v = previous(v)) ++count;
  result.path.resize(count, 2);
  Index straight = 0;
  Index diagonal = 0;
  Index i = count - 1;
  for (Index v = goal_id;; v = previous(v), --i) {
    result.path(i, 0) = v / cols_;
    result.path(i, 1) = v % cols_;
    if (v == start_id) break;
    is_diagonal(state_.node[v].from) ? ++diagonal : ++straight;
  }
  // Counted, not summed, so the length is exactly a + b sqrt 2.
  result.length = static_cast<double>(straight) + kSqrt2 * static_cast<double>(diagonal);
  if (params_.compute_metrics) result.metrics = metrics_of(result.path);
  return result;
}

PathMetrics AStarPlanner::metrics_of(const CellPath& path) {
  const PathArray points = path.cast<double>();
  if (!computed_) return path_metrics(points, distance(), potential_);
  if (path.rows() == 0) return PathMetrics{};
  // The potential at each point's cell, computed as the search read it.
  const FieldView d = distance();
  std::vector<double> potential(static_cast<size_t>(path.rows()));
  for (Index i = 0; i < path.rows(); ++i) {
    potential[static_cast<size_t>(i)] = (*computed_)(d(path(i, 0), path(i, 1)), path(i, 0), path(i, 1));
  }
  return path_metrics(points, path_samples(points, d), potential, path_collision_free(points, d));
}

AStarResult plan_astar(OccupancyView occupancy, FieldView potential, const Cell& start,
                       const Cell& goal, const AStarParams& params, const Heuristic& heuristic) {
  OccupancyArray occ_storage;
  FieldArray pot_storage;
  AStarPlanner planner(packed_view(occupancy, occ_storage), packed_view(potential, pot_storage),
                       params);
  return planner.plan(start, goal, heuristic);
}

AStarResult plan_astar_metrics_on_read(OccupancyView occupancy, FieldView potential, const Cell& start,
                                       const Cell& goal, const AStarParams& params,
                                       const Heuristic& heuristic) {
  AStarParams search_params = params;
  search_params.compute_metrics = false;
  if (!params.compute_metrics) return plan_astar(occupancy, potential, start, goal, search_params, heuristic);
  // Why beside the search: the metrics need the map as it is now, and packing it is a
  // read of the whole map (7% of a query on map 1 at x4), while the search reads a part
  // of it on one core. A free pool thread packs it meanwhile; a busy pool packs it after.
  // Packed for a query that finds no path too: by then it is done, or nearly.
  // Why only on large maps: waking a worker costs more than packing a small map. On map 1
  // at x1, the metrics cost 38-43 us a query packed beside the search, 17-20 us after it.
  AStarResult result;
  std::shared_ptr<const OccupancyBits> bits;
  const auto search = [&] { result = plan_astar(occupancy, potential, start, goal, search_params, heuristic); };
  const auto pack = [&] { bits = std::make_shared<const OccupancyBits>(occupancy); };
  constexpr Index kBesideCells = Index{1} << 20;
  if (occupancy.rows() * occupancy.cols() >= kBesideCells) {
    run_both(search, pack);
  } else {
    search();
    pack();
  }
  if (result.status == PlanStatus::REACHED) {
    result.deferred_metrics = DeferredMetrics::of_path(result.path.cast<double>(), bits, potential);
  }
  return result;
}

}  // namespace hapf
