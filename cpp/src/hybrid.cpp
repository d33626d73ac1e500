#include "hapf/hybrid.hpp"

#include "hapf/distance_transform.hpp"
#include "hapf/field_pool.hpp"
#include "hapf/heuristics.hpp"
#include "hapf/memory.hpp"
#include "hapf/parallel.hpp"

#include <utility>

namespace hapf {

HybridResult::~HybridResult() {
  // Moved-from results hold empty arrays, which the pool ignores.
  recycle_field(distance);
  if (field_ && field_.use_count() == 1) recycle_field(field_->field);
}

const FieldArray& HybridResult::potential_field() const {
  static const FieldArray kNone;
  if (!field_) return kNone;  // a moved-from result
  std::call_once(field_->once, [this] {
    if (distance.size() == 0) return;
    require_memory(distance.rows(), distance.cols(), 8.0, "HybridResult.potential_field");
    FieldArray field = pooled_field(distance.rows(), distance.cols());
    potential_field_into(distance, goal, field_params, potential == HybridPotential::TOTAL, field);
    field_->field = std::move(field);
  });
  return field_->field;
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
  // Distance, EDT scratch, the A* state (astar.hpp) and the field if it is asked for.
  require_memory(occupancy.rows(), occupancy.cols(), 8 + 8 + 4 + 13, "plan_hybrid");
  // Algorithm 2, lines 1-4: the distance transform (into a buffer from the pool). The
  // field is not built: the search computes U where it reads it, from the distance, with
  // the field's own arithmetic (CellPotential), so the costs are the field's bit for bit.
  FieldArray distance = pooled_field(occupancy.rows(), occupancy.cols());
  const bool total = potential == HybridPotential::TOTAL;
  const Heuristic heuristic = total ? Heuristic::attractive_bound(field_params.attractive_gain)
                                    : Heuristic::grid_distance();
  OccupancyArray occ_storage;
  const OccupancyMap occ = packed_view(occupancy, occ_storage);
  const FieldMap distance_map(distance.data(), distance.rows(), distance.cols());
  const CellPotential cell_potential(goal, field_params, total);
  HybridResult result;
  if (BandedDistanceTransform::runs_in_parallel(occupancy)) {
    // The search overlaps the transform: it makes each row final as it reaches it (on
    // its own thread unless a pool thread got there first), while a pool thread computes
    // the bands from the goal's toward the start's, then those beyond the goal, then
    // those beyond the start; both finish the rest. Why: the search is a third of a plan
    // at x8 and ran on one core while the other idled. Why from the goal: the search
    // reaches the bands between start and goal last near the goal, so both threads run
    // out of bands at about the same time (started from the band farthest from the start,
    // the pool thread worked outside the search's rows and the search waited on its own
    // bands). The metrics read the whole transform, so they come after it.
    BandedDistanceTransform bands(occupancy, distance);
    AStarParams search_params = astar_params;
    search_params.compute_metrics = false;
    AStarPlanner planner(occ, distance_map, cell_potential, search_params);
    planner.set_row_gate(&bands);
    run_both(
        [&] {
          static_cast<AStarResult&>(result) = planner.plan(start, goal, heuristic);
          bands.complete(start.row);
        },
        [&] { bands.complete_from(goal.row, start.row); });
    planner.set_row_gate(nullptr);
    if (astar_params.compute_metrics && result.status == PlanStatus::REACHED) {
      result.metrics = planner.metrics_of(result.path);
    }
  } else {
    distance_transform_into(occupancy, distance);
    // Lines 5-16: A* on the field, the distance transform reused for the metrics. On the
    // total field the attractive part bounds the cost to go (heuristics.hpp).
    AStarPlanner planner(occ, distance_map, cell_potential, astar_params);
    static_cast<AStarResult&>(result) = planner.plan(start, goal, heuristic);
  }
  result.distance = std::move(distance);
  result.field_params = field_params;
  result.goal = goal;
  result.potential = potential;
  return result;
}

}  // namespace hapf
