// A potential known to be finite and >= 0 on every free cell of its occupancy: the promise
// that makes every edge cost at least its length, on which the searches' heuristics rest
// (heuristics.hpp). It is a type, not a flag: it can only be had by checking, or from the
// field builder's own bound.
#pragma once

#include "hapf/fields.hpp"
#include "hapf/grid.hpp"

namespace hapf {

/// A view of a potential that is finite and >= 0 on every free cell of its occupancy.
class CheckedPotential {
 public:
  /// Checks every free cell; throws std::invalid_argument for a shape mismatch or naming the first bad cell.
  static CheckedPotential check(OccupancyMap occupancy, FieldMap potential);
  /// A field that potential_field() built with `params` on this occupancy: valid by construction when its largest free-cell value is finite, else checked.
  static CheckedPotential built_field(OccupancyMap occupancy, FieldMap field,
                                      const FieldParams& params);
  /// The potential.
  FieldMap view() const { return potential_; }

 private:
  explicit CheckedPotential(FieldMap potential) : potential_(potential) {}
  FieldMap potential_;
};

}  // namespace hapf
