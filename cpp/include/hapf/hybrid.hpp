// The paper's hybrid: potential fields (section 3.1) and A* on them (section 3.3,
// Algorithm 2) of "Hybrid Artificial Potential Field for Path Planning and Obstacle
// Avoidance".
#pragma once

#include "hapf/astar.hpp"
#include "hapf/fields.hpp"

#include <memory>
#include <mutex>

namespace hapf {

/// Which field enters the A* cost.
enum class HybridPotential {
  TOTAL,      ///< U = U_att + U_rep, as the paper's section 3.3 says.
  REPULSIVE,  ///< U_rep alone: clearance without the pull toward the goal, which A*'s heuristic already provides.
};

/// HybridPotential names, lower case as Python takes them.
template <>
struct EnumNames<HybridPotential> {
  static constexpr const char* what = "potential";  ///< The parameter name in messages.
  static constexpr std::array<std::pair<HybridPotential, const char*>, 2> names{{
      {HybridPotential::TOTAL, "total"},
      {HybridPotential::REPULSIVE, "repulsive"},
  }};  ///< Every choice with its name.
};

/// The search of one hybrid plan (the A* result), the distance transform it ran on and, on demand, its field.
struct HybridResult : AStarResult {
  /// Copyable and movable like any value; only the destructor is user-declared.
  HybridResult() = default;
  HybridResult(const HybridResult&) = default;
  HybridResult(HybridResult&&) = default;
  HybridResult& operator=(const HybridResult&) = default;
  HybridResult& operator=(HybridResult&&) = default;
  /// Hands the fields' buffers to the field pool (field_pool.hpp) for the next plan.
  ~HybridResult();
  FieldArray distance;       ///< The distance transform, in cells.
  FieldParams field_params;  ///< The parameters of the field.
  Cell goal;                 ///< The goal the field was built for.
  HybridPotential potential = HybridPotential::TOTAL;  ///< Which field entered the cost.

  /// The field that entered the cost, potential_field(distance, goal, field_params, potential == TOTAL): built from `distance` on the first call (thread-safe), then kept and shared by copies.
  const FieldArray& potential_field() const;

 private:
  // Why lazy: the search computes U at the cells it reads (about 1 in 150 at x8), so the
  // whole field, a pass over the grid, is built only for a caller that asks for it.
  struct LazyField {
    std::once_flag once;
    FieldArray field;
  };
  std::shared_ptr<LazyField> field_ = std::make_shared<LazyField>();
};

/// The distance transform and A* on the chosen field for `goal`, computed where the search reads it (no other array is built); throws on bad input.
HybridResult plan_hybrid(OccupancyView occupancy, const Cell& start, const Cell& goal,
                         const FieldParams& field_params = FieldParams::paper_table2(),
                         const AStarParams& astar_params = {},
                         HybridPotential potential = HybridPotential::TOTAL);

}  // namespace hapf
