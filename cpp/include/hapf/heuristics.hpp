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
// Between two cells, for a search that runs from the goal toward a start (D* Lite,
// replanner.hpp), |G(a) - G(b)| with G the bound above is a lower bound too, but it only
// sees how far each cell is from the goal: two cells at the same distance get 0, though
// every path between them pays about xi D^2 / 2 per cell. The pairwise bound sees the
// angle as well. Every step's potential part is at least lambda xi / 2 times the
// integral of rho^2 along the step, rho = max(D - sqrt 2, 0): each point x of a step
// a -> b lies within sqrt 2 of both ends, so rho(x) <= D_b (and <= D_a). In polar
// coordinates about the goal, with s = rho and r >= s, dl >= sqrt(ds^2 + s^2 dtheta^2),
// so rho^2 dl >= s^2 |dw| for w = s e^{i theta}. W = w^3 / 3 maps that metric onto the
// flat cone of total angle 6 pi, on which the shortest way between radii R_a = s_a^3 / 3
// and R_b at cone angle phi = 3 dtheta (dtheta in [0, pi]) has length |W_a - W_b| when
// phi < pi and R_a + R_b (through the apex) otherwise. That geodesic distance is a metric
// (triangle inequality included, as D* Lite's k_m needs), it equals |G(a) - G(b)| (up to
// c) along a ray from the goal, and it grows at the true rate across rays.
//
// References: P. E. Hart, N. J. Nilsson, B. Raphael, "A Formal Basis for the Heuristic
// Determination of Minimum Cost Paths", IEEE TSSC 4(2), 1968; I. Pohl, "Heuristic search
// viewed as path finding in a graph", Artificial Intelligence 1(3), 1970 (weighted A*).
#pragma once

#include "hapf/compiler_hints.hpp"
#include "hapf/grid.hpp"
#include "hapf/grid_graph.hpp"

#include <algorithm>
#include <cmath>

namespace hapf {

/// The grid distance of absolute offsets (dr, dc): octile for 8 moves, Manhattan for 4.
inline double octile_or_manhattan(double dr, double dc, int connectivity) {
  if (connectivity == 4) return dr + dc;
  const double lo = std::min(dr, dc);
  return (std::max(dr, dc) - lo) + kSqrt2 * lo;
}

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
  HAPF_ALWAYS_INLINE double operator()(Index row, Index col) const {
    const double dr = std::fabs(static_cast<double>(row - goal_.row));
    const double dc = std::fabs(static_cast<double>(col - goal_.col));
    double estimate = octile_or_manhattan(dr, dc, connectivity_);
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

/// The pairwise lower bound on the cost of any path between two cells, a metric (see the header comment); the attractive part vanishes for the grid distance alone.
class PairwiseBound {
 public:
  /// One cell in the bound's flat coordinates: its grid position, W = s^3 e^{3 i theta} and the unit direction from the goal.
  struct Point {
    Index row = 0;     ///< Row.
    Index col = 0;     ///< Column.
    double radius = 0; ///< s^3, s = max(D - sqrt 2, 0).
    double wx = 0;     ///< radius cos(3 theta).
    double wy = 0;     ///< radius sin(3 theta).
    double ux = 0;     ///< cos(theta) (0 at the goal).
    double uy = 0;     ///< sin(theta).
  };

  /// Binds `heuristic` to `goal` under the given connectivity, cost model and potential_weight (lambda).
  PairwiseBound(const Heuristic& heuristic, const Cell& goal, int connectivity, CostModel model,
                double potential_weight)
      : goal_(goal),
        cubic_(potential_weight * heuristic.attractive_gain() /
               (model == CostModel::ADDITIVE ? 6.0 * kSqrt2 : 6.0)),
        connectivity_(connectivity) {}

  /// The point of cell (row, col).
  Point point(Index row, Index col) const {
    Point p;
    p.row = row;
    p.col = col;
    if (cubic_ == 0.0) return p;
    const double dy = static_cast<double>(row - goal_.row);
    const double dx = static_cast<double>(col - goal_.col);
    const double d = std::sqrt(dx * dx + dy * dy);
    const double s = std::max(0.0, d - kSqrt2);
    if (s == 0.0) return p;
    p.ux = dx / d;
    p.uy = dy / d;
    p.radius = s * s * s;
    // (ux + i uy)^3: the angle tripled.
    p.wx = p.radius * (p.ux * p.ux * p.ux - 3.0 * p.ux * p.uy * p.uy);
    p.wy = p.radius * (3.0 * p.ux * p.ux * p.uy - p.uy * p.uy * p.uy);
    return p;
  }

  /// The bound on the cost of any path between the two cells, either way.
  double operator()(const Point& a, const Point& b) const {
    const double grid = octile_or_manhattan(std::fabs(static_cast<double>(a.row - b.row)),
                                            std::fabs(static_cast<double>(a.col - b.col)), connectivity_);
    if (cubic_ == 0.0) return grid;
    // dtheta < pi / 3 (cone angle below pi): the straight segment; otherwise via the apex.
    double cone = a.radius + b.radius;
    if (a.ux * b.ux + a.uy * b.uy > 0.5) {
      const double ex = a.wx - b.wx;
      const double ey = a.wy - b.wy;
      cone = std::sqrt(ex * ex + ey * ey);
    }
    return grid + cubic_ * cone;
  }

 private:
  Cell goal_;
  double cubic_;  // c of the attractive bound, 0 without it
  int connectivity_;
};

}  // namespace hapf
