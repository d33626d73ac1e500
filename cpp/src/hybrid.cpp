#include "hapf/hybrid.hpp"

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
  astar_params.validate();
  require_non_empty(occupancy.rows(), occupancy.cols(), "occupancy");
  require_in_bounds(occupancy.rows(), occupancy.cols(), start, "start");
  // Algorithm 2, lines 1-4: the fields and their sum.
  HybridResult result{{}, compute_fields(occupancy, goal, field_params), potential};
  const Fields& f = result.fields;
  const FieldArray& u = potential == HybridPotential::TOTAL ? f.total : f.repulsive;
  OccupancyArray occ_storage;
  // Lines 5-16: A* on the potential, with the distance transform reused for the metrics.
  AStarPlanner planner(packed_view(occupancy, occ_storage), FieldMap(u.data(), u.rows(), u.cols()),
                       astar_params,
                       FieldMap(f.distance.data(), f.distance.rows(), f.distance.cols()));
  result.search = planner.plan(start, goal);
  return result;
}

}  // namespace hapf
