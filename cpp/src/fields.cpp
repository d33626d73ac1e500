#include "hapf/fields.hpp"

#include "hapf/distance_transform.hpp"
#include "hapf/field_pool.hpp"
#include "hapf/memory.hpp"
#include "hapf/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#if defined(__AVX__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace hapf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

FieldParams FieldParams::paper_table1() {
  FieldParams p;
  p.attractive_gain = 0.0025;
  p.repulsive_gain = 450.0;
  p.influence_distance = 2.0;
  // The classic grid setting behind Table 1: rho = d / 100 + 1, so rho0 = 2 reaches 100 cells.
  p.distance_scale = 100.0;
  p.distance_offset = 1.0;
  return p;
}

FieldParams FieldParams::paper_table2() {
  FieldParams p;
  p.attractive_gain = 0.0025;
  p.repulsive_gain = 1000.0;
  // Why rho = d in cells: Table 2 calls d0 the "repulsive potential impact". Read in
  // cells, 20 is a safety margin of 20 cells. On Table 1's mapping (d / 100 + 1) it
  // would reach 1900 cells, beyond every map edge, and would no longer be a margin.
  p.influence_distance = 20.0;
  p.distance_scale = 1.0;
  p.distance_offset = 0.0;
  return p;
}

namespace {

// True when s = 2^k and 1 / s is a normal number: then d / s and d * (1 / s) round the
// same exact value, so the multiplication (a few cycles) replaces the division (~20).
bool is_power_of_two_scale(double s) {
  int exponent = 0;
  return std::frexp(s, &exponent) == 0.5 && std::isnormal(1.0 / s);
}

}  // namespace

CellPotential::CellPotential(const Cell& goal, const FieldParams& params, bool attractive)
    : params_(params),
      goal_(goal),
      attractive_(attractive),
      power_of_two_(is_power_of_two_scale(params.distance_scale)),
      unbounded_(std::isinf(params.influence_distance)),
      scale_(params.distance_scale),
      inverse_scale_(1.0 / params.distance_scale),
      offset_(params.distance_offset),
      rho0_(params.influence_distance),
      half_xi_(0.5 * params.attractive_gain),
      half_eta_(0.5 * params.repulsive_gain) {
  params.validate();
}

double repulsive_potential(double distance, const FieldParams& params) {
  const double rho = params.rho(distance);
  const double rho0 = params.influence_distance;
  if (rho == 0.0) return kInf;  // On an obstacle with offset 0: the barrier is infinite.
  // At rho = rho0 the potential is exactly 0, so rho >= rho0 needs no arithmetic.
  // Without a repulsive gain there is no repulsion.
  if (rho >= rho0 || params.repulsive_gain == 0.0) return 0.0;
  // 1/rho - 1/rho0 written as (rho0 - rho) / (rho rho0): for tiny rho and rho0 the
  // reciprocals overflow and inf - inf is NaN, while here the numerator is > 0 and an
  // overflow or underflow gives +inf, never NaN (both cases found by the fuzzer).
  // With rho0 = +inf (repulsion everywhere), 1/rho0 is 0.
  const double excess = std::isinf(rho0) ? 1.0 / rho : (rho0 - rho) / (rho * rho0);
  return 0.5 * params.repulsive_gain * excess * excess;
}

namespace {

// One row of assemble_rows for a finite reach and a nonzero repulsive gain, the common
// case, in one loop: for each cell rho, U_rep by repulsive_potential's cases and
// arithmetic, U_att = half_xi (dc^2 + dr^2) and their sum, stored where the pointers are
// not null. Why one loop: the Eigen form of the other cases computes rho, U_rep and U_att
// into row buffers and then adds them, four passes over the row; here every value stays
// in a register. Four cells a step where AVX is there, else two (SSE2), and a step
// whose cells all lie beyond the reach, where U_rep is exactly 0 (most cells of a map),
// skips its division. The operations and their order are the same in the lanes and in
// the scalar loop (no FMA: the build has -ffp-contract=off), and no lane's value depends
// on its neighbours, so every cell equals repulsive_potential bit for bit.
void assemble_row_in_reach(const double* d, const double* dc2, Index cols, double dr2,
                           const FieldParams& params, bool power_of_two, bool with_attractive,
                           double* attractive, double* repulsive, double* total) {
  const double half_xi = 0.5 * params.attractive_gain;
  const double half_eta = 0.5 * params.repulsive_gain;
  const double rho0 = params.influence_distance;
  // d / s is d * (1 / s) exactly when s is a power of two (is_power_of_two_scale).
  const double scale = power_of_two ? 1.0 / params.distance_scale : params.distance_scale;
  const double offset = params.distance_offset;
  Index c = 0;
#if defined(__AVX__)
  const __m256d v_scale = _mm256_set1_pd(scale);
  const __m256d v_offset = _mm256_set1_pd(offset);
  const __m256d v_rho0 = _mm256_set1_pd(rho0);
  const __m256d v_half_eta = _mm256_set1_pd(half_eta);
  const __m256d v_half_xi = _mm256_set1_pd(half_xi);
  const __m256d v_dr2 = _mm256_set1_pd(dr2);
  const __m256d v_inf = _mm256_set1_pd(kInf);
  const __m256d v_zero = _mm256_setzero_pd();
  for (; c + 4 <= cols; c += 4) {
    const __m256d dist = _mm256_loadu_pd(d + c);
    const __m256d rho = _mm256_add_pd(
        power_of_two ? _mm256_mul_pd(dist, v_scale) : _mm256_div_pd(dist, v_scale), v_offset);
    // An ordered compare: a NaN rho lies outside the reach, as in the scalar loop.
    const __m256d inside = _mm256_cmp_pd(rho, v_rho0, _CMP_LT_OQ);
    __m256d rep = v_zero;
    if (_mm256_movemask_pd(inside) != 0) {
      const __m256d excess =
          _mm256_div_pd(_mm256_sub_pd(v_rho0, rho), _mm256_mul_pd(rho, v_rho0));
      rep = _mm256_and_pd(inside, _mm256_mul_pd(_mm256_mul_pd(v_half_eta, excess), excess));
      rep = _mm256_blendv_pd(rep, v_inf, _mm256_cmp_pd(rho, v_zero, _CMP_EQ_OQ));
    }
    const __m256d att = _mm256_mul_pd(v_half_xi, _mm256_add_pd(_mm256_loadu_pd(dc2 + c), v_dr2));
    _mm256_storeu_pd(total + c, with_attractive ? _mm256_add_pd(att, rep) : rep);
    if (attractive) _mm256_storeu_pd(attractive + c, att);
    if (repulsive) _mm256_storeu_pd(repulsive + c, rep);
  }
#elif defined(__SSE2__)
  // The same two cells a step (x86-64 without AVX); the blend is and/andnot/or.
  const __m128d v_scale = _mm_set1_pd(scale);
  const __m128d v_offset = _mm_set1_pd(offset);
  const __m128d v_rho0 = _mm_set1_pd(rho0);
  const __m128d v_half_eta = _mm_set1_pd(half_eta);
  const __m128d v_half_xi = _mm_set1_pd(half_xi);
  const __m128d v_dr2 = _mm_set1_pd(dr2);
  const __m128d v_inf = _mm_set1_pd(kInf);
  const __m128d v_zero = _mm_setzero_pd();
  for (; c + 2 <= cols; c += 2) {
    const __m128d dist = _mm_loadu_pd(d + c);
    const __m128d rho =
        _mm_add_pd(power_of_two ? _mm_mul_pd(dist, v_scale) : _mm_div_pd(dist, v_scale), v_offset);
    const __m128d inside = _mm_cmplt_pd(rho, v_rho0);  // ordered: false for NaN
    __m128d rep = v_zero;
    if (_mm_movemask_pd(inside) != 0) {
      const __m128d excess = _mm_div_pd(_mm_sub_pd(v_rho0, rho), _mm_mul_pd(rho, v_rho0));
      rep = _mm_and_pd(inside, _mm_mul_pd(_mm_mul_pd(v_half_eta, excess), excess));
      const __m128d barrier = _mm_cmpeq_pd(rho, v_zero);
      rep = _mm_or_pd(_mm_andnot_pd(barrier, rep), _mm_and_pd(barrier, v_inf));
    }
    const __m128d att = _mm_mul_pd(v_half_xi, _mm_add_pd(_mm_loadu_pd(dc2 + c), v_dr2));
    _mm_storeu_pd(total + c, with_attractive ? _mm_add_pd(att, rep) : rep);
    if (attractive) _mm_storeu_pd(attractive + c, att);
    if (repulsive) _mm_storeu_pd(repulsive + c, rep);
  }
#endif
  for (; c < cols; ++c) {
    const double rho = (power_of_two ? d[c] * scale : d[c] / scale) + offset;
    double rep = 0.0;
    if (rho < rho0) {  // rho0 > 0, so rho = 0 is inside: there the barrier is infinite
      const double excess = (rho0 - rho) / (rho * rho0);
      rep = rho == 0.0 ? kInf : (half_eta * excess) * excess;
    }
    const double att = half_xi * (dc2[c] + dr2);
    total[c] = with_attractive ? att + rep : rep;
    if (attractive) attractive[c] = att;
    if (repulsive) repulsive[c] = rep;
  }
}

// Rows [r0, r1) of U_att and U_rep (either may be null) and of their sum, from the
// distance, fused in one pass so that each cell is read once. Why fused: the arrays
// written are the whole cost; numpy's version makes about ten passes. A finite reach
// with a repulsive gain takes assemble_row_in_reach; the other cases are whole-row
// selects without branches, which the compiler vectorises. The result equals
// repulsive_potential() cell for cell (checked by the tests).
void assemble_rows(FieldView distance, const Cell& goal, const FieldParams& params, Index r0,
                   Index r1, double* attractive, double* repulsive, double* total,
                   bool with_attractive, Index c0 = 0, Index c1 = -1) {
  // Columns [c0, c1) of each row (all by default); the outputs are full-width arrays.
  using Row = Eigen::Array<double, 1, Eigen::Dynamic>;
  const Index width = distance.cols();
  if (c1 < 0) c1 = width;
  const Index cols = c1 - c0;
  const double half_xi = 0.5 * params.attractive_gain;
  const double half_eta = 0.5 * params.repulsive_gain;
  // d / s is d * (1 / s) exactly when s is a power of two (is_power_of_two_scale).
  const bool power_of_two = is_power_of_two_scale(params.distance_scale);
  const double inverse_scale = 1.0 / params.distance_scale;
  Row dc2(cols);
  for (Index c = 0; c < cols; ++c) {
    const double dc = static_cast<double>(c0 + c - goal.col);
    dc2(c) = dc * dc;
  }
  const double rho0 = params.influence_distance;
  // Row buffers of the Eigen form, allocated once per call, not per row.
  const bool in_reach_form = half_eta != 0.0 && !std::isinf(rho0);
  Row rep(in_reach_form ? 0 : cols), rho(in_reach_form ? 0 : cols), att(in_reach_form ? 0 : cols);
  for (Index r = r0; r < r1; ++r) {
    const double dr = static_cast<double>(r - goal.row);
    if (in_reach_form) {
      const Index at = r * width + c0;
      assemble_row_in_reach(distance.data() + r * distance.outerStride() + c0, dc2.data(), cols,
                            dr * dr, params, power_of_two, with_attractive,
                            attractive ? attractive + at : nullptr,
                            repulsive ? repulsive + at : nullptr, total + at);
      continue;
    }
    const Eigen::Map<const Row> d(distance.data() + r * distance.outerStride() + c0, cols);
    if (power_of_two) {
      rho = d * inverse_scale + params.distance_offset;
    } else {
      rho = d / params.distance_scale + params.distance_offset;
    }
    // The other cases, with repulsive_potential's arithmetic, a row at a time.
    if (half_eta == 0.0) {
      rep = (rho == 0.0).select(kInf, Row::Zero(cols));
    } else {
      // An unbounded reach: the excess 1/rho - 1/rho0 is 1/rho, then (half_eta * excess)
      // * excess in that order, so that the roundings are repulsive_potential's.
      rep = rho.inverse();
      rep = (rho == 0.0).select(kInf, (rho < rho0).select((half_eta * rep) * rep, 0.0));
    }
    const Index at = r * width + c0;
    Eigen::Map<Row> out(total + at, cols);
    if (attractive || with_attractive) att = half_xi * (dc2 + dr * dr);
    if (attractive) Eigen::Map<Row>(attractive + at, cols) = att;
    if (with_attractive) {
      out = att + rep;
    } else {
      out = rep;
    }
    if (repulsive) Eigen::Map<Row>(repulsive + at, cols) = rep;
  }
}

constexpr Index kGrainCells = 1 << 15;

}  // namespace

void potential_field_into(FieldView distance, const Cell& goal, const FieldParams& params,
                          bool attractive, Eigen::Ref<FieldArray> out) {
  params.validate();
  require_non_empty(distance.rows(), distance.cols(), "distance");
  require_in_bounds(distance.rows(), distance.cols(), goal, "goal");
  if (out.rows() != distance.rows() || out.cols() != distance.cols() ||
      out.outerStride() != out.cols()) {
    throw std::invalid_argument("potential_field: output shape differs from distance shape");
  }
  parallel_for(distance.rows(), std::max<Index>(1, kGrainCells / distance.cols()),
               [&](Index r0, Index r1) {
                 assemble_rows(distance, goal, params, r0, r1, nullptr, nullptr, out.data(),
                               attractive);
               });
}

void potential_fields_box(FieldView distance, const Cell& goal, const FieldParams& params,
                          Index row0, Index col0, Index row1, Index col1,
                          Eigen::Ref<FieldArray> repulsive, Eigen::Ref<FieldArray> total) {
  params.validate();
  for (const auto* out : {&repulsive, &total}) {
    if (out->rows() != distance.rows() || out->cols() != distance.cols() ||
        out->outerStride() != out->cols()) {
      throw std::invalid_argument("potential_fields_box: output shape differs from distance shape");
    }
  }
  if (!(0 <= row0 && row0 <= row1 && row1 <= distance.rows() && 0 <= col0 && col0 <= col1 &&
        col1 <= distance.cols())) {
    throw std::out_of_range("potential_fields_box: the box is not inside the grid");
  }
  if (row0 == row1 || col0 == col1) return;
  parallel_for(row1 - row0, std::max<Index>(1, kGrainCells / (col1 - col0)), [&](Index a, Index b) {
    assemble_rows(distance, goal, params, row0 + a, row0 + b, nullptr, repulsive.data(),
                  total.data(), true, col0, col1);
  });
}

FieldArray potential_field(FieldView distance, const Cell& goal, const FieldParams& params,
                           bool attractive) {
  require_non_empty(distance.rows(), distance.cols(), "distance");
  require_memory(distance.rows(), distance.cols(), 8.0, "potential_field");
  FieldArray out = dense_field(distance.rows(), distance.cols());
  potential_field_into(distance, goal, params, attractive, out);
  return out;
}

void gradient(FieldView field, Eigen::Ref<FieldArray> d_row, Eigen::Ref<FieldArray> d_col) {
  const Index rows = field.rows();
  const Index cols = field.cols();
  if (d_row.rows() != rows || d_row.cols() != cols || d_col.rows() != rows ||
      d_col.cols() != cols) {
    throw std::invalid_argument("gradient: output shape differs from field shape");
  }
  // The same operations in the same order as numpy.gradient (edge_order=1), so the
  // results agree bit for bit, infinities and NaNs included.
  parallel_for(rows, std::max<Index>(1, kGrainCells / cols), [&](Index r0, Index r1) {
    for (Index r = r0; r < r1; ++r) {
      if (rows == 1) {
        d_row.row(r).setZero();
      } else if (r == 0) {
        d_row.row(0) = field.row(1) - field.row(0);
      } else if (r == rows - 1) {
        d_row.row(r) = field.row(r) - field.row(r - 1);
      } else {
        d_row.row(r) = (field.row(r + 1) - field.row(r - 1)) / 2.0;
      }
      auto f = field.row(r);
      auto g = d_col.row(r);
      if (cols == 1) {
        g.setZero();
        continue;
      }
      const Index inner = cols - 2;
      g(0) = f(1) - f(0);
      g.segment(1, inner) = (f.segment(2, inner) - f.segment(0, inner)) / 2.0;
      g(cols - 1) = f(cols - 1) - f(cols - 2);
    }
  });
}

Fields::~Fields() {
  // Moved-from fields hold empty arrays, which the pool ignores.
  for (FieldArray* a : {&distance, &attractive, &repulsive, &total, &gradient_row, &gradient_col}) {
    recycle_field(*a);
  }
}

Fields fields_from_distance(FieldArray distance, const Cell& goal, const FieldParams& params) {
  params.validate();
  require_non_empty(distance.rows(), distance.cols(), "distance");
  require_in_bounds(distance.rows(), distance.cols(), goal, "goal");
  const Index rows = distance.rows();
  const Index cols = distance.cols();
  Fields f;
  f.goal = goal;
  f.params = params;
  // Why from the pool: five fresh arrays of map 1 are 2,400 pages, each zeroed and mapped
  // by the kernel on first touch; that was 5.8 ms of a 7.0 ms compute_fields in a loop
  // (2,781 page faults a call), five times the work itself. Fields hand them back.
  for (FieldArray* a : {&f.attractive, &f.repulsive, &f.total, &f.gradient_row, &f.gradient_col}) {
    *a = pooled_field(rows, cols);
  }
  parallel_for(rows, std::max<Index>(1, kGrainCells / cols), [&](Index r0, Index r1) {
    assemble_rows(distance, goal, params, r0, r1, f.attractive.data(), f.repulsive.data(),
                  f.total.data(), true);
  });
  gradient(f.total, f.gradient_row, f.gradient_col);
  f.distance = std::move(distance);
  return f;
}

Fields compute_fields(OccupancyView occupancy, const Cell& goal, const FieldParams& params) {
  // Checked before the transform so that bad input costs nothing.
  params.validate();
  require_non_empty(occupancy.rows(), occupancy.cols(), "occupancy");
  require_in_bounds(occupancy.rows(), occupancy.cols(), goal, "goal");
  require_memory(occupancy.rows(), occupancy.cols(), 6 * 8.0 + 4.0, "compute_fields");
  FieldArray distance = pooled_field(occupancy.rows(), occupancy.cols());
  distance_transform_into(occupancy, distance);
  return fields_from_distance(std::move(distance), goal, params);
}

}  // namespace hapf
