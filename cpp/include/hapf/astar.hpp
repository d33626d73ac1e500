// A* over grid cells on a potential-weighted cost (the paper's Algorithm 2).
//
// References: P. E. Hart, N. J. Nilsson, B. Raphael, "A Formal Basis for the Heuristic
// Determination of Minimum Cost Paths", IEEE TSSC 4(2), 1968;
// ../shared/paper/hybrid-apf-paper.md, section 3.3 and Algorithm 2.
//
// Edge cost from cell a to its neighbour b, with step length L (1 or sqrt 2) and
// weight lambda = potential_weight:
//   ADDITIVE         L + lambda U(b)                  the paper's C(n, n') = g(n) + U(n') + h(n')
//   LENGTH_WEIGHTED  L (1 + lambda U(b))              ROS Nav2 Smac 2D's form
//   TRAPEZOID        L (1 + lambda (U(a) + U(b)) / 2) scikit-image MCP_Geometric, OMPL
// With U >= 0 and lambda >= 0, every edge costs at least L, so the octile distance
// (Manhattan for 4-connectivity) never overestimates and is consistent: the first
// expansion of the goal is optimal for the chosen model. heuristic_weight w > 1
// (weighted A*) returns a path of cost at most w times the optimum, usually faster.
//
// When the caller knows more (the hybrid on the total field, where U >= U_att =
// xi D^2 / 2 with D the Euclidean distance to the goal), plan() takes that attractive
// gain and adds c max(D - sqrt 2, 0)^3 to the octile distance. It stays consistent: for
// a step a -> b of length L <= sqrt 2, x = max(D_a - sqrt 2, 0) > y = max(D_b - sqrt 2, 0)
// gives x - y <= L and x <= D_b, so c (x^3 - y^3) <= 3 c L x^2. The step's potential part
// is at least L lambda xi x^2 / 2 (length_weighted: U(b) >= xi x^2 / 2; trapezoid: U(a)
// and U(b) both are), or lambda xi x^2 / 2 (additive). Hence c = lambda xi / 6, and
// lambda xi / (6 sqrt 2) for additive. Far from the goal the attractive part dominates
// the cost, so the bound cuts the expansions by orders of magnitude.
//
// The open list: with every heuristic above at weight 1 (consistent) the popped f never
// decreases, so it is a radix heap on the bits of f (R. K. Ahuja, K. Mehlhorn, J. B.
// Orlin, R. E. Tarjan, "Faster Algorithms for the Shortest Path Problem", J. ACM 37(2),
// 1990); weighted A* uses a 4-ary heap. Both pop by f, then the larger g, then the
// smaller cell, so that results are deterministic.
#pragma once

#include "hapf/grid.hpp"
#include "hapf/path_metrics.hpp"

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <optional>
#include <vector>

namespace hapf {

/// How the potential enters the edge cost.
enum class CostModel {
  ADDITIVE,         ///< L + lambda U(b).
  LENGTH_WEIGHTED,  ///< L (1 + lambda U(b)).
  TRAPEZOID,        ///< L (1 + lambda (U(a) + U(b)) / 2).
};

/// How an A* query ended.
enum class AStarStatus {
  REACHED,        ///< An optimal path (for the cost model) was found.
  NO_PATH,        ///< The goal cannot be reached from the start.
  START_BLOCKED,  ///< The start cell is an obstacle.
  GOAL_BLOCKED,   ///< The goal cell is an obstacle.
  EXPANSION_LIMIT,  ///< max_expansions cells were expanded without reaching the goal.
  TIME_LIMIT,       ///< time_limit seconds passed without reaching the goal.
};

/// Name of a status, as Python shows it.
const char* to_string(AStarStatus status);
/// Name of a cost model, lower case, as Python takes it ("additive", ...).
const char* to_string(CostModel model);
/// The cost model named `name`; throws std::invalid_argument for an unknown name.
CostModel cost_model_from_string(const std::string& name);

/// Parameters of the A* search.
struct AStarParams {
  CostModel cost_model = CostModel::LENGTH_WEIGHTED;  ///< Edge cost form.
  double potential_weight = 1.0;                      ///< lambda, finite and >= 0.
  int connectivity = 8;                               ///< 4 or 8 neighbours.
  bool corner_cutting = false;  ///< Allow a diagonal step past blocked orthogonal neighbours.
  double heuristic_weight = 1.0;  ///< w >= 1; above 1, weighted A* (cost <= w * optimum).
  bool record_expanded = false;   ///< Return the mask of expanded cells.
  bool compute_metrics = true;    ///< Fill AStarResult::metrics (needs the distance transform).
  std::int64_t max_expansions = 0;  ///< Stop with EXPANSION_LIMIT after this many expansions (0: no limit).
  double time_limit = 0.0;          ///< Stop with TIME_LIMIT after this many seconds (0: no limit).

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const;
};

/// A path of cells, N x 2 (row, col).
using CellPath = Eigen::Matrix<std::int64_t, Eigen::Dynamic, 2, Eigen::RowMajor>;

/// The outcome of one A* query.
struct AStarResult {
  AStarStatus status = AStarStatus::NO_PATH;  ///< Why the search ended.
  CellPath path;                              ///< Start to goal; empty unless REACHED.
  double cost = 0.0;                          ///< Path cost under the model; +inf unless REACHED.
  double length = 0.0;                        ///< Geometric length in cells; +inf unless REACHED.
  Index expansions = 0;                       ///< Cells taken off the open list and expanded.
  OccupancyArray expanded;                    ///< 1 where a cell was expanded, when recorded.
  PathMetrics metrics;                        ///< Measures of `path`, when computed.
};

/// A* on one map and potential, reusing its buffers across queries. Not thread-safe: use one per thread.
class AStarPlanner {
 public:
  /// Views (not copies) of occupancy, potential and optionally the distance transform, all alive while the planner is.
  /// check_potential = false skips the O(N) check of the potential, for callers that built it themselves (plan_hybrid).
  AStarPlanner(OccupancyMap occupancy, FieldMap potential, const AStarParams& params = {},
               std::optional<FieldMap> distance = std::nullopt, bool check_potential = true);
  /// Convenience: views of arrays that outlive the planner.
  AStarPlanner(const OccupancyArray& occupancy, const FieldArray& potential,
               const AStarParams& params = {});

  /// The optimal path from start to goal; throws std::out_of_range when either is off the grid.
  /// attractive_gain > 0 promises potential(x) >= 1/2 attractive_gain |x - goal|^2 on free
  /// cells (true of a total field built for this goal) and tightens the heuristic.
  AStarResult plan(const Cell& start, const Cell& goal, double attractive_gain = 0.0);

  /// The current parameters.
  const AStarParams& params() const { return params_; }
  /// Replaces the parameters (validated).
  void set_params(const AStarParams& params);
  /// Rows of the map.
  Index rows() const { return rows_; }
  /// Columns of the map.
  Index cols() const { return cols_; }

 private:
  struct Move {
    int dr;
    int dc;
    double length;
  };
  struct Heuristic {
    double weight;  // heuristic_weight
    double cubic;   // c of the attractive bound, 0 without it
    int connectivity;
  };
  static double heuristic(const Heuristic& h, Index row, Index col, const Cell& goal);
  static const Move* kMoves();
  // REACHED, NO_PATH (open list exhausted), EXPANSION_LIMIT or TIME_LIMIT.
  template <CostModel Model, typename OpenListType>
  AStarStatus search(Index start_id, Index goal_id, const Cell& goal, const Heuristic& h, double lambda,
              std::uint32_t open_mark, AStarResult& result);
  FieldView distance();

  OccupancyMap occupancy_;
  FieldMap potential_;
  std::optional<FieldMap> distance_view_;
  FieldArray distance_owned_;  // Computed on first need when no distance was given.
  AStarParams params_;
  Index rows_;
  Index cols_;
  // Search state. stamp_[i] is 2 * generation_ once cell i is on the open list and
  // 2 * generation_ + 1 once it is expanded; any other value means "not seen in this
  // query", so buffers need no clearing between queries. g_ and from_ (the move that
  // reached the cell, 1 byte instead of an 8-byte parent index) are valid where seen.
  // g_ and from_ are left uninitialised and stamp_ comes from calloc: the pages of a
  // large map are then only touched where the search goes.
  struct FreeDeleter {
    void operator()(void* p) const { std::free(p); }
  };
  std::unique_ptr<double[]> g_;
  std::unique_ptr<std::uint8_t[]> from_;
  std::unique_ptr<std::uint32_t[], FreeDeleter> stamp_;
  std::uint32_t generation_ = 0;
};

/// One query on a new planner: the optimal path from start to goal on `potential` (attractive_gain as in AStarPlanner::plan).
AStarResult plan_astar(OccupancyView occupancy, FieldView potential, const Cell& start,
                       const Cell& goal, const AStarParams& params = {},
                       double attractive_gain = 0.0);

}  // namespace hapf
