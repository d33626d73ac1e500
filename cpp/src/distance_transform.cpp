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
#include <thread>
#include <vector>

#if defined(__AVX__)
#include <immintrin.h>
#elif defined(__SSE2__)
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

// Step 1 runs band by band: a band is a run of rows whose column distances fit in
// 256 KiB, a part of a core's L2 cache, so that its down and up passes and its row pass
// (step 2) read them from the cache. Why: over the whole map, the column distances were
// written, read and written again in memory (at x8, 30 MB each time), and that pass took
// about as long on two threads as on one (16 to 18 ms at x8). What crosses a band's edge
// is, per column, the distance from the row above the band up to the nearest obstacle
// at or above it, and from the row below it down to the nearest at or below it: steps
// 1a and 1b compute those.
constexpr Index kBandBytes = Index{256} << 10;

// The longest band: step 1a keeps a band's obstacle rows as byte offsets (0 to 253, and
// kNoRow). Why bytes: 1a reads the whole map before any band can start, and with a byte
// per column its selects take 32 columns per AVX2 instruction instead of 8; perf put it
// at a tenth of a transform's time at x8 (bands of 27 rows) with int32 offsets, a
// thirtieth with bytes. Only maps of fewer than 516 columns and more than 2032 rows have
// longer bands by the other two rules.
constexpr Index kMaxBandRows = 254;

// Rows per band for a map of `cols` columns (at least 1, at most `rows`): what fits
// kBandBytes, at most an eighth of the map, so that even a map that fits in one band
// splits across threads, and at most kMaxBandRows.
template <typename T>
Index band_rows(Index rows, Index cols) {
  const Index fits = kBandBytes / (cols * static_cast<Index>(sizeof(T)));
  return std::clamp<Index>(std::min({fits, (rows + 7) / 8, kMaxBandRows}), 1, rows);
}

// Step 1a's "no obstacle row".
constexpr std::uint8_t kNoRow = 255;

// Step 1a, one band (rows [r0, r1)): per column c, the offset from r0 of the band's first
// obstacle row (`first`) and the offset of its last obstacle row from r1 - 1 (`last`);
// kNoRow where the band's column is free. `__restrict`: byte offsets could alias the
// occupancy as far as the language goes.
void band_obstacle_rows(OccupancyView occupancy, Index r0, Index r1, std::uint8_t* __restrict first,
                        std::uint8_t* __restrict last) {
  const Index cols = occupancy.cols();
  for (Index c = 0; c < cols; ++c) first[c] = last[c] = kNoRow;
  for (Index r = r0; r < r1; ++r) {
    const std::uint8_t* __restrict o = occupancy.data() + r * occupancy.outerStride();
    const auto down = static_cast<std::uint8_t>(r - r0);
    const auto up = static_cast<std::uint8_t>(r1 - 1 - r);
    // Selects by masks (all ones or zero), so that the loop vectorises: GCC 12 kept the
    // byte loop scalar for `obstacle ? up : last[c]`.
    for (Index c = 0; c < cols; ++c) {
      const auto obstacle = static_cast<std::uint8_t>(-static_cast<int>(o[c] != 0));
      const auto unset = static_cast<std::uint8_t>(-static_cast<int>(first[c] == kNoRow));
      first[c] = static_cast<std::uint8_t>(first[c] ^ ((first[c] ^ down) & obstacle & unset));
      last[c] = static_cast<std::uint8_t>(last[c] ^ ((last[c] ^ up) & obstacle));
    }
  }
}

// Step 1b: band b's seeds from the bands' obstacle rows (`first_rows`, `last_rows` from
// 1a). `first` receives the distance from the row below band b down to the nearest
// obstacle at or below it, `last` the distance from the row above it up to the nearest at
// or above it (kNone past the map's edge or without such an obstacle): what band b's up
// and down passes start from. `__restrict`, so that the passes vectorise: byte offsets
// could alias the seeds as far as the language goes.
template <typename T>
void band_seeds(Index rows, Index cols, Index band, const std::uint8_t* __restrict first_rows,
                const std::uint8_t* __restrict last_rows, std::int32_t* __restrict first,
                std::int32_t* __restrict last) {
  constexpr std::int32_t none = kNone<T>;
  const Index bands = (rows + band - 1) / band;
  std::vector<std::int32_t> carry_storage(static_cast<size_t>(cols));
  std::int32_t* __restrict carry = carry_storage.data();
  // Band b's own distance at its far edge (`own`, from 1a) becomes the carry into it,
  // and the carry out of it is its own where it has an obstacle, else the carry in plus
  // its height; kNone stays kNone.
  const auto pass = [&](Index b, const std::uint8_t* __restrict own, std::int32_t* __restrict seed) {
    const auto height = static_cast<std::int32_t>(std::min(rows, (b + 1) * band) - b * band);
    for (Index c = 0; c < cols; ++c) {
      const std::int32_t in = carry[c];
      carry[c] = own[c] != kNoRow ? static_cast<std::int32_t>(own[c]) : std::min(none, in + height);
      seed[c] = in;
    }
  };
  std::fill(carry, carry + cols, none);
  for (Index b = 0; b < bands; ++b) pass(b, last_rows + b * cols, last + b * cols);  // downward
  std::fill(carry, carry + cols, none);
  for (Index b = bands - 1; b >= 0; --b) pass(b, first_rows + b * cols, first + b * cols);  // upward
}

// Step 1c, one band: distance in cells to the nearest obstacle in the same column, for
// rows [r0, r1) into g (their rows 0..), from the seeds at the rows above (`above`) and
// below (`below`). Scanned row by row (down, then up) so that every inner loop runs over
// contiguous memory and vectorises.
template <typename T>
void band_column_pass(OccupancyView occupancy, Index r0, Index r1, const std::int32_t* above,
                      const std::int32_t* below, T* g) {
  const Index cols = occupancy.cols();
  constexpr T none = kNone<T>;
  const std::uint8_t* occ = occupancy.data();
  const Index stride = occupancy.outerStride();
  {
    const std::uint8_t* o = occ + r0 * stride;
    for (Index c = 0; c < cols; ++c) {
      g[c] = o[c] ? T{0} : static_cast<T>(std::min<std::int32_t>(above[c] + 1, none));
    }
  }
  for (Index r = r0 + 1; r < r1; ++r) {
    const std::uint8_t* o = occ + r * stride;
    const T* up = g + (r - 1 - r0) * cols;
    T* here = g + (r - r0) * cols;
    // The distance from above is computed whatever o[c] is, so that the select has no
    // branch and the loop vectorises. Why it matters: with the load under the branch,
    // GCC 12 compiled this loop to scalar code with a jump per cell, 21% of a serial
    // transform on map 1 (perf).
    for (Index c = 0; c < cols; ++c) {
      const T from_above = std::min(static_cast<T>(up[c] + 1), none);
      here[c] = o[c] != 0 ? T{0} : from_above;
    }
  }
  {
    T* here = g + (r1 - 1 - r0) * cols;
    for (Index c = 0; c < cols; ++c) {
      here[c] = static_cast<T>(std::min<std::int32_t>(here[c], below[c] + 1));
    }
  }
  for (Index r = r1 - 2; r >= r0; --r) {
    const T* down = g + (r + 1 - r0) * cols;
    T* here = g + (r - r0) * cols;
    for (Index c = 0; c < cols; ++c) here[c] = std::min(here[c], static_cast<T>(down[c] + 1));
  }
}

// Step 2: along one row, d(q) = min_v (q - v)^2 + f(v), the lower envelope of the
// parabolas rooted at the finite samples of f (Felzenszwalb & Huttenlocher, Algorithm 1).
// Two shortcuts, both exact:
// - Only the columns that hold an obstacle somewhere root parabolas (set_columns). Why:
//   a column without one is kNone in every row, and skipping it sample by sample was a
//   branch per cell (on map 1, 41% of the cells are in such columns).
// - An obstacle in the row ends the envelope: for x >= q, (x - q)^2 <= (x - v)^2 + f(v)
//   for every v < q, so the samples left of a run of obstacles [q, e) are read off, the
//   run is zeros, and the envelope restarts with the parabola at e - 1 alone. Why: each
//   obstacle cell was a push and a one-sample segment; on map 1 a quarter of the cells
//   are obstacles, and with the runs the row pass took 0.83 to 0.85 of its time before.
class RowEnvelope {
 public:
  explicit RowEnvelope(Index n) : v_(n), f_(n), a_(n), z_(n + 1) { columns_.reserve(n); }

  // The columns that root parabolas, from one row of column distances `g` (n of them):
  // those that are not kNone<T>. A column is kNone<T> in every row or in none (it has
  // an obstacle or not), so one row of a band gives them for the band.
  template <typename T>
  void set_columns(const T* g, Index n) {
    columns_.clear();
    for (Index c = 0; c < n; ++c) {
      if (g[c] != kNone<T>) columns_.push_back(static_cast<std::int32_t>(c));
    }
  }

  // `g` holds n column distances (kNone<T>: none) of a row of the band set_columns was
  // given; `row` receives the distances. The envelope stores, per parabola k, its root
  // v_[k], its f_[k] = g^2 and its offset a_[k] = f + v^2: nothing is written per column
  // before the read-out.
  template <typename T>
  void transform(const T* g, double* row, Index n) {
    Index k = -1;     // the envelope's last parabola; -1: none yet
    Index done = 0;   // samples [0, done) are written
    const std::int32_t* columns = columns_.data();
    const auto count = static_cast<Index>(columns_.size());
    for (Index i = 0; i < count;) {
      const Index q = columns[i];
      if (g[q] != 0) {
        add(k, q, static_cast<double>(g[q]) * static_cast<double>(g[q]));
        ++i;
        continue;
      }
      // A run of obstacles [q, e): every cell of it is a column with an obstacle, so it
      // is the next e - q entries of columns_.
      Index e = q + 1;
      while (e < n && g[e] == 0) ++e;
      add(k, q, 0.0);  // the obstacle at q bounds the samples left of it
      read_out(row, done, q, k);
      std::fill(row + q, row + e, 0.0);
      k = 0;
      const double last = static_cast<double>(e - 1);
      push(0, e - 1, 0.0, last * last, -kInf);
      done = e;
      i += e - q;
    }
    if (k < 0) {  // No parabola at all: the row is +inf.
      for (Index q = 0; q < n; ++q) row[q] = kInf;
      return;
    }
    read_out(row, done, n, k);
  }

 private:
  // Step 2a: adds the parabola rooted at column q with f(q) = fq to the envelope whose
  // last parabola is k. z_[k] is where parabola k starts to be lowest.
  void add(Index& k, Index q, double fq) {
    const double qd = static_cast<double>(q);
    const double aq = fq + qd * qd;
    if (k < 0) {
      k = 0;
      push(0, q, fq, aq, -kInf);
      return;
    }
    // Parabola k is hidden when the intersection s = num / den lies at or left of z_[k].
    // den > 0, so the test needs no division; z_[0] = -inf stops the loop before k goes
    // negative.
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

  // Step 2b: reads the envelope (parabolas 0..k) off at the samples [begin, limit).
  // Sample q belongs to the first parabola j with z_[j + 1] >= q, so parabola j covers
  // the samples after the last one's up to floor(z_[j + 1]). Why by segments: the inner
  // loop has no branch, and two samples share one packed square root (on map 1, 10 to
  // 20% of the row pass).
  void read_out(double* row, Index begin, Index limit, Index k) const {
    Index q = begin;
    for (Index j = 0; j <= k; ++j) {
      const Index end = segment_end(z_[j + 1], limit);
      if (end <= q) continue;  // parabola j is lowest only between two samples
      write_segment(row, q, end, static_cast<double>(v_[j]), f_[j]);
      q = end;
    }
  }

  // One past the last sample at or left of z, clamped to [0, n]: floor(z) + 1.
  static Index segment_end(double z, Index n) {
    if (!(z < static_cast<double>(n - 1))) return n;  // z = +inf included
    if (z < 0.0) return 0;
    return static_cast<Index>(z) + 1;  // z >= 0: truncation is floor
  }

  // row[q] = sqrt((q - v)^2 + f) for q in [begin, end), as the scalar loop computes it:
  // q - v and its square are integers below 2^53, hence exact, so the packed lanes
  // round exactly as the scalar code does. Why four lanes where AVX is there: the square
  // roots are a large share of a band's time, the stores waiting on vsqrtpd, and four
  // lanes halve the square roots' count.
  static void write_segment(double* row, Index begin, Index end, double v, double f) {
    Index q = begin;
#if defined(__AVX__)
    if (end - q >= 4) {
      const __m256d four = _mm256_set1_pd(4.0);
      const __m256d fv = _mm256_set1_pd(f);
      const double x0 = static_cast<double>(q) - v;
      __m256d x = _mm256_set_pd(x0 + 3.0, x0 + 2.0, x0 + 1.0, x0);
      for (; q + 4 <= end; q += 4) {
        _mm256_storeu_pd(row + q, _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(x, x), fv)));
        x = _mm256_add_pd(x, four);
      }
    }
#endif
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
  std::vector<std::int32_t> columns_;  // the columns that root parabolas, ascending
};

// The column distances of one band (step 1c), kept per thread and reused: a fresh buffer
// costs a page fault per 4 KiB, as much as the pass itself on a small map. It holds a
// band of the widest map this thread transformed: at most kBandBytes, or one row.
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

// The calling thread's row envelope for maps of `cols` columns, kept like the scratch:
// the whole-map loops and BandedDistanceTransform take theirs from here.
RowEnvelope& thread_envelope(Index cols) {
  thread_local std::unique_ptr<RowEnvelope> envelope;
  thread_local Index envelope_cols = -1;
  if (envelope_cols != cols) {
    envelope.reset();  // release first: never hold two
    envelope_cols = -1;
    envelope = std::make_unique<RowEnvelope>(cols);
    envelope_cols = cols;
  }
  return *envelope;
}

// Bytes per cell of a transform's scratch: the seeds and step 1a's offsets (10 bytes per
// band and column) and one band of column distances for each of up to two threads.
template <typename T>
double scratch_bytes_per_cell(Index rows, Index cols) {
  const Index band = band_rows<T>(rows, cols);
  const Index bands = (rows + band - 1) / band;
  return (10.0 * static_cast<double>(bands) + 2.0 * static_cast<double>(sizeof(T) * band)) /
         static_cast<double>(rows);
}

// The same for a map, with the column distances' type it takes.
double scratch_bytes_per_cell(OccupancyView occupancy) {
  const Index rows = occupancy.rows();
  const Index cols = occupancy.cols();
  return rows < kInt16Rows ? scratch_bytes_per_cell<std::int16_t>(rows, cols)
                           : scratch_bytes_per_cell<std::int32_t>(rows, cols);
}

// Checks the memory of the scratch, before anything is allocated.
void require_scratch_memory(OccupancyView occupancy) {
  require_memory(occupancy.rows(), occupancy.cols(), scratch_bytes_per_cell(occupancy),
                 "distance_transform (scratch)");
}

// The bands' bookkeeping (steps 1a and 1b): the seeds, 8 bytes per band and column, and
// step 1a's offsets, 2 more; kept per calling thread and reused like the scratch (at
// x8, 5.7 MB a call that would be allocated, zeroed and faulted in afresh).
struct BandSeeds {
  std::vector<std::int32_t> first;
  std::vector<std::int32_t> last;
  std::vector<std::uint8_t> first_rows;  // step 1a's offsets
  std::vector<std::uint8_t> last_rows;
};

// The calling thread's kept seeds, as they are.
BandSeeds& thread_seeds_slot() {
  thread_local BandSeeds seeds;
  return seeds;
}

// The same, sized for `cells` bands times columns.
BandSeeds& thread_seeds(size_t cells) {
  BandSeeds& seeds = thread_seeds_slot();
  seeds.first.resize(cells);
  seeds.last.resize(cells);
  seeds.first_rows.resize(cells);
  seeds.last_rows.resize(cells);
  return seeds;
}

// Whole maps below this many cells are transformed on the caller's thread unless
// set_num_threads set a count. Why: a lone caller's pool cannot foresee a second caller,
// and where it took both cores two Python threads gained 1.01x to 1.04x over one on
// map 1 at x1 and x2 (bench_threads.py), against 1.94x to 1.98x serially. Serial, the
// transform of map 1 at x1 and x2 (240k and 960k cells) took 0.66x to 0.67x OpenCV's
// time on two threads (/tmp/edt_conf.py); above 2 Mi cells a lone caller's gain from a
// second core (1.8x at x8) is kept. Why whole maps only: distance_transform_rows_into
// repairs windows of a changing map (dynamic_map.cpp), a control loop's latency, not
// independent plans side by side.
constexpr Index kSerialCells = Index{1} << 21;

// Steps 1a and 1b: the seeds of every band, for bands of `band` rows.
template <typename T>
void compute_seeds(OccupancyView occupancy, Index band, Index grain, BandSeeds& seeds) {
  const Index rows = occupancy.rows();
  const Index cols = occupancy.cols();
  const Index bands = (rows + band - 1) / band;
  std::uint8_t* first = seeds.first_rows.data();
  std::uint8_t* last = seeds.last_rows.data();
  parallel_for(bands, grain, [&](Index b0, Index b1) {
    for (Index b = b0; b < b1; ++b) {
      band_obstacle_rows(occupancy, b * band, std::min(rows, (b + 1) * band), first + b * cols,
                         last + b * cols);
    }
  });
  band_seeds<T>(rows, cols, band, first, last, seeds.first.data(), seeds.last.data());
}

// Step 1c with step 2 for band b: its column distances into this thread's scratch, then
// the envelopes of its rows in [row0, row1) into out's rows from row0 on, with this
// thread's envelope.
template <typename T>
void transform_band(OccupancyView occupancy, const BandSeeds& seeds, Index band, Index b,
                    Index row0, Index row1, Eigen::Ref<FieldArray>& out) {
  const Index rows = occupancy.rows();
  const Index cols = occupancy.cols();
  T* g = thread_scratch().get<T>(static_cast<size_t>(band * cols));
  RowEnvelope& envelope = thread_envelope(cols);
  const Index r0 = b * band;
  const Index r1 = std::min(rows, r0 + band);
  band_column_pass(occupancy, r0, r1, seeds.last.data() + b * cols, seeds.first.data() + b * cols, g);
  envelope.set_columns(g, cols);
  // A row of a row-major array is contiguous, whatever the outer stride.
  for (Index r = std::max(r0, row0); r < std::min(r1, row1); ++r) {
    envelope.transform(g + (r - r0) * cols, &out(r - row0, 0), cols);
  }
}

// A thread's share of the bands' loops: 32k cells or more.
constexpr Index kGrainCells = Index{1} << 15;

// The grain of the bands' loops, in bands.
Index band_grain(Index band, Index cols) { return std::max<Index>(1, kGrainCells / (band * cols)); }

// True when a whole map of rows x cols is transformed on the caller's thread alone.
bool whole_map_serial(Index rows, Index cols) {
  return (num_threads_automatic() && rows * cols < kSerialCells) ||
         num_threads(rows * cols, kGrainCells) <= 1;
}

// The transform's rows [row0, row1) into out's rows 0.. (all rows by default); `whole`:
// a whole-map transform, serial below kSerialCells while the thread count is automatic.
template <typename T>
void transform(OccupancyView occupancy, Eigen::Ref<FieldArray>& out, bool whole, Index row0 = 0,
               Index row1 = -1) {
  const Index rows = occupancy.rows();
  const Index cols = occupancy.cols();
  if (row1 < 0) row1 = rows;
  const Index band = band_rows<T>(rows, cols);
  const Index bands = (rows + band - 1) / band;
  BandSeeds& seeds = thread_seeds(static_cast<size_t>(bands * cols));
  // Bands are independent in step 1a and in 1c with step 2: each splits across threads.
  const Index grain = whole && whole_map_serial(rows, cols) ? bands : band_grain(band, cols);
  compute_seeds<T>(occupancy, band, grain, seeds);
  // Only the bands that hold rows of [row0, row1).
  const Index b_first = row0 / band;
  const Index b_end = (row1 + band - 1) / band;
  parallel_for(b_end - b_first, grain, [&](Index i0, Index i1) {
    for (Index b = b_first + i0; b < b_first + i1; ++b) {
      transform_band<T>(occupancy, seeds, band, b, row0, row1, out);
    }
  });
}

}  // namespace

void distance_transform_into(OccupancyView occupancy, Eigen::Ref<FieldArray> out) {
  require_non_empty(occupancy.rows(), occupancy.cols(), "occupancy");
  if (out.rows() != occupancy.rows() || out.cols() != occupancy.cols()) {
    throw std::invalid_argument("distance_transform: output shape differs from occupancy shape");
  }
  require_scratch_memory(occupancy);
  if (occupancy.rows() < kInt16Rows) {
    transform<std::int16_t>(occupancy, out, true);
  } else {
    transform<std::int32_t>(occupancy, out, true);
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
  require_scratch_memory(occupancy);
  if (occupancy.rows() < kInt16Rows) {
    transform<std::int16_t>(occupancy, out, false, row0, row1);
  } else {
    transform<std::int32_t>(occupancy, out, false, row0, row1);
  }
}

FieldArray distance_transform(OccupancyView occupancy) {
  require_non_empty(occupancy.rows(), occupancy.cols(), "occupancy");
  // The output and the scratch, checked together before either is allocated.
  require_memory(occupancy.rows(), occupancy.cols(), 8.0 + scratch_bytes_per_cell(occupancy),
                 "distance_transform");
  FieldArray out = dense_field(occupancy.rows(), occupancy.cols());
  distance_transform_into(occupancy, out);
  return out;
}

struct BandedDistanceTransform::Impl {
  Impl(OccupancyView occ, Eigen::Ref<FieldArray> o) : occupancy(occ), out(o) {}
  OccupancyView occupancy;
  Eigen::Ref<FieldArray> out;
  bool wide = false;  // int32 column distances (maps of kInt16Rows rows or more)
  // Taken from the constructing thread's kept seeds and handed back by the destructor:
  // every thread reads them, and a transform that the constructing thread ran meanwhile
  // would have overwritten the kept ones.
  BandSeeds seeds;
  Index band = 1;

  void compute(Index b) {
    if (wide) {
      transform_band<std::int32_t>(occupancy, seeds, band, b, 0, occupancy.rows(), out);
    } else {
      transform_band<std::int16_t>(occupancy, seeds, band, b, 0, occupancy.rows(), out);
    }
  }
};

bool BandedDistanceTransform::runs_in_parallel(OccupancyView occupancy) {
  return !whole_map_serial(occupancy.rows(), occupancy.cols());
}

BandedDistanceTransform::BandedDistanceTransform(OccupancyView occupancy, Eigen::Ref<FieldArray> out)
    : impl_(std::make_unique<Impl>(occupancy, out)) {
  require_non_empty(occupancy.rows(), occupancy.cols(), "occupancy");
  if (out.rows() != occupancy.rows() || out.cols() != occupancy.cols()) {
    throw std::invalid_argument("BandedDistanceTransform: output shape differs from occupancy shape");
  }
  require_scratch_memory(occupancy);
  const Index rows = occupancy.rows();
  const Index cols = occupancy.cols();
  impl_->wide = rows >= kInt16Rows;
  band_ = impl_->wide ? band_rows<std::int32_t>(rows, cols) : band_rows<std::int16_t>(rows, cols);
  bands_ = (rows + band_ - 1) / band_;
  impl_->band = band_;
  impl_->seeds = std::move(thread_seeds(static_cast<size_t>(bands_ * cols)));
  if (impl_->wide) {
    compute_seeds<std::int32_t>(occupancy, band_, band_grain(band_, cols), impl_->seeds);
  } else {
    compute_seeds<std::int16_t>(occupancy, band_, band_grain(band_, cols), impl_->seeds);
  }
  state_.reset(new std::atomic<std::uint8_t>[static_cast<size_t>(bands_)]);
  for (Index b = 0; b < bands_; ++b) state_[static_cast<size_t>(b)].store(kFree, std::memory_order_relaxed);
}

BandedDistanceTransform::~BandedDistanceTransform() {
  // Another thread may still be writing a band it claimed (after this thread's error).
  for (Index b = 0; b < bands_; ++b) {
    while (state_[static_cast<size_t>(b)].load(std::memory_order_acquire) == kClaimed) {
      std::this_thread::yield();
    }
  }
  thread_seeds_slot() = std::move(impl_->seeds);  // kept for this thread's next transform
}

bool BandedDistanceTransform::compute_if_free(Index b) {
  std::atomic<std::uint8_t>& state = state_[static_cast<size_t>(b)];
  std::uint8_t expected = kFree;
  if (!state.compare_exchange_strong(expected, kClaimed, std::memory_order_acq_rel)) return false;
  try {
    impl_->compute(b);
  } catch (...) {
    state.store(kFailed, std::memory_order_release);
    throw;
  }
  // Release: a thread that reads kDone sees every value the band wrote.
  state.store(kDone, std::memory_order_release);
  return true;
}

void BandedDistanceTransform::wait_for(Index b) const {
  const std::atomic<std::uint8_t>& state = state_[static_cast<size_t>(b)];
  std::uint8_t now = state.load(std::memory_order_acquire);
  while (now == kClaimed) {
    std::this_thread::yield();
    now = state.load(std::memory_order_acquire);
  }
  if (now == kFailed) throw std::runtime_error("distance transform: a band failed on another thread");
}

void BandedDistanceTransform::ensure_band(Index b) {
  if (!compute_if_free(b)) wait_for(b);
}

void BandedDistanceTransform::complete(Index near) {
  const Index home = std::clamp<Index>(near / band_, 0, bands_ - 1);
  const Index reach = std::max(home, bands_ - 1 - home);
  // Outward from the band of `near` (below it, then above it, alternately).
  for (Index d = 0; d <= reach; ++d) {
    if (home + d < bands_) compute_if_free(home + d);
    if (d > 0 && home - d >= 0) compute_if_free(home - d);
  }
  for (Index b = 0; b < bands_; ++b) wait_for(b);
}

void BandedDistanceTransform::complete_from(Index from, Index toward) {
  const Index first = std::clamp<Index>(from / band_, 0, bands_ - 1);
  const Index last = std::clamp<Index>(toward / band_, 0, bands_ - 1);
  const Index step = last >= first ? 1 : -1;
  for (Index b = first;; b += step) {  // from `from` to `toward`
    compute_if_free(b);
    if (b == last) break;
  }
  for (Index b = first - step; b >= 0 && b < bands_; b -= step) compute_if_free(b);  // beyond `from`
  for (Index b = last + step; b >= 0 && b < bands_; b += step) compute_if_free(b);   // beyond `toward`
  for (Index b = 0; b < bands_; ++b) wait_for(b);
}

}  // namespace hapf
