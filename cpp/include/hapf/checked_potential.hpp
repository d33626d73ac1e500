// A potential known to be finite and >= 0 on every free cell of its occupancy: the promise
// that makes every edge cost at least its length, on which the searches' heuristics rest
// (heuristics.hpp). It is a type, not a flag: it can only be had by checking, or from the
// field builder's own bound.
#pragma once

#include "hapf/fields.hpp"
#include "hapf/grid.hpp"

namespace hapf {

/// Views of an occupancy and of a potential that is finite and >= 0 on every free cell of it.
class CheckedPotential {
 public:
  /// Checks every free cell; throws std::invalid_argument for an empty map, a shape mismatch or naming the first bad cell.
  static CheckedPotential check(OccupancyMap occupancy, FieldMap potential);
  /// A field that potential_field() built with `params` on this occupancy: valid by construction when its largest free-cell value is finite, else checked.
  static CheckedPotential built_field(OccupancyMap occupancy, FieldMap field,
                                      const FieldParams& params);
  /// The occupancy the potential was checked on.
  OccupancyMap occupancy() const { return occupancy_; }
  /// The potential.
  FieldMap view() const { return potential_; }
  /// A finite upper bound of the potential on free cells: their largest value after check(), the builder's bound after built_field().
  double free_bound() const { return free_bound_; }

 private:
  CheckedPotential(OccupancyMap occupancy, FieldMap potential, double free_bound)
      : occupancy_(occupancy), potential_(potential), free_bound_(free_bound) {}
  OccupancyMap occupancy_;
  FieldMap potential_;
  double free_bound_;
};

}  // namespace hapf
