// The paper's hybrid: potential fields (section 3.1) and A* on them (section 3.3, Algorithm 2).
#pragma once

#include "hapf/astar.hpp"
#include "hapf/fields.hpp"

namespace hapf {

/// Which field enters the A* cost.
enum class HybridPotential {
  TOTAL,      ///< U = U_att + U_rep, as the paper's section 3.3 says.
  REPULSIVE,  ///< U_rep alone: clearance without the pull toward the goal, which A*'s heuristic already provides.
};

/// Name of a potential choice, lower case, as Python takes it ("total", "repulsive").
const char* to_string(HybridPotential potential);
/// The potential choice named `name`; throws std::invalid_argument for an unknown name.
HybridPotential hybrid_potential_from_string(const std::string& name);

/// The search of one hybrid plan and the two fields it needed.
struct HybridResult {
  AStarResult search;          ///< The A* outcome on the chosen field.
  FieldArray distance;         ///< The distance transform, in cells.
  FieldArray potential_field;  ///< The field that entered the cost.
  FieldParams field_params;    ///< The parameters of the field.
  Cell goal;                   ///< The goal the field was built for.
  HybridPotential potential;   ///< Which field entered the cost.
};

/// The distance transform, the chosen field for `goal` and A* on it (no other array is built); throws on bad input.
HybridResult plan_hybrid(OccupancyView occupancy, const Cell& start, const Cell& goal,
                         const FieldParams& field_params = FieldParams::paper_table2(),
                         const AStarParams& astar_params = {},
                         HybridPotential potential = HybridPotential::TOTAL);

}  // namespace hapf
