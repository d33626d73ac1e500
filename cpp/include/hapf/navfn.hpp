// A navigation-function planner: the cost-to-goal field over the grid graph, then a
// descent of it from the start.
//
// Step 1 computes g(x), the least cost from cell x to the goal, by Dijkstra from the goal
// over the grid graph's predecessors (grid_graph.hpp), under any cost model: relaxing a
// predecessor u of v sets g(u) = g(v) + c(u -> v). Why Dijkstra and not NavFn's Eikonal
// (fast-marching) update: it is exact on the very graph and edge costs that A* searches,
// so the field is a true navigation function of that graph. Every free cell that can
// reach the goal has a neighbour with a lower g (the next cell of its optimal path), so
// the field has no local minimum but the goal, and descending it cannot be trapped.
//
// Step 2 descends the field from the start:
//   NEIGHBOUR: to the neighbour v minimising c(u -> v) + g(v), which equals g(u): an
//              optimal path, of the cost A* finds;
//   GRADIENT:  NavFn's descent: steps of gradient_step cells along -grad g, interpolated
//              bilinearly between cell centres; where a cell of the interpolation is not
//              finite (beside an obstacle) or a step would not descend, NavFn's fallback
//              moves to the lowest neighbour.
// References: E. W. Dijkstra, "A note on two problems in connexion with graphs",
// Numerische Mathematik 1, 1959; J.-C. Latombe, "Robot Motion Planning" (1991), ch. 7
// (navigation functions); K. Konolige, "A Gradient Method for Realtime Robot Control",
// IROS 2000, and ROS NavFn's gradient path with its lowest-neighbour fallback.
#pragma once

#include "hapf/grid_graph.hpp"
#include "hapf/params.hpp"
#include "hapf/plan_result.hpp"

namespace hapf {

/// How the path descends the cost-to-goal field.
enum class NavfnDescent {
  NEIGHBOUR,  ///< Cell to cell, each step to the neighbour of least step cost plus field: optimal.
  GRADIENT,   ///< NavFn's interpolated gradient, with the lowest-neighbour fallback.
};

/// NavfnDescent names, lower case as Python takes them.
template <>
struct EnumNames<NavfnDescent> {
  static constexpr const char* what = "descent";  ///< The parameter name in messages.
  static constexpr std::array<std::pair<NavfnDescent, const char*>, 2> names{{
      {NavfnDescent::NEIGHBOUR, "neighbour"},
      {NavfnDescent::GRADIENT, "gradient"},
  }};  ///< Every descent with its name.
};

/// The parameters of NavfnParams: X(type, name, default, rule, doc) each (params.hpp).
#define HAPF_NAVFN_PARAMS(X)                                                                      \
  HAPF_GRID_GRAPH_PARAMS(X)                                                                       \
  X(NavfnDescent, descent, NavfnDescent::NEIGHBOUR, rules::any,                                  \
    "'neighbour' (optimal, cell to cell) or 'gradient' (NavFn's interpolated descent).")         \
  X(double, gradient_step, 0.5, rules::finite_positive,                                          \
    "Step length in cells of the gradient descent.")                                             \
  X(std::int64_t, max_expansions, 0, rules::count_limit,                                         \
    "Stop with EXPANSION_LIMIT after this many field expansions (0: no limit).")                 \
  X(double, time_limit, 0.0, rules::seconds_limit,                                               \
    "Stop with TIME_LIMIT after this many seconds (0: no limit).")                               \
  X(bool, compute_metrics, true, rules::any,                                                     \
    "Fill the result's metrics (needs the distance transform).")

/// Parameters of the navigation-function planner.
struct NavfnParams {
  HAPF_DECLARE_PARAMS(NavfnParams, HAPF_NAVFN_PARAMS)

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const { validate_params(*this); }
};

/// The outcome of one navfn plan: the core (field expansions and descent steps counted), the cost and the field.
struct NavfnResult : PlanResult<PathArray> {
  /// Copyable and movable like any value; only the destructor is user-declared.
  NavfnResult() = default;
  NavfnResult(const NavfnResult&) = default;
  NavfnResult(NavfnResult&&) = default;
  NavfnResult& operator=(const NavfnResult&) = default;
  NavfnResult& operator=(NavfnResult&&) = default;
  /// Hands the field's buffer to the field pool (field_pool.hpp) for the next call.
  ~NavfnResult();
  double cost = 0.0;       ///< g(start): the optimal cost to the goal; +inf unless REACHED.
  double length = 0.0;     ///< Geometric length of the path in cells; +inf unless REACHED.
  FieldArray cost_to_goal; ///< g over the grid, +inf where the goal cannot be reached (for plots).
};

/// The cost-to-goal field of `potential` for `goal`, then its descent from `start`; throws on bad input.
NavfnResult plan_navfn(OccupancyView occupancy, FieldView potential, const Cell& start,
                       const Cell& goal, const NavfnParams& params = {});

/// plan_navfn with the metrics, when asked for, computed on their first read (deferred_metrics.hpp): the same values, no distance transform for a caller that never reads them.
NavfnResult plan_navfn_metrics_on_read(OccupancyView occupancy, FieldView potential, const Cell& start,
                                       const Cell& goal, const NavfnParams& params = {});

}  // namespace hapf
