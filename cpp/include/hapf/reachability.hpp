// The cells a search could reach: a flood fill from the start over the grid graph
// (grid_graph.hpp), with the same moves and corner rule as the planners.
#pragma once

#include "hapf/grid.hpp"

namespace hapf {

/// 1 for every free cell reachable from `start` (4 or 8 moves, corner rule), else 0; all 0 when the start is an obstacle; throws std::out_of_range off the grid.
OccupancyArray reachable_cells(OccupancyView occupancy, const Cell& start, int connectivity = 8,
                               bool corner_cutting = false);

}  // namespace hapf
