#include "hapf/nav2_costs.hpp"

#include "hapf/memory.hpp"
#include "hapf/parallel.hpp"

#include <algorithm>
#include <cmath>

namespace hapf {

CostArray nav2_inflation(FieldView distance, double resolution, double inscribed_radius,
                         double inflation_radius, double cost_scaling_factor) {
  if (!(std::isfinite(resolution) && resolution > 0.0)) {
    throw_invalid("resolution", "finite and > 0", resolution);
  }
  if (!(std::isfinite(inscribed_radius) && inscribed_radius >= 0.0)) {
    throw_invalid("inscribed_radius", "finite and >= 0", inscribed_radius);
  }
  if (!(inflation_radius >= 0.0)) throw_invalid("inflation_radius", ">= 0 (or +inf)", inflation_radius);
  if (!(std::isfinite(cost_scaling_factor) && cost_scaling_factor >= 0.0)) {
    throw_invalid("cost_scaling_factor", "finite and >= 0", cost_scaling_factor);
  }
  require_non_empty(distance.rows(), distance.cols(), "distance");
  require_memory(distance.rows(), distance.cols(), 1.0, "nav2_inflation");
  CostArray cost(distance.rows(), distance.cols());
  const Index cols = distance.cols();
  parallel_for(distance.rows(), std::max<Index>(1, (Index{1} << 15) / cols), [&](Index r0, Index r1) {
    for (Index r = r0; r < r1; ++r) {
      for (Index c = 0; c < cols; ++c) {
        const double d = distance(r, c);
        const double metres = d * resolution;
        std::uint8_t v = 0;
        if (d == 0.0) {
          v = kLethalCost;
        } else if (metres <= inscribed_radius) {
          v = kInscribedCost;
        } else if (metres <= inflation_radius) {
          // Nav2: (INSCRIBED_INFLATED_OBSTACLE - 1) * exp(-k (d res - r)), truncated.
          v = static_cast<std::uint8_t>(252.0 * std::exp(-cost_scaling_factor * (metres - inscribed_radius)));
        }
        cost(r, c) = v;
      }
    }
  });
  return cost;
}

}  // namespace hapf
