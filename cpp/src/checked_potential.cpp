#include "hapf/checked_potential.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hapf {

CheckedPotential CheckedPotential::check(OccupancyMap occupancy, FieldMap potential) {
  const Index rows = occupancy.rows();
  const Index cols = occupancy.cols();
  require_non_empty(rows, cols, "occupancy");
  if (potential.rows() != rows || potential.cols() != cols) {
    throw std::invalid_argument("potential shape (" + std::to_string(potential.rows()) + ", " +
                                std::to_string(potential.cols()) + ") differs from occupancy shape (" +
                                std::to_string(rows) + ", " + std::to_string(cols) + ")");
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // A branch-free pass over the rows, then a search for the culprit only if one failed.
  // The same pass takes the largest free value (the bound a Dijkstra's open list needs,
  // navfn.cpp), so that no caller reads the field again for it.
  const auto bad = [&](Index r) {
    return ((occupancy.row(r) == 0) && !((potential.row(r) >= 0.0) && (potential.row(r) < kInf)))
        .any();
  };
  double largest = 0.0;
  for (Index r = 0; r < rows; ++r) {
    if (!bad(r)) {
      largest = std::max(largest, (occupancy.row(r) == 0).select(potential.row(r), 0.0).maxCoeff());
      continue;
    }
    for (Index c = 0; c < cols; ++c) {
      const double u = potential(r, c);
      if (occupancy(r, c) == 0 && !(std::isfinite(u) && u >= 0.0)) {
        std::ostringstream msg;
        msg << "potential must be finite and >= 0 on free cells, got " << u << " at (" << r
            << ", " << c << ")";
        throw std::invalid_argument(msg.str());
      }
    }
  }
  return CheckedPotential(occupancy, potential, largest);
}

CheckedPotential CheckedPotential::built_field(OccupancyMap occupancy, FieldMap field,
                                               const FieldParams& params) {
  // The field is >= 0 by construction, and on free cells (d >= 1) it is at most
  // U_rep(1) + U_att(far corner): if that bound is finite the O(N) check is redundant.
  // Only absurd parameters (overflow) need it.
  const double rows = static_cast<double>(occupancy.rows());
  const double cols = static_cast<double>(occupancy.cols());
  const double worst =
      repulsive_potential(1.0, params) + 0.5 * params.attractive_gain * (rows * rows + cols * cols);
  if (std::isfinite(worst) && occupancy.size() > 0 && field.rows() == occupancy.rows() &&
      field.cols() == occupancy.cols()) {
    return CheckedPotential(occupancy, field, worst);
  }
  return check(occupancy, field);
}

}  // namespace hapf
