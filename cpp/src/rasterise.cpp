#include "hapf/rasterise.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace hapf {
namespace {

// Calls cell(r, c) for each cell of the disc, row by row.
template <typename Cell>
void for_disc(double row, double col, double radius, Index rows, Index cols, Boundary boundary,
              Cell&& cell) {
  if (!std::isfinite(row) || !std::isfinite(col)) {
    throw std::invalid_argument("disc centre must be finite");
  }
  if (!(std::isfinite(radius) && radius > 0.0)) throw_invalid("radius", "finite and > 0", radius);
  // The box of cells whose centres may lie inside, then the test at each centre.
  const Index r0 = std::max<Index>(0, static_cast<Index>(std::ceil(row - radius)));
  const Index r1 = std::min<Index>(rows - 1, static_cast<Index>(std::floor(row + radius)));
  const Index c0 = std::max<Index>(0, static_cast<Index>(std::ceil(col - radius)));
  const Index c1 = std::min<Index>(cols - 1, static_cast<Index>(std::floor(col + radius)));
  const double r2 = radius * radius;
  for (Index r = r0; r <= r1; ++r) {
    const double dr = static_cast<double>(r) - row;
    for (Index c = c0; c <= c1; ++c) {
      const double dc = static_cast<double>(c) - col;
      const double d2 = dr * dr + dc * dc;
      if (boundary == Boundary::Inclusive ? d2 <= r2 : d2 < r2) cell(r, c);
    }
  }
}

}  // namespace

CellList disc_cells(double row, double col, double radius, Index rows, Index cols, Boundary boundary) {
  std::vector<Cell> cells;
  for_disc(row, col, radius, rows, cols, boundary, [&](Index r, Index c) { cells.push_back({r, c}); });
  CellList out(static_cast<Index>(cells.size()), 2);
  for (size_t k = 0; k < cells.size(); ++k) {
    out(static_cast<Index>(k), 0) = cells[k].row;
    out(static_cast<Index>(k), 1) = cells[k].col;
  }
  return out;
}

void fill_disc(Eigen::Ref<OccupancyArray> occupancy, double row, double col, double radius,
               Boundary boundary) {
  for_disc(row, col, radius, occupancy.rows(), occupancy.cols(), boundary,
           [&](Index r, Index c) { occupancy(r, c) = 1; });
}

}  // namespace hapf
