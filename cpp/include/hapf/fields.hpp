// Artificial potential fields on a grid (the paper's section 3.1).
//
// References: O. Khatib, "Real-time obstacle avoidance for manipulators and mobile
// robots", IJRR 5(1), 1986; "Hybrid Artificial Potential Field for Path Planning and
// Obstacle Avoidance", section 3.1:
//   U_att(x) = 1/2 xi ||x - x_goal||^2                        (cells)
//   U_rep(x) = 1/2 eta (1/rho(x) - 1/rho0)^2  if rho(x) <= rho0, else 0
//   U(x)     = U_att(x) + U_rep(x)
// with rho(x) = d(x) / distance_scale + distance_offset and d(x) the Euclidean
// distance in cells from x to the nearest obstacle (distance_transform.hpp).
#pragma once

#include "hapf/grid.hpp"
#include "hapf/params.hpp"

#include <cmath>
#include <limits>

namespace hapf {

/// The parameters of FieldParams: X(type, name, default, rule, doc) each (params.hpp).
#define HAPF_FIELD_PARAMS(X)                                                                      \
  X(double, attractive_gain, 0.0025, rules::finite_non_negative,                                  \
    "xi: steepness of the attractive bowl U_att = xi r^2 / 2, r the distance to the goal "     \
    "(per cell^2).")                                                                              \
  X(double, repulsive_gain, 1000.0, rules::finite_non_negative,                                   \
    "eta: strength of the repulsive barrier U_rep = eta (1/rho - 1/rho0)^2 / 2.")                 \
  X(double, influence_distance, 20.0, rules::positive_or_inf,                                     \
    "rho0: beyond this rho obstacles do not repel (+inf: they repel everywhere).")                \
  X(double, distance_scale, 1.0, rules::finite_positive,                                          \
    "Divides the obstacle distance in cells: rho = d / distance_scale + distance_offset.")        \
  X(double, distance_offset, 0.0, rules::finite_non_negative,                                     \
    "Added to the scaled distance; 0 makes obstacle cells +inf.")

/// Gains and the obstacle-distance mapping of the potential fields (defaults: the paper's Table 2).
struct FieldParams {
  HAPF_DECLARE_PARAMS(FieldParams, HAPF_FIELD_PARAMS)

  /// The paper's Table 1 (APF): rho0 2, eta 450, xi 0.0025, on rho = d / 100 + 1.
  static FieldParams paper_table1();
  /// The paper's Table 2 (hybrid): rho0 20, eta 1000, xi 0.0025, on rho = d (cells).
  static FieldParams paper_table2();

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const { validate_params(*this); }

  /// rho for an obstacle distance d in cells.
  double rho(double distance) const { return distance / distance_scale + distance_offset; }
};

/// The fields of one map and goal, each grid-shaped.
struct Fields {
  /// Copyable and movable like any value; only the destructor is user-declared.
  Fields() = default;
  Fields(const Fields&) = default;
  Fields(Fields&&) = default;
  Fields& operator=(const Fields&) = default;
  Fields& operator=(Fields&&) = default;
  /// Hands the arrays' buffers to the field pool (field_pool.hpp) for the next call.
  ~Fields();
  FieldArray distance;      ///< Euclidean distance to the nearest obstacle, in cells.
  FieldArray attractive;    ///< U_att.
  FieldArray repulsive;     ///< U_rep; +inf where rho is 0.
  FieldArray total;         ///< U = U_att + U_rep.
  FieldArray gradient_row;  ///< dU/drow, as numpy.gradient computes it.
  FieldArray gradient_col;  ///< dU/dcol, as numpy.gradient computes it.
  Cell goal;                ///< The goal the attractive field pulls to.
  FieldParams params;       ///< The parameters the fields were built with.
};

/// U at one cell from its obstacle distance, with potential_field()'s arithmetic: bit for bit its value there.
class CellPotential {
 public:
  /// The field for `goal` under `params` (validated), with U_att when `attractive`, else U_rep alone.
  CellPotential(const Cell& goal, const FieldParams& params, bool attractive = true);

  /// U at (row, col), whose distance to the nearest obstacle is `distance` cells.
  double operator()(double distance, Index row, Index col) const {
    // The cases and the order of operations of potential_field's rows (fields.cpp).
    const double rho = power_of_two_ ? distance * inverse_scale_ + offset_
                                     : distance / scale_ + offset_;
    double rep;
    if (half_eta_ == 0.0) {
      rep = rho == 0.0 ? kInfinity : 0.0;
    } else {
      const double excess = unbounded_ ? 1.0 / rho : (rho0_ - rho) / (rho * rho0_);
      rep = rho == 0.0 ? kInfinity : (rho < rho0_ ? (half_eta_ * excess) * excess : 0.0);
    }
    if (!attractive_) return rep;
    const double dr = static_cast<double>(row - goal_.row);
    const double dc = static_cast<double>(col - goal_.col);
    return half_xi_ * (dc * dc + dr * dr) + rep;
  }

  /// The goal the attractive part pulls to.
  const Cell& goal() const { return goal_; }
  /// The parameters of the field.
  const FieldParams& params() const { return params_; }
  /// True when U_att is included.
  bool attractive() const { return attractive_; }

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  FieldParams params_;
  Cell goal_;
  bool attractive_;
  bool power_of_two_;  // distance_scale = 2^k with 1 / scale normal: d / s == d * (1 / s)
  bool unbounded_;     // rho0 = +inf
  double scale_, inverse_scale_, offset_, rho0_, half_xi_, half_eta_;
};

/// U_rep for an obstacle distance d in cells.
double repulsive_potential(double distance, const FieldParams& params);

/// Distance transform, fields and gradient for `goal`; throws on bad parameters or a goal off the grid.
Fields compute_fields(OccupancyView occupancy, const Cell& goal, const FieldParams& params = {});

/// The fields for a distance transform that is already known (`distance` is moved in).
Fields fields_from_distance(FieldArray distance, const Cell& goal, const FieldParams& params = {});

/// One potential from a known distance transform in a single pass: U_att + U_rep, or U_rep alone when `attractive` is false.
FieldArray potential_field(FieldView distance, const Cell& goal, const FieldParams& params,
                           bool attractive = true);

/// The same field written into `out`, which must have the distance's shape.
void potential_field_into(FieldView distance, const Cell& goal, const FieldParams& params,
                          bool attractive, Eigen::Ref<FieldArray> out);

/// U_rep and U over the box in one pass, written into full-size `repulsive` and `total`.
void potential_fields_box(FieldView distance, const Cell& goal, const FieldParams& params,
                          Index row0, Index col0, Index row1, Index col1,
                          Eigen::Ref<FieldArray> repulsive, Eigen::Ref<FieldArray> total);

/// Gradient of `field` along rows and columns: central differences inside, one-sided at the border, 0 along an axis of length 1.
void gradient(FieldView field, Eigen::Ref<FieldArray> d_row, Eigen::Ref<FieldArray> d_col);

}  // namespace hapf
