// How a planner run ended: one outcome type for every planner (OMPL's single PlannerStatus
// is the model). Outcomes are statuses; misuse of an API is an exception.
#pragma once

#include "hapf/enum_names.hpp"

namespace hapf {

/// How a planner run ended.
enum class PlanStatus {
  REACHED,          ///< The goal was reached (optimally, for the searches' cost models).
  NO_PATH,          ///< The goal cannot be reached from the start.
  START_BLOCKED,    ///< The start cell is an obstacle.
  GOAL_BLOCKED,     ///< The goal cell is an obstacle.
  LOCAL_MINIMUM,    ///< The descent's gradient vanished away from the goal.
  OSCILLATION,      ///< No net progress: the descent circled within a small radius.
  COLLISION,        ///< The next step would enter an obstacle cell or leave the grid.
  MAX_ITERATIONS,   ///< The step budget ran out first.
  EXPANSION_LIMIT,  ///< The expansion budget ran out first.
  TIME_LIMIT,       ///< The time budget ran out first.
  START_IN_INFLATION,  ///< The start cell is free, but within the robot's radius of an obstacle.
  GOAL_IN_INFLATION,   ///< The goal cell is free, but within the robot's radius of an obstacle.
};

/// PlanStatus names, upper case as Python shows them.
template <>
struct EnumNames<PlanStatus> {
  static constexpr const char* what = "status";  ///< The parameter name in messages.
  static constexpr std::array<std::pair<PlanStatus, const char*>, 12> names{{
      {PlanStatus::REACHED, "REACHED"},
      {PlanStatus::NO_PATH, "NO_PATH"},
      {PlanStatus::START_BLOCKED, "START_BLOCKED"},
      {PlanStatus::GOAL_BLOCKED, "GOAL_BLOCKED"},
      {PlanStatus::LOCAL_MINIMUM, "LOCAL_MINIMUM"},
      {PlanStatus::OSCILLATION, "OSCILLATION"},
      {PlanStatus::COLLISION, "COLLISION"},
      {PlanStatus::MAX_ITERATIONS, "MAX_ITERATIONS"},
      {PlanStatus::EXPANSION_LIMIT, "EXPANSION_LIMIT"},
      {PlanStatus::TIME_LIMIT, "TIME_LIMIT"},
      {PlanStatus::START_IN_INFLATION, "START_IN_INFLATION"},
      {PlanStatus::GOAL_IN_INFLATION, "GOAL_IN_INFLATION"},
  }};  ///< Every status with its name.
};

}  // namespace hapf
