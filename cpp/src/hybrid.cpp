#include "hapf/hybrid.hpp"

#include "hapf/distance_transform.hpp"
#include "hapf/memory.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace hapf {

const char* to_string(HybridPotential potential) {
  return potential == HybridPotential::TOTAL ? "total" : "repulsive";
}

HybridPotential hybrid_potential_from_string(const std::string& name) {
  if (name == "total") return HybridPotential::TOTAL;
  if (name == "repulsive") return HybridPotential::REPULSIVE;
  throw std::invalid_argument("potential must be 'total' or 'repulsive', got '" + name + "'");
}

HybridResult plan_hybrid(OccupancyView occupancy, const Cell& start, const Cell& goal,
                         const FieldParams& field_params, const AStarParams& astar_params,
                         HybridPotential potential) {
  // Checked before any work so that bad input costs nothing.
  astar_params.validate();
  field_params.validate();
  require_non_empty(occupancy.rows(), occupancy.cols(), "occupancy");
  require_in_bounds(occupancy.rows(), occupancy.cols(), start, "start");
  require_in_bounds(occupancy.rows(), occupancy.cols(), goal, "goal");
  // Distance, field, EDT scratch and the A* state (astar.hpp), at most.
  require_memory(occupancy.rows(), occupancy.cols(), 8 + 8 + 4 + 13, "plan_hybrid");
  HybridResult result;
  result.field_params = field_params;
  result.goal = goal;
  result.potential = potential;
  // Algorithm 2, lines 1-4: the distance transform and the one field the cost needs.
  // Why not compute_fields: its six arrays would triple the memory of a large map.
  result.distance = distance_transform(occupancy);
  const bool total = potential == HybridPotential::TOTAL;
  result.potential_field = potential_field(result.distance, goal, field_params, total);
  // Lines 5-16: A* on the field, the distance transform reused for the metrics. On the
  // total field the attractive part bounds the cost to go (astar.hpp).
  // The field is >= 0 by construction, and on free cells (d >= 1) it is at most
  // U_rep(1) + U_att(far corner): if that bound is finite, the planner's O(N) check of
  // the potential is redundant. Only absurd parameters (overflow) need it.
  const double rows = static_cast<double>(occupancy.rows());
  const double cols = static_cast<double>(occupancy.cols());
  const double worst = repulsive_potential(1.0, field_params) +
                       0.5 * field_params.attractive_gain * (rows * rows + cols * cols);
  const bool check_potential = !std::isfinite(worst);
  OccupancyArray occ_storage;
  const FieldArray& u = result.potential_field;
  AStarPlanner planner(packed_view(occupancy, occ_storage), FieldMap(u.data(), u.rows(), u.cols()),
                       astar_params,
                       FieldMap(result.distance.data(), result.distance.rows(), result.distance.cols()),
                       check_potential);
  result.search = planner.plan(start, goal, total ? field_params.attractive_gain : 0.0);
  return result;
}

}  // namespace hapf
