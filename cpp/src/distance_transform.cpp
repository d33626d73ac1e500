#include "hapf/distance_transform.hpp"

#include "hapf/memory.hpp"
#include "hapf/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <new>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace hapf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The column distances of step 1 are stored as int16 when the map has fewer than
// 16384 rows, else as int32. Why: the column pass is bound by memory traffic, and int16
// halves it; on the paper's 400 x 600 map it made the pass on two threads 30% faster.
// kNone<T> means "no obstacle in this column": larger than any distance, and +1 cannot
// overflow T.
template <typename T>
constexpr T kNone = T{1} << (8 * sizeof(T) - 2);
constexpr Index kInt16Rows = kNone<std::int16_t>;

// Step 1: distance in cells to the nearest obstacle in the same column, for the
// columns [c0, c1). Scanned row by row (down, then up) rather than column by column so
// that every inner loop runs over contiguous memory and vectorises.
template <typename T>
void column_pass(OccupancyView occupancy, T* g, Index c0, Index c1) {
  const Index rows = occupancy.rows();
  const Index cols = occupancy.cols();
  const std::uint8_t* occ = occupancy.data();
  const Index stride = occupancy.outerStride();
  constexpr T none = kNone<T>;
  for (Index c = c0; c < c1; ++c) g[c] = occ[c] ? T{0} : none;
  for (Index r = 1; r < rows; ++r) {
    const std::uint8_t* o = occ + r * stride;
    const T* above = g + (r - 1) * cols;
    T* here = g + r * cols;
    for (Index c = c0; c < c1; ++c) {
      here[c] = o[c] ? T{0} : std::min(static_cast<T>(above[c] + 1), none);
    }
  }
  for (Index r = rows - 2; r >= 0; --r) {
    const T* below = g + (r + 1) * cols;
    T* here = g + r * cols;
    for (Index c = c0; c < c1; ++c) here[c] = std::min(here[c], static_cast<T>(below[c] + 1));
  }
}

// Step 2: along one row, d(q) = min_v (q - v)^2 + f(v), the lower envelope of the
// parabolas rooted at the finite samples of f (Felzenszwalb & Huttenlocher, Algorithm 1).
class RowEnvelope {
 public:
  explicit RowEnvelope(Index n) : v_(n), f_(n), a_(n), z_(n + 1) {}

  // `g` holds n column distances (kNone<T>: none); `row` receives the distances. The
  // envelope stores, per parabola k, its root v_[k], its f_[k] = g^2 and its offset
  // a_[k] = f + v^2: nothing is written per column before the read-out.
  template <typename T>
  void transform(const T* g, double* row, Index n) {
    // Step 2a: build the envelope. z_[k] is where parabola k starts to be lowest.
    Index k = -1;
    for (Index q = 0; q < n; ++q) {
      if (g[q] == kNone<T>) continue;  // A column without obstacles roots no parabola.
      const double qd = static_cast<double>(q);
      const double fq = static_cast<double>(g[q]) * static_cast<double>(g[q]);
      const double aq = fq + qd * qd;
      if (k < 0) {
        k = 0;
        push(0, q, fq, aq, -kInf);
        continue;
      }
      // Parabola k is hidden when the intersection s = num / den lies at or left of
      // z_[k]. den > 0, so the test needs no division; z_[0] = -inf stops the loop
      // before k goes negative.
      double num = aq - a_[k];
      double den = 2.0 * (qd - static_cast<double>(v_[k]));
      while (num <= z_[k] * den) {
        --k;
        num = aq - a_[k];
        den = 2.0 * (qd - static_cast<double>(v_[k]));
      }
      ++k;
      push(k, q, fq, aq, num / den);
    }
    if (k < 0) {  // No parabola at all: the row is +inf.
      for (Index q = 0; q < n; ++q) row[q] = kInf;
      return;
    }
    // Step 2b: read the envelope off at every sample. Sample q belongs to the first
    // parabola j with z_[j + 1] >= q, so parabola j covers the samples after the last
    // one's up to floor(z_[j + 1]). Why by segments: the inner loop has no branch, and
    // two samples share one packed square root (on map 1, 10 to 20% of the row pass).
    Index q = 0;
    for (Index j = 0; j <= k; ++j) {
      const Index end = segment_end(z_[j + 1], n);
      if (end <= q) continue;  // parabola j is lowest only between two samples
      write_segment(row, q, end, static_cast<double>(v_[j]), f_[j]);
      q = end;
    }
  }

 private:
  // One past the last sample at or left of z, clamped to [0, n]: floor(z) + 1.
  static Index segment_end(double z, Index n) {
    if (!(z < static_cast<double>(n - 1))) return n;  // z = +inf included
    if (z < 0.0) return 0;
    return static_cast<Index>(z) + 1;  // z >= 0: truncation is floor
  }

  // row[q] = sqrt((q - v)^2 + f) for q in [begin, end), as the scalar loop computes it:
  // q - v and its square are integers below 2^53, hence exact, so the packed lanes
  // round exactly as the scalar code does.
  static void write_segment(double* row, Index begin, Index end, double v, double f) {
    Index q = begin;
#if defined(__SSE2__)
    if (end - q >= 2) {
      const __m128d two = _mm_set1_pd(2.0);
      const __m128d fv = _mm_set1_pd(f);
      const double x0 = static_cast<double>(q) - v;
      __m128d x = _mm_set_pd(x0 + 1.0, x0);
      for (; q + 2 <= end; q += 2) {
        _mm_storeu_pd(row + q, _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(x, x), fv)));
        x = _mm_add_pd(x, two);
      }
    }
#endif
    for (; q < end; ++q) {
      const double dq = static_cast<double>(q) - v;
      row[q] = std::sqrt(dq * dq + f);
    }
  }

  void push(Index k, Index q, double f, double a, double z) {
    v_[k] = static_cast<std::int32_t>(q);
    f_[k] = f;
    a_[k] = a;
    z_[k] = z;
    z_[k + 1] = kInf;
  }

  std::vector<std::int32_t> v_;
  std::vector<double> f_;
  std::vector<double> a_;
  std::vector<double> z_;
};

// The column distances of step 1, kept per calling thread and reused: a fresh buffer of
// a few MB costs a page fault per 4 KiB, as much as the pass itself on a small map. It
// holds 2 or 4 bytes per cell of the largest map this thread transformed.
class Scratch {
 public:
  template <typename T>
  T* get(size_t cells) {
    const size_t bytes = cells * sizeof(T);
    if (bytes_ < bytes) {
      buffer_.reset();  // release first: never hold two
      bytes_ = 0;
      // Raw storage, as an allocator takes it, so that it can hold int16 or int32 values;
      // left uninitialised, so that it is advised before its first touch.
      buffer_.reset(::operator new(bytes));
      bytes_ = bytes;
      advise_huge_pages(buffer_.get(), bytes);
    }
    return static_cast<T*>(buffer_.get());
  }

 private:
  struct Release {
    void operator()(void* p) const { ::operator delete(p); }
  };
  std::unique_ptr<void, Release> buffer_;
  size_t bytes_ = 0;
};

// One per thread, shared by the int16 and int32 transforms so that a thread never holds two.
Scratch& thread_scratch() {
  thread_local Scratch scratch;
  return scratch;
}

// The transform's rows [row0, row1) into out's rows 0.. (all rows by default).
template <typename T>
void transform(OccupancyView occupancy, Eigen::Ref<FieldArray>& out, Index row0 = 0,
               Index row1 = -1) {
  const Index rows = occupancy.rows();
  const Index cols = occupancy.cols();
  if (row1 < 0) row1 = rows;
  T* g = thread_scratch().get<T>(static_cast<size_t>(rows * cols));
  // Columns are independent in step 1 and rows in step 2: each splits across threads.
  // The grain keeps a thread's share at 32k cells or more.
  parallel_for(cols, std::max<Index>(1, (1 << 15) / rows),
               [&](Index c0, Index c1) { column_pass(occupancy, g, c0, c1); });
  parallel_for(row1 - row0, std::max<Index>(1, (1 << 15) / cols), [&](Index r0, Index r1) {
    RowEnvelope envelope(cols);
    // A row of a row-major array is contiguous, whatever the outer stride.
    for (Index r = row0 + r0; r < row0 + r1; ++r) {
      envelope.transform(g + r * cols, &out(r - row0, 0), cols);
    }
  });
}

}  // namespace

void distance_transform_into(OccupancyView occupancy, Eigen::Ref<FieldArray> out) {
  require_non_empty(occupancy.rows(), occupancy.cols(), "occupancy");
  if (out.rows() != occupancy.rows() || out.cols() != occupancy.cols()) {
    throw std::invalid_argument("distance_transform: output shape differs from occupancy shape");
  }
  require_memory(occupancy.rows(), occupancy.cols(), 4.0, "distance_transform (scratch)");
  if (occupancy.rows() < kInt16Rows) {
    transform<std::int16_t>(occupancy, out);
  } else {
    transform<std::int32_t>(occupancy, out);
  }
}

void distance_transform_rows_into(OccupancyView occupancy, Index row0, Index row1,
                                  Eigen::Ref<FieldArray> out) {
  require_non_empty(occupancy.rows(), occupancy.cols(), "occupancy");
  if (!(0 <= row0 && row0 < row1 && row1 <= occupancy.rows())) {
    throw std::out_of_range("distance_transform_rows_into: rows [" + std::to_string(row0) + ", " +
                            std::to_string(row1) + ") are not rows of the occupancy");
  }
  if (out.rows() != row1 - row0 || out.cols() != occupancy.cols()) {
    throw std::invalid_argument("distance_transform_rows_into: output shape is not rows x cols");
  }
  require_memory(occupancy.rows(), occupancy.cols(), 4.0, "distance_transform (scratch)");
  if (occupancy.rows() < kInt16Rows) {
    transform<std::int16_t>(occupancy, out, row0, row1);
  } else {
    transform<std::int32_t>(occupancy, out, row0, row1);
  }
}

FieldArray distance_transform(OccupancyView occupancy) {
  require_non_empty(occupancy.rows(), occupancy.cols(), "occupancy");
  require_memory(occupancy.rows(), occupancy.cols(), kDistanceBytesPerCell, "distance_transform");
  FieldArray out = dense_field(occupancy.rows(), occupancy.cols());
  distance_transform_into(occupancy, out);
  return out;
}

}  // namespace hapf
