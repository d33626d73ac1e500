#include "hapf/grid_ray.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace hapf {

BlockOccupancy::BlockOccupancy(const OccupancyView& occupancy, const GridFrame& frame, Index block) {
  if (block < 1) throw std::invalid_argument("BlockOccupancy: block must be >= 1");
  if (occupancy.rows() != frame.rows || occupancy.cols() != frame.cols) {
    throw std::invalid_argument("BlockOccupancy: the occupancy's shape differs from the frame's");
  }
  const Index brows = (frame.rows + block - 1) / block, bcols = (frame.cols + block - 1) / block;
  coarse_ = {brows, bcols, frame.resolution * static_cast<double>(block), frame.origin_x, frame.origin_y};
  any_.assign(static_cast<size_t>(brows * bcols), 0);
  // Each block row: its `block` cell rows ORed together eight bytes at a time, then one
  // test per block. Why: the pass reads the map once, in words, with no branch per cell.
  std::vector<std::uint8_t> any_row(static_cast<size_t>(frame.cols));
  for (Index br = 0; br < brows; ++br) {
    // Block rows count from the bottom, as the frame's y does.
    const Index r1 = frame.rows - (brows - 1 - br) * block;
    const Index r0 = std::max<Index>(0, r1 - block);
    std::fill(any_row.begin(), any_row.end(), std::uint8_t{0});
    for (Index r = r0; r < r1; ++r) {
      const std::uint8_t* row = occupancy.data() + r * occupancy.outerStride();
      Index c = 0;
      for (; c + 8 <= frame.cols; c += 8) {
        std::uint64_t a, w;
        std::memcpy(&a, any_row.data() + c, 8);
        std::memcpy(&w, row + c, 8);
        a |= w;
        std::memcpy(any_row.data() + c, &a, 8);
      }
      for (; c < frame.cols; ++c) any_row[static_cast<size_t>(c)] |= row[c];
    }
    std::uint8_t* out = any_.data() + br * bcols;
    for (Index bc = 0; bc < bcols; ++bc) {
      const Index c0 = bc * block, c1 = std::min(frame.cols, c0 + block);
      for (Index c = c0; c < c1; ++c) {
        if (any_row[static_cast<size_t>(c)]) {
          out[bc] = 1;
          break;
        }
      }
    }
  }
}

double first_occupied_hit(const OccupancyView& occupancy, const GridFrame& frame,
                          const BlockOccupancy& blocks, double x, double y, double dx, double dy,
                          double max_range) {
  double hit = std::numeric_limits<double>::infinity();
  traverse_grid_ray(blocks.coarse(), x, y, dx, dy, max_range,
                    [&](Index br, Index bc, double t_in, double t_out) {
                      if (!blocks.any(br, bc)) return false;
                      // Within an occupied block, cell by cell from where the ray enters it.
                      const double sx = x + t_in * dx, sy = y + t_in * dy;
                      traverse_grid_ray(frame, sx, sy, dx, dy, t_out - t_in,
                                        [&](Index r, Index c, double t_enter, double) {
                                          if (!occupancy(r, c)) return false;
                                          hit = t_in + t_enter;
                                          return true;
                                        });
                      return hit <= max_range;
                    });
  return hit <= max_range ? hit : std::numeric_limits<double>::infinity();
}

}  // namespace hapf
