// The costs of ROS Nav2's InflationLayer, from the exact distance transform.
//
// For a cell at distance d (cells) from the nearest obstacle on a map of resolution res
// (metres per cell), with the robot's inscribed radius r and the decay factor k:
//   254 (LETHAL_OBSTACLE)                 on an obstacle (d = 0)
//   253 (INSCRIBED_INFLATED_OBSTACLE)     where d * res <= r
//   int(252 * exp(-k (d * res - r)))      where d * res <= inflation_radius
//   0 (FREE_SPACE)                        beyond
// Reference: Nav2's nav2_costmap_2d InflationLayer::computeCost and its documented
// parameters (inflation_radius 0.55 m, cost_scaling_factor 10.0). Smac Planner 2D plans
// on these costs with the length_weighted model, U = cost / 252 and lambda =
// cost_travel_multiplier, treating costs >= 253 as untraversable.
#pragma once

#include "hapf/grid.hpp"

#include <cstdint>

namespace hapf {

/// Costs as uint8, row-major.
using CostArray = Eigen::Array<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The lethal cost of an obstacle cell.
inline constexpr std::uint8_t kLethalCost = 254;
/// The cost of a cell within the inscribed radius of an obstacle.
inline constexpr std::uint8_t kInscribedCost = 253;

/// Nav2's inflation costs for a distance transform (cells); radii in metres; throws std::invalid_argument on bad parameters.
CostArray nav2_inflation(FieldView distance, double resolution, double inscribed_radius,
                         double inflation_radius = 0.55, double cost_scaling_factor = 10.0);

}  // namespace hapf
