// Small hand-made maps for the local planners' tests.
#pragma once

#include "hapf/distance_transform.hpp"
#include "hapf/grid.hpp"

#include <random>

namespace hapf::test_maps {

/// rows x cols free cells, resolution res, origin (0, 0).
inline OccupancyArray empty(Index rows, Index cols) {
  OccupancyArray occ(rows, cols);
  occ.setZero();
  return occ;
}

/// A map with `blobs` random square obstacles of side 1 to 3 cells, from `seed`.
inline OccupancyArray random_blobs(Index rows, Index cols, int blobs, unsigned seed) {
  OccupancyArray occ = empty(rows, cols);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<Index> r(0, rows - 1), c(0, cols - 1), side(1, 3);
  for (int k = 0; k < blobs; ++k) {
    const Index r0 = r(rng), c0 = c(rng), s = side(rng);
    for (Index i = r0; i < std::min(rows, r0 + s); ++i)
      for (Index j = c0; j < std::min(cols, c0 + s); ++j) occ(i, j) = 1;
  }
  return occ;
}

}  // namespace hapf::test_maps
