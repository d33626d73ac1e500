// Incremental replanning on a changing map, over the grid graph, on the hybrid's potential
// cost: it repairs its previous search after the map changes and the start moves. Two
// searches share the code, mirrored (the template flag Forward):
// - LPA* (the default): S. Koenig, M. Likhachev and D. Furcy, "Lifelong Planning A*",
//   Artificial Intelligence 155, 2004. A forward search from the start with g and rhs
//   values and keys [min(g, rhs) + h(s); min(g, rhs)], h the forward search's bound to
//   the goal (heuristics.hpp), so that it settles the thin band plan_hybrid's A* does.
//   When the start moves, the search is re-rooted there (step 2).
// - D* Lite: S. Koenig and M. Likhachev, "D* Lite", AAAI 2002, the optimised version
//   (Figure 4): a backward search from the goal, keys [min(g, rhs) + h(s_start, s) + k_m;
//   min(g, rhs)], and k_m raised by h(s_last, s_start) whenever the start has moved, so
//   that queued keys stay lower bounds. Its costs to the goal survive any move.
//
// The steps of plan(start):
// 1. Bring the fields up to date with the map (dynamic_fields.hpp) and find the cells
//    whose edges may have changed: those whose potential or occupancy changed, and their
//    neighbours (an edge's cost reads both ends, and the corner rule the two cells a
//    diagonal passes).
// 2. Repair or start afresh. When the change's box holds more cells the search has
//    reached than the last fresh search expanded, a fresh search is cheaper, and it is
//    run; so is one (LPA*) when the start moved to a cell the search has no cost for.
//    A repair that goes on to expand more cells than the last fresh search is dropped
//    for a fresh search too (the result's `repaired` says which it was). LPA* re-roots
//    at a moved start by pinning its rhs at its cost from the old start and releasing
//    the old one: every cost through the new start stays right, offset by a constant.
// 3. For each changed cell u within a step of a reached one, rhs(u) from its neighbours
//    (D* Lite: min over successors s' of c(u, s') + g(s'); LPA*: min over predecessors p
//    of g(p) + c(p, u); +inf on an obstacle), then UpdateVertex(u). Why recompute
//    instead of the paper's c_old test: the old costs would have to be kept for every
//    changed edge, and the recompute is exact whatever changed.
// 4. ComputeShortestPath, bounded by max_expansions and time_limit (each search).
// 5. The path: D* Lite from the start, always to the successor minimising c(s, s') +
//    g(s'); LPA* from the goal back, always to the predecessor minimising g(p) + c(p, s).
//
// Edges and costs are the grid graph's (grid_graph.hpp) for every cost model and both
// connectivities. D* Lite's h(a, b) is the pairwise bound of heuristics.hpp: the grid distance
// (octile, or Manhattan when 4-connected) plus, on the total field, c times the length of
// the shortest way between a and b on the cone that the attractive potential makes of the
// plane. It is a lower bound on the cost of any path between the two cells, either way,
// and a metric, so it obeys the triangle inequality that D* Lite's k_m needs. Why not
// |G(a) - G(b)| (G the forward search's attractive bound): it sees only the distance to
// the goal, so a search from the goal flooded the whole disc around it (6.3 million
// expansions on map 1 at x8); the cone bound also charges for the angle between the
// cells, at the true rate. The cost of the returned path equals
// plan_astar's from scratch on the current map and potential.
#pragma once

#include "hapf/astar.hpp"
#include "hapf/dynamic_fields.hpp"
#include "hapf/dynamic_map.hpp"
#include "hapf/heuristics.hpp"
#include "hapf/lpa_queue.hpp"
#include "hapf/hybrid.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace hapf {

/// One replanning query: the A* result core with how the search got there.
struct ReplanResult : AStarResult {
  bool repaired = false;             ///< True when the previous search was repaired, false when it started afresh.
  std::int64_t updated_cells = 0;    ///< Cells whose edges changed since the last query (0 on a fresh search).
};

/// Which incremental search a Replanner runs.
enum class ReplanSearch {
  LPA_STAR,    ///< Lifelong Planning A* forward from the start, re-rooted when the start moves along its tree.
  DSTAR_LITE,  ///< D* Lite backward from the goal (Koenig & Likhachev 2002, optimised version).
};

/// ReplanSearch names, lower case as Python takes them.
template <>
struct EnumNames<ReplanSearch> {
  static constexpr const char* what = "search";  ///< The parameter name in messages.
  static constexpr std::array<std::pair<ReplanSearch, const char*>, 2> names{{
      {ReplanSearch::LPA_STAR, "lpa_star"},
      {ReplanSearch::DSTAR_LITE, "dstar_lite"},
  }};  ///< Every search with its name.
};

/// An incremental search on a DynamicMap's potential for one goal; the map must outlive it. Not thread-safe.
class Replanner {
 public:
  /// Bytes per cell it keeps: g, rhs, the queued key (8 each x 4) and the fields (16).
  static constexpr double kBytesPerCell = 48.0;

  /// A replanner to `goal` on `map` with the hybrid's field and search parameters; throws on bad parameters, a goal off the grid or heuristic_weight != 1.
  Replanner(const DynamicMap& map, const Cell& goal,
            const FieldParams& field_params = FieldParams::paper_table2(),
            const AStarParams& astar_params = {},
            HybridPotential potential = HybridPotential::TOTAL,
            ReplanSearch search = ReplanSearch::LPA_STAR);

  /// The cheapest path from `start` to the goal on the current map, repairing the previous search.
  ReplanResult plan(const Cell& start);

  /// The fields the cost reads.
  const DynamicFields& fields() const { return fields_; }
  /// The goal.
  const Cell& goal() const { return goal_; }
  /// The search parameters.
  const AStarParams& params() const { return params_; }
  /// The search it runs.
  ReplanSearch search() const { return search_; }
  /// D* Lite's cost-to-goal g of every cell (+inf where not known); throws std::invalid_argument for lpa_star, whose g counts from its first start.
  const FieldArray& cost_to_goal() const;

 private:
  struct Key {
    double k1;
    double k2;
  };
  // The open list orders entries by the key, then the cell index, so that the order is
  // deterministic (lpa_queue.hpp).
  using Entry = LpaQueue::Entry;

  template <bool Forward, CostModel Model>
  ReplanResult plan_with(const Cell& start);
  template <CostModel Model>
  double cost(Index from, Index to, double length) const;
  template <bool Forward, CostModel Model>
  double best_parent(const GridGraph& graph, Index id, Index* parent) const;
  GridGraph grid_graph() const;
  struct SearchEnd {
    std::optional<PlanStatus> spent;  // a budget's status, when one ended the search
    bool capped = false;              // stopped at `cap` expansions
  };
  template <bool Forward, CostModel Model>
  SearchEnd compute_shortest_path(std::int64_t& expansions, std::int64_t cap);
  template <bool Forward>
  void update_vertex(Index id);
  template <bool Forward>
  Key calculate_key(Index id) const;
  template <bool Forward>
  double h(Index id) const;
  template <bool Forward>
  void reset(Index start);
  bool top(Entry& entry);
  void compact_heap();

  const DynamicMap& map_;
  Cell goal_;
  AStarParams params_;
  HybridPotential potential_;
  DynamicFields fields_;
  FieldArray g_;
  FieldArray rhs_;
  std::vector<Key> key_;
  LpaQueue heap_;
  std::int64_t queued_count_ = 0;  // queued cells: the open list's live entries
  // key_[i] is the key of cell i's live entry, kNotQueued (k1 < 0) when it has none.
  // Why no flag array beside it: a pop's staleness test then reads one array, not two.
  static constexpr Key kNotQueued{-1.0, -1.0};
  bool queued(size_t i) const { return key_[i].k1 >= 0.0; }
  void dequeue(size_t i) {
    queued_count_ -= queued(i);
    key_[i] = kNotQueued;
  }
  double km_ = 0.0;
  ReplanSearch search_;
  BoundHeuristic toward_goal_;  // LPA*'s h: plan_astar's, to the goal
  PairwiseBound bound_;         // D* Lite's h(s_start, s)
  PairwiseBound::Point start_point_;
  Index last_start_ = -1;  // the start of the last query: D* Lite's s_last, LPA*'s root
  bool fresh_ = true;
  std::int64_t fresh_expansions_ = 0;
  std::uint64_t version_ = 0;
};

}  // namespace hapf
