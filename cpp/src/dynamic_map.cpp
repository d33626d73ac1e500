#include "hapf/dynamic_map.hpp"

#include "hapf/distance_transform.hpp"
#include "hapf/memory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hapf {

void CellBox::include(Index r, Index c) {
  if (empty()) {
    *this = {r, c, r + 1, c + 1};
    return;
  }
  row0 = std::min(row0, r);
  col0 = std::min(col0, c);
  row1 = std::max(row1, r + 1);
  col1 = std::max(col1, c + 1);
}

void CellBox::unite(const CellBox& other) {
  if (other.empty()) return;
  if (empty()) {
    *this = other;
    return;
  }
  row0 = std::min(row0, other.row0);
  col0 = std::min(col0, other.col0);
  row1 = std::max(row1, other.row1);
  col1 = std::max(col1, other.col1);
}

CellBox CellBox::grown(Index margin, Index rows, Index cols) const {
  if (empty()) return *this;
  return {std::max<Index>(0, row0 - margin), std::max<Index>(0, col0 - margin),
          std::min(rows, row1 + margin), std::min(cols, col1 + margin)};
}

DynamicMap::DynamicMap(OccupancyView occupancy, double distance_cap) : cap_(distance_cap) {
  require_non_empty(occupancy.rows(), occupancy.cols(), "occupancy");
  if (!(distance_cap > 0.0)) throw_invalid("distance_cap", "> 0 (or +inf)", distance_cap);
  require_memory(occupancy.rows(), occupancy.cols(), kBytesPerCell + kDistanceBytesPerCell,
                 "DynamicMap");
  occupancy_ = (occupancy.array() != 0).cast<std::uint8_t>();
  distance_ = distance_transform(occupancy_);
}

void DynamicMap::check_cells(const Eigen::Ref<const CellList>& cells) const {
  for (Index i = 0; i < cells.rows(); ++i) {
    const Cell cell{static_cast<Index>(cells(i, 0)), static_cast<Index>(cells(i, 1))};
    if (!in_bounds(rows(), cols(), cell)) {
      require_in_bounds(rows(), cols(), cell, ("cells[" + std::to_string(i) + "]").c_str());
    }
  }
}

MapUpdate DynamicMap::set_occupied(const Eigen::Ref<const CellList>& cells) {
  return update(cells, CellList(0, 2));
}

MapUpdate DynamicMap::set_free(const Eigen::Ref<const CellList>& cells) {
  return update(CellList(0, 2), cells);
}

MapUpdate DynamicMap::set_cells(const Eigen::Ref<const CellList>& cells, bool occupied) {
  return occupied ? set_occupied(cells) : set_free(cells);
}

std::vector<CellBox> DynamicMap::cluster_flips(const std::vector<Cell>& flips, const CellBox& all,
                                               Index margin) const {
  // 1. The flips' boxes in tiles of at least 16 cells (and of the cap): a handful of
  //    boxes however many cells flipped.
  const Index tile = std::max<Index>(16, margin);
  const Index tile_rows = (rows() + tile - 1) / tile, tile_cols = (cols() + tile - 1) / tile;
  if (margin >= std::max(rows(), cols()) || tile_rows * tile_cols > 4096) return {all};
  std::vector<CellBox> tiles(static_cast<size_t>(tile_rows * tile_cols));
  for (const Cell& f : flips) tiles[static_cast<size_t>((f.row / tile) * tile_cols + f.col / tile)].include(f.row, f.col);
  std::vector<CellBox> boxes;
  for (const CellBox& b : tiles) {
    if (!b.empty()) boxes.push_back(b);
  }
  if (boxes.size() > 64) return {all};  // a change all over: one window is as cheap
  // 2. Boxes whose windows would meet are merged, until none do: no cell is recomputed
  //    twice, and each window is no larger than its flips' box grown by the cap.
  const auto meet = [margin](const CellBox& a, const CellBox& b) {
    return a.row0 < b.row1 + 2 * margin && b.row0 < a.row1 + 2 * margin &&
           a.col0 < b.col1 + 2 * margin && b.col0 < a.col1 + 2 * margin;
  };
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t i = 0; i < boxes.size() && !merged; ++i) {
      for (size_t j = i + 1; j < boxes.size(); ++j) {
        if (meet(boxes[i], boxes[j])) {
          boxes[i].unite(boxes[j]);
          boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
          break;
        }
      }
    }
  }
  return boxes;
}

MapUpdate DynamicMap::update(const Eigen::Ref<const CellList>& occupied,
                             const Eigen::Ref<const CellList>& freed) {
  // Step 1: every cell is checked, and the box of those that would flip found, before
  // anything changes: a bad cell or too little memory leaves the map as it was. A cell
  // in both lists ends free (the frees are applied last).
  check_cells(occupied);
  check_cells(freed);
  CellBox flipped;
  std::vector<Cell> flips;
  for (Index i = 0; i < occupied.rows(); ++i) {
    if (occupancy_(occupied(i, 0), occupied(i, 1)) == 0) {
      flipped.include(occupied(i, 0), occupied(i, 1));
      flips.push_back({occupied(i, 0), occupied(i, 1)});
    }
  }
  for (Index i = 0; i < freed.rows(); ++i) {
    if (occupancy_(freed(i, 0), freed(i, 1)) != 0) {
      flipped.include(freed(i, 0), freed(i, 1));
      flips.push_back({freed(i, 0), freed(i, 1)});
    }
  }
  MapUpdate update;
  if (flipped.empty()) {
    update.version = version_;
    return update;
  }
  // Step 2: the windows W whose distances may change below the cap, and the blocks that
  // hold every obstacle within the cap of each (the header's argument). With no cap, one
  // window, the whole grid. Flips far apart (people scattered over a room) get windows
  // of their own: each window's transform reads the occupancy after every flip, so it is
  // exact on its own, and two small windows cost less than the box round both.
  const Index margin = std::isinf(cap_) ? std::max(rows(), cols())
                                        : static_cast<Index>(std::ceil(cap_));
  const std::vector<CellBox> clusters = cluster_flips(flips, flipped, margin);
  for (const CellBox& c : clusters) {
    const CellBox block = c.grown(2 * margin, rows(), cols());
    // The block's transform (8 bytes a cell at most) and the transform's scratch.
    require_memory(block.row1 - block.row0, block.col1 - block.col0, kDistanceBytesPerCell,
                   "DynamicMap update");
  }
  const OccupancyArray before = occupancy_.block(flipped.row0, flipped.col0,
                                                 flipped.row1 - flipped.row0,
                                                 flipped.col1 - flipped.col0);
  for (Index i = 0; i < occupied.rows(); ++i) occupancy_(occupied(i, 0), occupied(i, 1)) = 1;
  for (Index i = 0; i < freed.rows(); ++i) occupancy_(freed(i, 0), freed(i, 1)) = 0;
  update.cells_flipped = (occupancy_.block(flipped.row0, flipped.col0, flipped.row1 - flipped.row0,
                                           flipped.col1 - flipped.col0) != before).count();
  if (update.cells_flipped == 0) {  // only cells listed both ways, back where they were
    update.version = version_;
    return update;
  }
  // Step 3: each block's exact transform, written into its W. A value above the cap that
  // replaces one above the cap is left as it was: both are only promised to be >= cap,
  // and skipping them keeps the reported change to where the distance really moved.
  // The block is read in place (a strided view), and its distances go into a buffer kept
  // between updates. Why kept: a fresh multi-MB buffer costs a page fault per 4 KiB, as
  // much as the transform of the block itself. Only W's rows need the row pass; the
  // column pass needs the whole block.
  CellBox changed, recomputed;
  for (const CellBox& c : clusters) {
    const CellBox window = c.grown(margin, rows(), cols());
    const CellBox block = c.grown(2 * margin, rows(), cols());
    const Index block_rows = block.row1 - block.row0;
    const Index block_cols = block.col1 - block.col0;
    const OccupancyView sub = occupancy_.block(block.row0, block.col0, block_rows, block_cols);
    block_distance_.resize(window.row1 - window.row0, block_cols);
    distance_transform_rows_into(sub, window.row0 - block.row0, window.row1 - block.row0,
                                 block_distance_);
    const FieldArray& d = block_distance_;
    for (Index r = window.row0; r < window.row1; ++r) {
      const double* from = &d(r - window.row0, window.col0 - block.col0);
      double* to = &distance_(r, 0);
      for (Index col = window.col0; col < window.col1; ++col) {
        const double now = from[col - window.col0];
        const double was = to[col];
        if (now == was || (now > cap_ && was > cap_)) continue;
        to[col] = now;
        changed.include(r, col);
      }
    }
    recomputed.unite(window);
  }
  // Step 4: the version and the history that changed_since() reads.
  ++version_;
  history_.emplace_back(version_, changed);
  if (history_.size() > kHistory) history_.erase(history_.begin());
  update.recomputed = recomputed;
  update.changed = changed;
  update.version = version_;
  return update;
}

CellBox DynamicMap::changed_since(std::uint64_t version) const {
  CellBox out;
  if (version >= version_) return out;
  // Forgotten updates: everything may have changed.
  if (history_.empty() || history_.front().first > version + 1) return {0, 0, rows(), cols()};
  for (const auto& [v, box] : history_) {
    if (v > version) out.unite(box);
  }
  return out;
}

}  // namespace hapf
