#include "hapf/distance_transform.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace hapf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Step 1: squared distance to the nearest obstacle in the same column, for every cell.
// Scanned row by row (down, then up) rather than column by column so that every
// inner loop runs over contiguous memory and vectorises.
void column_pass(OccupancyView occupancy, Eigen::Ref<FieldArray> out) {
  const Index rows = occupancy.rows();
  out.row(0) = (occupancy.row(0) != 0).select(0.0, FieldArray::Constant(1, occupancy.cols(), kInf));
  for (Index r = 1; r < rows; ++r) {
    out.row(r) = (occupancy.row(r) != 0).select(0.0, out.row(r - 1) + 1.0);
  }
  for (Index r = rows - 2; r >= 0; --r) {
    out.row(r) = out.row(r).min(out.row(r + 1) + 1.0);
  }
  out = out.square();
}

// Step 2: along one row, d(q) = min_v (q - v)^2 + f(v), the lower envelope of the
// parabolas rooted at the finite samples of f (Felzenszwalb & Huttenlocher, Algorithm 1).
class RowEnvelope {
 public:
  explicit RowEnvelope(Index n) : f_(n), v_(n), z_(n + 1) {}

  // `row` holds n squared column distances on entry and the distances on exit.
  void transform(double* row, Index n) {
    for (Index q = 0; q < n; ++q) f_[q] = row[q];
    // Step 2a: build the envelope. z_[k] is where parabola v_[k] starts to be lowest.
    Index k = -1;
    for (Index q = 0; q < n; ++q) {
      if (f_[q] == kInf) continue;  // A column without obstacles roots no parabola.
      if (k < 0) {
        k = 0;
        v_[0] = q;
        z_[0] = -kInf;
        z_[1] = kInf;
        continue;
      }
      double s = intersection(q, v_[k]);
      // z_[0] = -inf stops this loop before k goes negative.
      while (s <= z_[k]) {
        --k;
        s = intersection(q, v_[k]);
      }
      ++k;
      v_[k] = q;
      z_[k] = s;
      z_[k + 1] = kInf;
    }
    if (k < 0) return;  // No parabola at all: the row stays +inf.
    // Step 2b: read the envelope off at every sample.
    Index j = 0;
    for (Index q = 0; q < n; ++q) {
      while (z_[j + 1] < static_cast<double>(q)) ++j;
      const double dq = static_cast<double>(q - v_[j]);
      row[q] = std::sqrt(dq * dq + f_[v_[j]]);
    }
  }

 private:
  // Abscissa where the parabolas rooted at q and p (p < q) meet. All terms are
  // integers below 2^53, so the numerator and denominator are exact.
  double intersection(Index q, Index p) const {
    const double qd = static_cast<double>(q);
    const double pd = static_cast<double>(p);
    return ((f_[q] + qd * qd) - (f_[p] + pd * pd)) / (2.0 * (qd - pd));
  }

  std::vector<double> f_;
  std::vector<Index> v_;
  std::vector<double> z_;
};

}  // namespace

void distance_transform_into(OccupancyView occupancy, Eigen::Ref<FieldArray> out) {
  require_non_empty(occupancy.rows(), occupancy.cols(), "occupancy");
  if (out.rows() != occupancy.rows() || out.cols() != occupancy.cols()) {
    throw std::invalid_argument("distance_transform: output shape differs from occupancy shape");
  }
  column_pass(occupancy, out);
  RowEnvelope envelope(occupancy.cols());
  // A row of a row-major array is contiguous, whatever the outer stride.
  for (Index r = 0; r < occupancy.rows(); ++r) envelope.transform(&out(r, 0), occupancy.cols());
}

FieldArray distance_transform(OccupancyView occupancy) {
  require_non_empty(occupancy.rows(), occupancy.cols(), "occupancy");
  FieldArray out(occupancy.rows(), occupancy.cols());
  distance_transform_into(occupancy, out);
  return out;
}

}  // namespace hapf
