#include "hapf/configuration_space.hpp"

#include <stdexcept>
#include <vector>

namespace hapf {

OccupancyArray configuration_space(const FieldView& distance, double threshold) {
  return (distance <= threshold).cast<std::uint8_t>();
}

void follow_configuration_space(const FieldView& distance, double threshold, const CellBox& box,
                                Eigen::Ref<OccupancyArray> cspace, CellList& on, CellList& off) {
  if (distance.rows() != cspace.rows() || distance.cols() != cspace.cols()) {
    throw std::invalid_argument("follow_configuration_space: distance and cspace differ in shape");
  }
  if (box.row0 < 0 || box.col0 < 0 || box.row1 > distance.rows() || box.col1 > distance.cols()) {
    throw std::invalid_argument("follow_configuration_space: the box leaves the grid");
  }
  std::vector<Cell> turned_on, turned_off;
  for (Index r = box.row0; r < box.row1; ++r) {
    for (Index c = box.col0; c < box.col1; ++c) {
      const std::uint8_t now = distance(r, c) <= threshold ? 1 : 0;
      if (now == (cspace(r, c) != 0)) continue;
      cspace(r, c) = now;
      (now ? turned_on : turned_off).push_back({r, c});
    }
  }
  const auto fill = [](const std::vector<Cell>& cells, CellList& out) {
    out.resize(static_cast<Index>(cells.size()), 2);
    for (size_t k = 0; k < cells.size(); ++k) {
      out(static_cast<Index>(k), 0) = cells[k].row;
      out(static_cast<Index>(k), 1) = cells[k].col;
    }
  };
  fill(turned_on, on);
  fill(turned_off, off);
}

}  // namespace hapf
