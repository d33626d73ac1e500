#include "hapf/hybrid.hpp"

#include "hapf/checked_potential.hpp"
#include "hapf/field_pool.hpp"
#include "hapf/heuristics.hpp"
#include "hapf/memory.hpp"

#include <utility>

namespace hapf {

HybridResult::~HybridResult() {
  // Moved-from results hold empty arrays, which the pool ignores.
  recycle_field(distance);
  recycle_field(potential_field);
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
  // Algorithm 2, lines 1-4: the distance transform and the one field the cost needs.
  // Why not compute_fields: its six arrays would triple the memory of a large map.
  // Both from the field pool, the field fused into the transform's last pass.
  const bool total = potential == HybridPotential::TOTAL;
  DistanceAndField fields = distance_and_potential(occupancy, goal, field_params, total);
  FieldArray& distance = fields.distance;
  FieldArray& field = fields.field;
  // Lines 5-16: A* on the field, the distance transform reused for the metrics. The
  // field builder's own bound stands in for the O(N) check of the potential, and on the
  // total field the attractive part bounds the cost to go (heuristics.hpp).
  OccupancyArray occ_storage;
  const OccupancyMap occ = packed_view(occupancy, occ_storage);
  const FieldMap u(field.data(), field.rows(), field.cols());
  AStarPlanner planner(CheckedPotential::built_field(occ, u, field_params), astar_params,
                       FieldMap(distance.data(), distance.rows(), distance.cols()));
  const Heuristic heuristic = total ? Heuristic::attractive_bound(field_params.attractive_gain)
                                    : Heuristic::grid_distance();
  HybridResult result;
  static_cast<AStarResult&>(result) = planner.plan(start, goal, heuristic);
  result.distance = std::move(distance);
  result.potential_field = std::move(field);
  result.field_params = field_params;
  result.goal = goal;
  result.potential = potential;
  return result;
}

}  // namespace hapf
