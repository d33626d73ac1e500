// The configuration space of a disc robot on a grid: the cells whose distance to an
// obstacle is at most a threshold (the robot's radius in cells plus a margin for the
// rasterisation), kept up to date where a map's distances changed.
#pragma once

#include "hapf/dynamic_map.hpp"
#include "hapf/grid.hpp"

namespace hapf {

/// 1 where distance <= threshold (cells).
OccupancyArray configuration_space(const FieldView& distance, double threshold);

/// Brings `cspace` (rows x cols, 1 where distance <= threshold) up to date within `box`,
/// and lists the cells it turned on and off, row by row. std::invalid_argument when the
/// shapes differ or the box leaves the grid.
void follow_configuration_space(const FieldView& distance, double threshold, const CellBox& box,
                                Eigen::Ref<OccupancyArray> cspace, CellList& on, CellList& off);

}  // namespace hapf
