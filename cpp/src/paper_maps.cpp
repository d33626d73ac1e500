#include "hapf/paper_maps.hpp"

#include "hapf/rasterise.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace hapf {
namespace {

constexpr Index kRows = 400;
constexpr Index kCols = 600;

// Map 1, the classic 400 x 600 map that the paper's Table 1 parameters come from:
// two rectangles and two discs.
OccupancyArray map1() {
  OccupancyArray occ = OccupancyArray::Zero(kRows, kCols);
  add_rectangle(occ, 299, 399, 99, 249);
  add_rectangle(occ, 149, 199, 399, 499);
  add_disc(occ, 49, 199, 50);
  add_disc(occ, 299, 399, 100);
  return occ;
}

// Map 2, of this project's design (the paper does not give its geometry): a concave
// corner that opens toward the start across the straight line to the goal, plus two
// discs off that line. Table 1's descent runs into the corner and is trapped where the
// walls' repulsion balances the goal's pull.
OccupancyArray map2() {
  OccupancyArray occ = OccupancyArray::Zero(kRows, kCols);
  add_rectangle(occ, 130, 159, 150, 329);  // top wall of the corner
  add_rectangle(occ, 130, 309, 300, 329);  // right wall of the corner
  add_disc(occ, 49, 450, 40);
  add_disc(occ, 300, 480, 60);
  return occ;
}

}  // namespace

void add_rectangle(OccupancyArray& occupancy, Index row0, Index row1, Index col0, Index col1) {
  const Index r0 = std::max<Index>(row0, 0);
  const Index r1 = std::min<Index>(row1, occupancy.rows() - 1);
  const Index c0 = std::max<Index>(col0, 0);
  const Index c1 = std::min<Index>(col1, occupancy.cols() - 1);
  if (r0 > r1 || c0 > c1) return;
  occupancy.block(r0, c0, r1 - r0 + 1, c1 - c0 + 1) = 1;
}

void add_disc(OccupancyArray& occupancy, Index row, Index col, Index radius) {
  // The one rasteriser, with the boundary the paper's maps were drawn with.
  fill_disc(occupancy, static_cast<double>(row), static_cast<double>(col), static_cast<double>(radius),
            Boundary::Exclusive);
}

PaperMap paper_map(int number) {
  // Start and goal from the paper's Table 2, "(Y, X)", read as (row, col).
  const Cell start{350, 50};
  const Cell goal{50, 350};
  if (number == 1) return PaperMap{1, GridMap(map1()), start, goal};
  if (number == 2) return PaperMap{2, GridMap(map2()), start, goal};
  throw std::invalid_argument("paper_map: number must be 1 or 2, got " + std::to_string(number));
}

}  // namespace hapf
