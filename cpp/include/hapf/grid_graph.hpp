// The grid graph every search runs on: 4- or 8-connected moves over free cells, the
// corner rule, the edge cost of each cost model, successors and predecessors. This is the
// only place they live; a search supplies its own order of expansion.
//
// Edge cost from cell a to its neighbour b, with step length L (1 or sqrt 2) and
// lambda = potential_weight:
//   ADDITIVE         L + lambda U(b)                  the paper's C(n, n') = g(n) + U(n') + h(n')
//   LENGTH_WEIGHTED  L (1 + lambda U(b))              ROS Nav2 Smac 2D's form
//   TRAPEZOID        L (1 + lambda (U(a) + U(b)) / 2) scikit-image MCP_Geometric, OMPL
// With U >= 0 and lambda >= 0 every edge costs at least L (heuristics.hpp relies on it).
// Reference: "Hybrid Artificial Potential Field for Path Planning and Obstacle
// Avoidance", section 3.3; N. Sturtevant, "Benchmarks for Grid-Based Pathfinding",
// IEEE TCIAIG 4(2), 2012, for the corner rule.
#pragma once

#include "hapf/compiler_hints.hpp"
#include "hapf/enum_names.hpp"
#include "hapf/grid.hpp"
#include "hapf/params.hpp"

#include <cstdint>
#include <type_traits>

namespace hapf {

/// How the potential enters the edge cost.
enum class CostModel {
  ADDITIVE,         ///< L + lambda U(b).
  LENGTH_WEIGHTED,  ///< L (1 + lambda U(b)).
  TRAPEZOID,        ///< L (1 + lambda (U(a) + U(b)) / 2).
};

/// CostModel names, lower case as Python takes them.
template <>
struct EnumNames<CostModel> {
  static constexpr const char* what = "cost_model";  ///< The parameter name in messages.
  static constexpr std::array<std::pair<CostModel, const char*>, 3> names{{
      {CostModel::ADDITIVE, "additive"},
      {CostModel::LENGTH_WEIGHTED, "length_weighted"},
      {CostModel::TRAPEZOID, "trapezoid"},
  }};  ///< Every cost model with its name.
};

/// The parameters of every search over the grid graph, for its X-macro list (params.hpp).
#define HAPF_GRID_GRAPH_PARAMS(X)                                                                 \
  X(CostModel, cost_model, CostModel::LENGTH_WEIGHTED, rules::any,                               \
    "Edge cost form: 'additive', 'length_weighted' or 'trapezoid'.")                             \
  X(double, potential_weight, 1.0, rules::finite_non_negative,                                   \
    "lambda, the weight of the potential in the edge cost (0: plain shortest paths).")           \
  X(int, connectivity, 8, rules::connectivity, "4 or 8 neighbours.")                             \
  X(bool, corner_cutting, false, rules::any,                                                     \
    "Allow a diagonal step past blocked orthogonal neighbours (off: the MovingAI rule).")

/// sqrt 2, the length of a diagonal step.
inline constexpr double kSqrt2 = 1.41421356237309504880;

/// One move: row and column offsets and the step length in cells.
struct Move {
  int dr;         ///< Row offset.
  int dc;         ///< Column offset.
  double length;  ///< 1 for a straight step, sqrt 2 for a diagonal one.
};

/// The 8 moves, straight ones first: a 4-connected graph uses the first four.
inline constexpr Move kMoves[8] = {{-1, 0, 1.0},    {1, 0, 1.0},      {0, -1, 1.0},
                                   {0, 1, 1.0},     {-1, -1, kSqrt2}, {-1, 1, kSqrt2},
                                   {1, -1, kSqrt2}, {1, 1, kSqrt2}};

/// True for a diagonal move index.
constexpr bool is_diagonal(int move) { return move >= 4; }

/// The cost of a step of `length` from a cell of potential u_from to one of u_to, lambda = potential_weight.
template <CostModel Model>
inline double edge_cost(double length, double lambda, double u_from, double u_to) {
  if constexpr (Model == CostModel::ADDITIVE) {
    return length + lambda * u_to;
  } else if constexpr (Model == CostModel::LENGTH_WEIGHTED) {
    return length * (1.0 + lambda * u_to);
  } else {
    return length * (1.0 + lambda * 0.5 * (u_from + u_to));
  }
}

/// Calls f(std::integral_constant<CostModel, M>{}) for the runtime model M, so that loops compile per model.
template <typename F>
decltype(auto) with_cost_model(CostModel model, F&& f) {
  switch (model) {
    case CostModel::ADDITIVE:
      return f(std::integral_constant<CostModel, CostModel::ADDITIVE>{});
    case CostModel::LENGTH_WEIGHTED:
      return f(std::integral_constant<CostModel, CostModel::LENGTH_WEIGHTED>{});
    case CostModel::TRAPEZOID:
      break;
  }
  return f(std::integral_constant<CostModel, CostModel::TRAPEZOID>{});
}

/// The free cells of an occupancy as a graph; cells are row-major indices, row * cols + col.
class GridGraph {
 public:
  /// A view of `occupancy` (nonzero = obstacle) with 4 or 8 moves; corner_cutting allows a diagonal past blocked orthogonal neighbours.
  GridGraph(OccupancyMap occupancy, int connectivity, bool corner_cutting)
      : occ_(occupancy.data()),
        rows_(occupancy.rows()),
        cols_(occupancy.cols()),
        move_count_(connectivity == 4 ? 4 : 8),
        corner_cutting_(corner_cutting) {}

  /// Rows of the grid.
  Index rows() const { return rows_; }
  /// Columns of the grid.
  Index cols() const { return cols_; }
  /// Moves per cell: 4 or 8.
  int move_count() const { return move_count_; }
  /// The index of a cell.
  Index id(const Cell& cell) const { return cell.row * cols_ + cell.col; }
  /// The occupancy bytes, row-major (nonzero = obstacle).
  const std::uint8_t* occupancy_data() const { return occ_; }
  /// True when the cell with index `id` is free.
  bool is_free(Index id) const { return occ_[id] == 0; }

  /// Calls visit(move, next, next_row, next_col) for every allowed move from the free cell `id` at (row, col).
  template <typename Visit>
  HAPF_ALWAYS_INLINE void for_each_successor(Index id, Index row, Index col, Visit&& visit) const {
    // The members in locals: a visit that stores through a byte pointer could alias
    // them, and locals spare the reload after every store.
    const std::uint8_t* occ = occ_;
    const Index rows = rows_;
    const Index cols = cols_;
    const int move_count = move_count_;
    const bool corner_cutting = corner_cutting_;
    // Only border cells need bounds checks on their neighbours.
    const bool inner = row > 0 && col > 0 && row + 1 < rows && col + 1 < cols;
    // The common case, an inner cell with 8 moves and the corner rule, in the same order.
    // Why apart: the four straight cells are read once, before any visit (whose byte
    // stores could alias the occupancy, so the compiler reloads it after each), and serve
    // both their own moves and the corner rule of the diagonals. Unrolled, each move's
    // offsets are constants.
    if (inner && move_count == 8 && !corner_cutting) {
      const bool straight_free[4] = {occ[id - cols] == 0, occ[id + cols] == 0, occ[id - 1] == 0,
                                     occ[id + 1] == 0};
      HAPF_UNROLL_8
      for (int k = 0; k < 8; ++k) {
        const Move& m = kMoves[k];
        const Index next = id + m.dr * cols + m.dc;
        if (is_diagonal(k)) {
          // The corner rule: both straight cells the diagonal passes must be free.
          if (!straight_free[m.dr < 0 ? 0 : 1] || !straight_free[m.dc < 0 ? 2 : 3] || occ[next] != 0) {
            continue;
          }
        } else if (!straight_free[k]) {
          continue;
        }
        visit(k, next, row + m.dr, col + m.dc);
      }
      return;
    }
    HAPF_UNROLL_8
    for (int k = 0; k < move_count; ++k) {
      const Move& m = kMoves[k];
      const Index nr = row + m.dr;
      const Index nc = col + m.dc;
      if (!inner && (nr < 0 || nr >= rows || nc < 0 || nc >= cols)) continue;
      const Index next = id + m.dr * cols + m.dc;
      if (occ[next] != 0) continue;
      // The corner rule (MovingAI's): both cells the diagonal passes must be free.
      if (is_diagonal(k) && !corner_cutting && (occ[id + m.dr * cols] != 0 || occ[id + m.dc] != 0)) {
        continue;
      }
      visit(k, next, nr, nc);
    }
  }

  /// Calls visit(move, prev, prev_row, prev_col) for every free cell `prev` whose move `move` enters cell `id`.
  /// Why the successors serve: moves come in opposite pairs and the corner rule looks at
  /// the same two cells from either end, so u -> v is allowed exactly when v -> u is.
  template <typename Visit>
  void for_each_predecessor(Index id, Index row, Index col, Visit&& visit) const {
    for_each_successor(id, row, col, [&](int k, Index prev, Index pr, Index pc) {
      visit(opposite(k), prev, pr, pc);
    });
  }

  /// The index of the move opposite to `move`.
  static constexpr int opposite(int move) { return move ^ 1 ^ (is_diagonal(move) ? 2 : 0); }

 private:
  const std::uint8_t* occ_;
  Index rows_;
  Index cols_;
  int move_count_;
  bool corner_cutting_;
};

}  // namespace hapf
