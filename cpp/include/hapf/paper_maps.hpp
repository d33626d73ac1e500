// The maps of the paper ("Hybrid Artificial Potential Field for Path Planning and Obstacle Avoidance", section 4), built in.
#pragma once

#include "hapf/grid.hpp"

namespace hapf {

/// A paper map with its start and goal.
struct PaperMap {
  int number = 0;  ///< The paper's map number.
  GridMap grid;    ///< 400 x 600 occupancy, resolution 1.
  Cell start;      ///< The paper's start, (row, col).
  Cell goal;       ///< The paper's goal, (row, col).
};

/// Paper map `number` (1 or 2); throws std::invalid_argument for any other number.
PaperMap paper_map(int number);

/// Marks the cells of an axis-aligned rectangle, inclusive 0-based ranges clipped to the grid.
void add_rectangle(OccupancyArray& occupancy, Index row0, Index row1, Index col0, Index col1);

/// Marks the cells (r, c) with (r - row)^2 + (c - col)^2 < radius^2, clipped to the grid.
void add_disc(OccupancyArray& occupancy, Index row, Index col, Index radius);

}  // namespace hapf
