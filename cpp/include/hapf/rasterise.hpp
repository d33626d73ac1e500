// The one disc rasteriser: the cells of a grid whose centres lie within a radius of a
// point, in cells ((row, col), real-valued centre), clipped to the grid.
//
// Two boundary rules are in use, each pinned by the results that depend on it: the
// paper's maps and the trap suite draw their discs with the centre-distance strictly
// below the radius (Boundary::Exclusive: the shipped map files and the paper's figures
// were made so), and the simulator's moving obstacles cover the cells whose centres lie
// on the circle too (Boundary::Inclusive: conservative for the robot's map).
#pragma once

#include "hapf/dynamic_map.hpp"
#include "hapf/grid.hpp"

namespace hapf {

/// Whether a cell whose centre lies exactly at the radius belongs to the disc.
enum class Boundary : std::uint8_t { Exclusive, Inclusive };

/// The cells of a rows x cols grid in the disc, row by row. std::invalid_argument on a
/// non-finite centre or a radius not finite and > 0.
CellList disc_cells(double row, double col, double radius, Index rows, Index cols, Boundary boundary);

/// Sets the disc's cells of `occupancy` to 1 (checked as disc_cells).
void fill_disc(Eigen::Ref<OccupancyArray> occupancy, double row, double col, double radius,
               Boundary boundary);

}  // namespace hapf
