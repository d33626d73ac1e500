#include "hapf/deferred_metrics.hpp"

#include "hapf/distance_transform.hpp"

#include <cstring>
#include <stdexcept>

#if defined(__AVX2__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace hapf {

std::shared_ptr<DeferredMetrics> DeferredMetrics::of_path(const PathArray& path, OccupancyView occupancy,
                                                          FieldView potential) {
  // Why keep the occupancy and only the potential's samples: the caller's arrays may
  // change before the metrics are read, and the map is 1 byte a cell where the potential
  // is 8. Why as bits: an eighth of a byte copy's memory and writes, and at x4 no
  // map-sized allocation whose pages fault in; the read of the map is the same. The
  // transform unpacks them when first asked.
  return of_path(path, std::make_shared<const OccupancyBits>(occupancy), potential);
}

std::shared_ptr<DeferredMetrics> DeferredMetrics::of_path(const PathArray& path,
                                                          std::shared_ptr<const OccupancyBits> occupancy,
                                                          FieldView potential) {
  if (!occupancy) throw std::invalid_argument("DeferredMetrics: no occupancy");
  if (occupancy->rows() != potential.rows() || occupancy->cols() != potential.cols()) {
    throw std::invalid_argument("DeferredMetrics: occupancy and potential shapes differ");
  }
  auto u = std::make_shared<std::vector<double>>(path_samples(path, potential));
  return std::make_shared<DeferredMetrics>([path, bits = std::move(occupancy), u] {
    if (path.rows() == 0) return PathMetrics{};
    const FieldArray distance = distance_transform(bits->unpack());
    return path_metrics(path, path_samples(path, distance), *u, path_collision_free(path, distance));
  });
}

OccupancyBits::OccupancyBits(OccupancyView occupancy)
    : rows_(occupancy.rows()), cols_(occupancy.cols()), words_per_row_((cols_ + 63) / 64) {
  words_.assign(static_cast<std::size_t>(rows_ * words_per_row_), 0);
  for (Index r = 0; r < rows_; ++r) {
    const std::uint8_t* row = occupancy.data() + r * occupancy.outerStride();
    std::uint64_t* out = words_.data() + r * words_per_row_;
    Index c = 0;
#if defined(__AVX2__)
    // 32 cells a step, two steps a word. Why: below 1 Mi cells a query packs the map
    // after its search, on the caller's thread; on map 1 at x1 plan_astar's fixed cost
    // (a query to a neighbouring cell) fell from 28.7-33.7 us to 24.9-27.9 us.
    const __m256i zero = _mm256_setzero_si256();
    for (; c + 64 <= cols_; c += 64) {
      const __m256i lo = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(row + c));
      const __m256i hi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(row + c + 32));
      const auto free_lo = static_cast<std::uint32_t>(_mm256_movemask_epi8(_mm256_cmpeq_epi8(lo, zero)));
      const auto free_hi = static_cast<std::uint32_t>(_mm256_movemask_epi8(_mm256_cmpeq_epi8(hi, zero)));
      out[c / 64] = ~((static_cast<std::uint64_t>(free_hi) << 32) | free_lo);
    }
#elif defined(__SSE2__)
    // 16 cells a step: a byte compare and its sign bits (movemask), four steps a word.
    const __m128i zero = _mm_setzero_si128();
    for (; c + 64 <= cols_; c += 64) {
      std::uint64_t word = 0;
      for (int k = 0; k < 4; ++k) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + c + 16 * k));
        const auto free_mask = static_cast<std::uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(v, zero)));
        word |= static_cast<std::uint64_t>(~free_mask & 0xFFFFu) << (16 * k);
      }
      out[c / 64] = word;
    }
#endif
    for (; c < cols_; ++c) {
      if (row[c] != 0) out[c / 64] |= std::uint64_t{1} << (c % 64);
    }
  }
}

OccupancyArray OccupancyBits::unpack() const {
  OccupancyArray occupancy(rows_, cols_);
  for (Index r = 0; r < rows_; ++r) {
    const std::uint64_t* in = words_.data() + r * words_per_row_;
    std::uint8_t* row = occupancy.data() + r * cols_;
    for (Index c = 0; c < cols_; ++c) row[c] = static_cast<std::uint8_t>((in[c / 64] >> (c % 64)) & 1u);
  }
  return occupancy;
}

}  // namespace hapf
