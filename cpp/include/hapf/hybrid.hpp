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

/// The fields and the search of one hybrid plan.
struct HybridResult {
  AStarResult search;         ///< The A* outcome on the chosen field.
  Fields fields;              ///< The fields the search ran on.
  HybridPotential potential;  ///< Which field entered the cost.
};

/// Fields for `goal`, then A* from start to goal on the chosen field; throws on bad input.
HybridResult plan_hybrid(OccupancyView occupancy, const Cell& start, const Cell& goal,
                         const FieldParams& field_params = FieldParams::paper_table2(),
                         const AStarParams& astar_params = {},
                         HybridPotential potential = HybridPotential::TOTAL);

}  // namespace hapf
