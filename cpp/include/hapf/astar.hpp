// A* over the grid graph on a potential-weighted cost (the paper's Algorithm 2).
//
// References: P. E. Hart, N. J. Nilsson, B. Raphael, "A Formal Basis for the Heuristic
// Determination of Minimum Cost Paths", IEEE TSSC 4(2), 1968; "Hybrid Artificial
// Potential Field for Path Planning and Obstacle Avoidance", section 3.3 and Algorithm 2.
//
// The moves, the corner rule and the edge costs of the three cost models are the grid
// graph's (grid_graph.hpp); the heuristics and their proofs are in heuristics.hpp. Every
// potential value the search reads is checked to be finite and >= 0, so every edge it
// relaxes costs at least its length and the first expansion of the goal is optimal for
// the chosen model. Why there and not in an O(N) pass before it: the pass cost a third of
// a one-shot search on map 1 at x4, for cells the search mostly never reads; a bad value
// it reads throws before any result, naming its cell.
//
// The open list: with a consistent heuristic (weight 1) the popped f never decreases, so
// it is a radix heap on the bits of f (R. K. Ahuja, K. Mehlhorn, J. B. Orlin, R. E.
// Tarjan, "Faster Algorithms for the Shortest Path Problem", J. ACM 37(2), 1990);
// weighted A* uses a 4-ary heap. Both pop by f, then the larger g, then the smaller cell,
// so that results are deterministic.
#pragma once

#include "hapf/checked_potential.hpp"
#include "hapf/fields.hpp"
#include "hapf/grid.hpp"
#include "hapf/grid_graph.hpp"
#include "hapf/heuristics.hpp"
#include "hapf/memory.hpp"
#include "hapf/open_list.hpp"
#include "hapf/params.hpp"
#include "hapf/plan_result.hpp"

#include <cstdint>
#include <memory>
#include <optional>

namespace hapf {

class BandedDistanceTransform;

/// The parameters of AStarParams: X(type, name, default, rule, doc) each (params.hpp).
#define HAPF_ASTAR_PARAMS(X)                                                                      \
  HAPF_GRID_GRAPH_PARAMS(X)                                                                       \
  X(double, heuristic_weight, 1.0, rules::finite_at_least_one,                                   \
    ">= 1; above 1, weighted A*: cost at most this times the optimum.")                          \
  X(bool, record_expanded, false, rules::any, "Return the mask of expanded cells.")              \
  X(bool, compute_metrics, true, rules::any,                                                     \
    "Fill the result's metrics (needs the distance transform).")                                 \
  X(std::int64_t, max_expansions, 0, rules::count_limit,                                         \
    "Stop with EXPANSION_LIMIT after this many expansions (0: no limit).")                       \
  X(double, time_limit, 0.0, rules::seconds_limit,                                               \
    "Stop with TIME_LIMIT after this many seconds (0: no limit).")

/// Parameters of the A* search.
struct AStarParams {
  HAPF_DECLARE_PARAMS(AStarParams, HAPF_ASTAR_PARAMS)

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const { validate_params(*this); }
};

/// The outcome of one A* query: the shared core (expansions counted) with the path's cost and length.
struct AStarResult : PlanResult<CellPath> {
  double cost = 0.0;    ///< Path cost under the model; +inf unless REACHED.
  double length = 0.0;  ///< Geometric length in cells; +inf unless REACHED.
};

/// A* on one map and potential, reusing its buffers across queries. Not thread-safe: use one per thread.
class AStarPlanner {
 public:
  /// Views (not copies) of a checked potential with its occupancy and optionally the distance transform, all alive while the planner is.
  explicit AStarPlanner(CheckedPotential potential, const AStarParams& params = {},
                        std::optional<FieldMap> distance = std::nullopt);
  /// The same for a potential not yet checked: each value the search reads is checked (std::invalid_argument naming a bad cell); shapes are checked here.
  AStarPlanner(OccupancyMap occupancy, FieldMap potential, const AStarParams& params = {},
               std::optional<FieldMap> distance = std::nullopt);
  /// Convenience: views of arrays that outlive the planner.
  AStarPlanner(const OccupancyArray& occupancy, const FieldArray& potential,
               const AStarParams& params = {});
  /// A* on `potential` computed from `distance` (the occupancy's transform, alive while the planner is) at each cell the search reads, instead of a field array.
  AStarPlanner(OccupancyMap occupancy, FieldMap distance, const CellPotential& potential,
               const AStarParams& params = {});

  /// The optimal path from start to goal under `heuristic`; throws std::out_of_range when either is off the grid.
  AStarResult plan(const Cell& start, const Cell& goal,
                   const Heuristic& heuristic = Heuristic::grid_distance());

  /// path_metrics of `path` on this planner's map and potential, the distance transform computed once per planner (what compute_metrics gives).
  PathMetrics metrics_of(const CellPath& path);

  /// The current parameters.
  const AStarParams& params() const { return params_; }
  /// Replaces the parameters (validated).
  void set_params(const AStarParams& params);
  /// The distance the potential is computed from becomes final row by row through `gate` as the search reaches the rows (plan_hybrid); nullptr, the default: it is final already.
  void set_row_gate(BandedDistanceTransform* gate) { row_gate_ = gate; }
  /// Rows of the map.
  Index rows() const { return rows_; }
  /// Columns of the map.
  Index cols() const { return cols_; }

 private:
  struct SearchEnd {
    PlanStatus status;  // REACHED, NO_PATH (open list exhausted), EXPANSION_LIMIT or TIME_LIMIT
    std::int64_t expansions;
  };
  template <CostModel Model, typename OpenListType, bool Computed>
  SearchEnd search(const GridGraph& graph, Index start_id, Index goal_id, const BoundHeuristic& h,
                   std::uint32_t open_mark);
  FieldView distance();

  OccupancyMap occupancy_;
  FieldMap potential_;
  std::optional<FieldMap> distance_view_;
  FieldArray distance_owned_;  // Computed on first need when no distance was given.
  // With a computed potential, U at a cell comes from it and the distance, and
  // potential_ (a view of the distance) only gives the shape.
  std::optional<CellPotential> computed_;
  AStarParams params_;
  Index rows_;
  Index cols_;
  BandedDistanceTransform* row_gate_ = nullptr;
  // Search state, a Node per cell. stamp is 2 * generation once the cell is on the open
  // list and 2 * generation + 1 once it is expanded; any other value means "not seen in
  // this query", so the nodes need no clearing between queries. g and from (the move
  // that reached the cell, 1 byte instead of an 8-byte parent index) are valid where
  // seen. Why one array of nodes and not three arrays: a relaxation reads a neighbour's
  // stamp and g and writes all three, and side by side they share a cache line: each
  // of an expansion's three rows of state spans 1 or 2 lines instead of 3 to 6 (g, stamp
  // and move apart), for 16 bytes a cell instead of 13 where the search goes.
  // The nodes come zeroed from zeroed_array, and their pages are committed only where
  // the search goes (astar.cpp says why they may be huge). The open lists are kept
  // between queries too. Why: a search at x4 pushes about a million entries, and open
  // lists built afresh faulted in their pages on every query (13% of a query's time in
  // perf).
  struct Node {
    double g;             // cost from the start, where seen
    std::uint32_t stamp;  // the generation mark above
    std::uint8_t from;    // index into kMoves of the move that reached the cell
  };
  static_assert(sizeof(Node) == 16, "a node is 16 bytes: four to a cache line");
  struct SearchState {
    Block<Node> node;
    std::uint32_t generation = 0;
    RadixHeap radix;
    FourAryHeap four_ary;
  };
  SearchState state_;
  template <typename OpenListType>
  OpenListType& open_list();
  // The search state of a destroyed planner, kept by its thread for the next planner of
  // the same number of cells (astar.cpp says why).
  struct Spare {
    Index cells = 0;
    SearchState state;
  };
  static Spare& spare();

 public:
  /// Cells up to which a destroyed planner's buffers (16 bytes a cell) are kept by its thread for the next planner of that size.
  static constexpr Index kSpareCells = Index{16} << 20;
  AStarPlanner(const AStarPlanner&) = delete;             ///< Not copyable: it owns its buffers.
  AStarPlanner& operator=(const AStarPlanner&) = delete;  ///< Not copyable.
  /// Hands its buffers to its thread's spare (maps up to kSpareCells cells).
  ~AStarPlanner();
};

/// One query on a new planner: the optimal path from start to goal on `potential` under `heuristic`.
AStarResult plan_astar(OccupancyView occupancy, FieldView potential, const Cell& start,
                       const Cell& goal, const AStarParams& params = {},
                       const Heuristic& heuristic = Heuristic::grid_distance());

/// plan_astar with its metrics (when params.compute_metrics) computed on first read, from the map kept as bits (packed beside the search on maps of 1 Mi cells or more, else after it).
AStarResult plan_astar_metrics_on_read(OccupancyView occupancy, FieldView potential, const Cell& start,
                                       const Cell& goal, const AStarParams& params = {},
                                       const Heuristic& heuristic = Heuristic::grid_distance());

}  // namespace hapf
