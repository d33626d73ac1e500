// Grid maps and the one grid convention of hapf.
//
// Convention (stated once, used everywhere): arrays are row-major; a cell is
// addressed (row, col) with row 0 the first row of the array (an image's top row);
// distances are in cells unless a name says metres. World coordinates are the ROS map
// frame (REP 103, map_server, Nav2's Costmap2D): x grows along the columns, y grows
// upward, and the origin is the world position of the lower-left corner of the bottom
// row's first cell. The bottom row is the last row, so the centre of cell (row, col) is
//   (x, y) = (origin_x + (col + 0.5) * resolution, origin_y + (rows - row - 0.5) * resolution).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace hapf {

using Index = Eigen::Index;

/// Occupancy array: row-major, nonzero = obstacle.
using OccupancyArray = Eigen::Array<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
/// Scalar field over a grid (distances, potentials, gradients), row-major.
using FieldArray = Eigen::Array<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
/// Read-only, zero-copy view of a contiguous row-major occupancy array.
using OccupancyView = Eigen::Ref<const OccupancyArray>;
/// Read-only, zero-copy view of a contiguous row-major field.
using FieldView = Eigen::Ref<const FieldArray>;

/// A grid cell addressed (row, col).
struct Cell {
  Index row = 0;  ///< Row index, 0 = first array row.
  Index col = 0;  ///< Column index, 0 = first array column.
  /// Cells are equal when both indices are.
  friend bool operator==(const Cell& a, const Cell& b) { return a.row == b.row && a.col == b.col; }
  /// Negation of ==.
  friend bool operator!=(const Cell& a, const Cell& b) { return !(a == b); }
};

/// Read-only view of an occupancy whose owner outlives the view.
using OccupancyMap = Eigen::Map<const OccupancyArray>;
/// Read-only view of a field whose owner outlives the view.
using FieldMap = Eigen::Map<const FieldArray>;

/// A plain view of `view`'s data, or of a copy made into `storage` when its rows are not packed.
OccupancyMap packed_view(OccupancyView view, OccupancyArray& storage);
/// A plain view of `view`'s data, or of a copy made into `storage` when its rows are not packed.
FieldMap packed_view(FieldView view, FieldArray& storage);

/// True when `cell` lies on a rows x cols grid.
inline bool in_bounds(Index rows, Index cols, const Cell& cell) {
  return cell.row >= 0 && cell.row < rows && cell.col >= 0 && cell.col < cols;
}

/// Throws std::out_of_range naming `what` unless `cell` lies on a rows x cols grid.
void require_in_bounds(Index rows, Index cols, const Cell& cell, const char* what);

/// Throws std::invalid_argument "<name> must be <rule>, got <value>".
[[noreturn]] void throw_invalid(const char* name, const char* rule, double value);

/// Throws std::invalid_argument naming `what` when the array has no cells.
void require_non_empty(Index rows, Index cols, const char* what);

/// A point in world coordinates (metres, the ROS map frame): x along columns, y upward.
struct WorldPoint {
  double x = 0.0;  ///< Metres along the column axis.
  double y = 0.0;  ///< Metres upward, from the bottom row toward row 0.
};

/// The placement of a rows x cols grid in the world, and the one conversion between
/// world (x, y) and real-valued (row, col) cell coordinates (a cell's centre at integers).
struct GridFrame {
  Index rows = 0;          ///< Rows.
  Index cols = 0;          ///< Columns.
  double resolution = 1;   ///< Metres per cell.
  double origin_x = 0;     ///< World x of the lower-left corner.
  double origin_y = 0;     ///< World y of the lower-left corner.
  /// The real-valued column of world x.
  double col_of(double x) const { return (x - origin_x) / resolution - 0.5; }
  /// The real-valued row of world y (row 0 at the top).
  double row_of(double y) const { return static_cast<double>(rows) - (y - origin_y) / resolution - 0.5; }
  /// The world (x, y) of cell (row, col)'s centre, with no check.
  WorldPoint centre(Index row, Index col) const {
    return {origin_x + (static_cast<double>(col) + 0.5) * resolution,
            origin_y + (static_cast<double>(rows - row) - 0.5) * resolution};
  }
  /// The cell holding world (x, y) (floor, as Costmap2D::worldToMap); off the grid when
  /// the point is, with no check.
  Cell cell_of(double x, double y) const {
    return {rows - 1 - static_cast<Index>(std::floor((y - origin_y) / resolution)),
            static_cast<Index>(std::floor((x - origin_x) / resolution))};
  }
  /// The cell whose centre is nearest world (x, y), clamped to the grid (a point off the
  /// grid gives the nearest border cell): where a field is read at a point.
  Cell nearest_cell(double x, double y) const {
    return {std::clamp<Index>(static_cast<Index>(std::nearbyint(row_of(y))), 0, rows - 1),
            std::clamp<Index>(static_cast<Index>(std::nearbyint(col_of(x))), 0, cols - 1)};
  }
  /// Cells from world (x, y) to the grid's outer edge, the nearest side; negative off the
  /// grid.
  double edge_distance(double x, double y) const {
    const double c = (x - origin_x) / resolution, r = (y - origin_y) / resolution;
    return std::min({c, static_cast<double>(cols) - c, r, static_cast<double>(rows) - r});
  }
};

/// The obstacle distance (cells) a motion check reads at world (x, y): `distance` at the
/// nearest cell, and no more than the cells to the grid's edge. Why the edge: the world's
/// truth takes the map's edge for a wall (footprint_clearance_to_grid), so what a check
/// finds clear must lie inside it; a clamped read alone finds the border cell's distance
/// beyond the grid.
inline double distance_within_grid(const FieldView& distance, const GridFrame& g, double x,
                                   double y) {
  const Cell c = g.nearest_cell(x, y);
  return std::min(distance(c.row, c.col), g.edge_distance(x, y));
}

/// An occupancy grid with its placement in the world.
class GridMap {
 public:
  /// Takes the occupancy (nonzero = obstacle, stored as 0/1); resolution in metres per cell; origin the lower-left corner; unknown (nonzero = unknown, empty: all known) of the same shape.
  explicit GridMap(OccupancyArray occupancy, double resolution = 1.0, double origin_x = 0.0,
                   double origin_y = 0.0, OccupancyArray unknown = {});

  /// Number of rows.
  Index rows() const { return occupancy_.rows(); }
  /// Number of columns.
  Index cols() const { return occupancy_.cols(); }
  /// Number of cells.
  Index size() const { return occupancy_.size(); }
  /// The occupancy, 0 = free and 1 = obstacle.
  const OccupancyArray& occupancy() const { return occupancy_; }
  /// Metres per cell.
  double resolution() const { return resolution_; }
  /// World x of the lower-left corner (the bottom row's first cell).
  double origin_x() const { return origin_x_; }
  /// World y of the lower-left corner (the bottom row's first cell).
  double origin_y() const { return origin_y_; }
  /// The grid's placement (and its conversion between world and cell coordinates).
  GridFrame frame() const { return {rows(), cols(), resolution_, origin_x_, origin_y_}; }
  /// 1 where a cell is unknown (0/1), or empty when every cell is known.
  const OccupancyArray& unknown() const { return unknown_; }

  /// True when the cell lies on the grid.
  bool in_bounds(const Cell& cell) const { return hapf::in_bounds(rows(), cols(), cell); }
  /// True when the cell lies on the grid and is not an obstacle.
  bool is_free(const Cell& cell) const {
    return in_bounds(cell) && occupancy_(cell.row, cell.col) == 0;
  }
  /// Number of free cells.
  Index free_count() const;

  /// Centre of a cell in world coordinates; throws std::out_of_range off the grid.
  WorldPoint cell_to_world(const Cell& cell) const;
  /// World (x, y) of real-valued (row, col) cell coordinates, N x 2 (a cell's centre at integer coordinates); no bounds check.
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> cells_to_world(
      const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>>& cells) const;
  /// Real-valued (row, col) cell coordinates of world (x, y) points, N x 2 (the inverse of cells_to_world: a cell's centre at integer coordinates); no bounds check.
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> world_to_cells(
      const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>>& points) const;
  /// Cell containing a world point (floor, as Costmap2D::worldToMap); throws std::out_of_range off the grid, invalid_argument on NaN.
  Cell world_to_cell(const WorldPoint& point) const;

 private:
  OccupancyArray occupancy_;
  double resolution_;
  double origin_x_;
  double origin_y_;
  OccupancyArray unknown_;
};

}  // namespace hapf
