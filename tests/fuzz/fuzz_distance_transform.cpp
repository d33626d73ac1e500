// libFuzzer target: the exact EDT against a brute-force oracle on arbitrary small grids.
// Bytes: rows, cols (1-24 each), then the occupancy, one bit a cell.
#include "hapf/distance_transform.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hapf;
  if (size < 2) return 0;
  const Index rows = 1 + data[0] % 24;
  const Index cols = 1 + data[1] % 24;
  OccupancyArray occ(rows, cols);
  for (Index i = 0; i < occ.size(); ++i) {
    const std::size_t byte = 2 + static_cast<std::size_t>(i / 8);
    occ.data()[i] = byte < size ? (data[byte] >> (i % 8)) & 1 : 0;
  }
  const FieldArray d = distance_transform(occ);
  for (Index r = 0; r < rows; ++r) {
    for (Index c = 0; c < cols; ++c) {
      double best = std::numeric_limits<double>::infinity();
      for (Index r2 = 0; r2 < rows; ++r2) {
        for (Index c2 = 0; c2 < cols; ++c2) {
          if (occ(r2, c2)) best = std::fmin(best, static_cast<double>((r - r2) * (r - r2) + (c - c2) * (c - c2)));
        }
      }
      const double want = std::sqrt(best);
      const bool same = std::isinf(want) ? d(r, c) == want : std::fabs(d(r, c) - want) <= 1e-9;
      if (!same) __builtin_trap();
    }
  }
  return 0;
}
