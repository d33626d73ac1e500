// Lower bounds on the cost to go of a grid search (grid_graph.hpp).
//
// Every edge costs at least its length, so the grid distance (octile for 8-connected
// moves, Manhattan for 4) never overestimates and is consistent: the first expansion of
// the goal is optimal. A heuristic weight w > 1 (weighted A*) returns a path of cost at
// most w times the optimum.
//
// The attractive bound, for a potential the caller promises to be at least
// U_att = xi D^2 / 2 on free cells (D the Euclidean distance to the goal; true of the
// total field built for this goal), adds c max(D - sqrt 2, 0)^3 to the grid distance. It
// stays consistent: for a step a -> b of length L <= sqrt 2, x = max(D_a - sqrt 2, 0) >
// y = max(D_b - sqrt 2, 0) gives x - y <= L and x <= D_b, so c (x^3 - y^3) <= 3 c L x^2.
// The step's potential part is at least L lambda xi x^2 / 2 (length_weighted: U(b) >=
// xi x^2 / 2; trapezoid: U(a) and U(b) both are), or lambda xi x^2 / 2 (additive). Hence
// c = lambda xi / 6, and lambda xi / (6 sqrt 2) for additive. Far from the goal the
// attractive part dominates the cost, so the bound cuts the expansions by orders of
// magnitude.
//
// References: P. E. Hart, N. J. Nilsson, B. Raphael, "A Formal Basis for the Heuristic
// Determination of Minimum Cost Paths", IEEE TSSC 4(2), 1968; I. Pohl, "Heuristic search
// viewed as path finding in a graph", Artificial Intelligence 1(3), 1970 (weighted A*).
#pragma once

#include "hapf/grid.hpp"
#include "hapf/grid_graph.hpp"

#include <algorithm>
#include <cmath>

namespace hapf {

/// The heuristic handed to a search: what the caller knows of the potential beyond U >= 0.
class Heuristic {
 public:
  /// The grid distance alone: octile, or Manhattan when 4-connected. Consistent for every potential >= 0.
  static Heuristic grid_distance() { return Heuristic(0.0); }
  /// The grid distance plus the attractive bound, for a potential >= attractive_gain |x - goal|^2 / 2 on free cells; throws std::invalid_argument unless the gain is finite and >= 0.
  static Heuristic attractive_bound(double attractive_gain);
  /// xi of the attractive bound; 0 for the grid distance alone.
  double attractive_gain() const { return attractive_gain_; }

 private:
  explicit Heuristic(double attractive_gain) : attractive_gain_(attractive_gain) {}
  double attractive_gain_;
};

/// A heuristic bound to one query: the goal, the moves, the cost model and both weights.
class BoundHeuristic {
 public:
  /// Binds `heuristic` to `goal` under the given connectivity, cost model, potential_weight (lambda) and heuristic_weight (w).
  BoundHeuristic(const Heuristic& heuristic, const Cell& goal, int connectivity, CostModel model,
                 double potential_weight, double heuristic_weight)
      : goal_(goal),
        weight_(heuristic_weight),
        cubic_(potential_weight * heuristic.attractive_gain() /
               (model == CostModel::ADDITIVE ? 6.0 * kSqrt2 : 6.0)),
        connectivity_(connectivity) {}

  /// The estimate of the cost from (row, col) to the goal.
  double operator()(Index row, Index col) const {
    const double dr = std::fabs(static_cast<double>(row - goal_.row));
    const double dc = std::fabs(static_cast<double>(col - goal_.col));
    double estimate = 0.0;
    if (connectivity_ == 4) {
      estimate = dr + dc;
    } else {
      const double lo = std::min(dr, dc);
      estimate = (std::max(dr, dc) - lo) + kSqrt2 * lo;
    }
    if (cubic_ > 0.0) {
      const double x = std::max(0.0, std::sqrt(dr * dr + dc * dc) - kSqrt2);
      estimate += cubic_ * x * x * x;
    }
    return weight_ * estimate;
  }

  /// True when the estimate is consistent (weight 1): popped f values then never decrease.
  bool consistent() const { return weight_ == 1.0; }

 private:
  Cell goal_;
  double weight_;
  double cubic_;  // c of the attractive bound, 0 without it
  int connectivity_;
};

}  // namespace hapf
