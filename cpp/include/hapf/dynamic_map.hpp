// A map that changes: an occupancy and its exact Euclidean distance transform, kept
// exact under batches of cell changes by recomputing a window around them.
//
// Algorithm: a windowed exact Felzenszwalb-Huttenlocher recompute, as Nav2's inflation
// layer updates its costs on the bounds of a change grown by the inflation radius
// (nav2_costmap_2d, InflationLayer::updateBounds / updateCosts). Reference: P. F.
// Felzenszwalb and D. P. Huttenlocher, "Distance Transforms of Sampled Functions",
// Theory of Computing 8(19), 2012.
//
// Why it is exact, with a distance cap C and the changed cells inside a box B:
// 1. A cell's distance, where it is at most C, is set by the obstacles within C of it.
// 2. So a cell farther than C (in each axis, a fortiori in distance) from B keeps every
//    obstacle within C that it had: its distance, where at most C, is unchanged, and
//    where above C stays above C.
// 3. Every cell of the window W = B grown by ceil(C) has its obstacles within C inside
//    B grown by 2 ceil(C); the transform of that block gives the same minimum squared
//    distance (an integer) where it is at most C^2, hence the same double, bit for bit.
//    Where the block sees no obstacle within C, its value is above C (or +inf).
// With C = +inf the window is the whole grid: exact everywhere, and a full transform.
// Flips far apart are recomputed in windows of their own (each is exact by the same
// argument, its block read after every flip), as Nav2 updates each layer's bounds.
#pragma once

#include "hapf/grid.hpp"
#include "hapf/plan_result.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace hapf {

/// A box of cells: rows [row0, row1) and columns [col0, col1); empty when either range is.
struct CellBox {
  Index row0 = 0;  ///< First row.
  Index col0 = 0;  ///< First column.
  Index row1 = 0;  ///< One past the last row.
  Index col1 = 0;  ///< One past the last column.
  /// True when the box holds no cell.
  bool empty() const { return row0 >= row1 || col0 >= col1; }
  /// Cells in the box.
  Index size() const { return empty() ? 0 : (row1 - row0) * (col1 - col0); }
  /// The smallest box holding this one and the cell (r, c).
  void include(Index r, Index c);
  /// The smallest box holding this one and `other`.
  void unite(const CellBox& other);
  /// This box grown by `margin` cells on every side, clipped to a rows x cols grid.
  CellBox grown(Index margin, Index rows, Index cols) const;
};

/// (row, col) cells, one per row.
using CellList = CellPath;

/// What one update did.
struct MapUpdate {
  std::int64_t cells_flipped = 0;  ///< Cells whose occupancy changed.
  CellBox recomputed;              ///< The box round the windows whose distances were recomputed (empty when none flipped).
  CellBox changed;                 ///< The bounding box of the cells whose distance changed.
  std::uint64_t version = 0;       ///< The map's version after the update.
};

/// An occupancy and its exact Euclidean distance transform (in cells) under batches of changes.
class DynamicMap {
 public:
  /// Bytes per cell the map keeps: the occupancy (1) and the distance (8). An update's scratch scales with its window.
  static constexpr double kBytesPerCell = 9.0;

  /// The map of `occupancy` (copied), its distances exact up to `distance_cap` cells (> 0, +inf: everywhere); checks the memory limit first.
  explicit DynamicMap(OccupancyView occupancy,
                      double distance_cap = std::numeric_limits<double>::infinity());

  /// Makes `cells` obstacles; every cell is checked first (std::out_of_range names the first off the grid) and nothing changes on a throw.
  MapUpdate set_occupied(const Eigen::Ref<const CellList>& cells);
  /// Makes `cells` free, checked the same way.
  MapUpdate set_free(const Eigen::Ref<const CellList>& cells);
  /// Sets `cells` to obstacles (`occupied`) or free, checked the same way.
  MapUpdate set_cells(const Eigen::Ref<const CellList>& cells, bool occupied);
  /// Makes `occupied` obstacles and `freed` free in one recompute (a cell in both ends free), checked the same way.
  MapUpdate update(const Eigen::Ref<const CellList>& occupied, const Eigen::Ref<const CellList>& freed);

  /// The occupancy, 1 = obstacle.
  const OccupancyArray& occupancy() const { return occupancy_; }
  /// The distance in cells to the nearest obstacle: exact where at most distance_cap, else at least distance_cap.
  const FieldArray& distance() const { return distance_; }
  /// The cap the distances are exact up to.
  double distance_cap() const { return cap_; }
  /// Rows of the map.
  Index rows() const { return occupancy_.rows(); }
  /// Columns of the map.
  Index cols() const { return occupancy_.cols(); }
  /// Updates so far that flipped at least one cell.
  std::uint64_t version() const { return version_; }
  /// The bounding box of every distance change after `version`; the whole grid when that is older than the history kept.
  CellBox changed_since(std::uint64_t version) const;

 private:
  void check_cells(const Eigen::Ref<const CellList>& cells) const;
  // The boxes of flips whose windows are recomputed apart (one, `all`, when they are many or the cap is infinite).
  std::vector<CellBox> cluster_flips(const std::vector<Cell>& flips, const CellBox& all, Index margin) const;

  OccupancyArray occupancy_;
  FieldArray distance_;
  double cap_;
  std::uint64_t version_ = 0;
  std::vector<std::pair<std::uint64_t, CellBox>> history_;  // the last kHistory changes
  FieldArray block_distance_;  // an update's distances, kept for the next one
  static constexpr size_t kHistory = 256;
};

}  // namespace hapf
