#include "hapf/repulsion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hapf {

Vec2 summed_repulsion(const OccupancyView& occupancy, const GridFrame& frame, double x, double y,
                      double radius, double influence, double cap) {
  if (occupancy.rows() != frame.rows || occupancy.cols() != frame.cols) {
    throw std::invalid_argument("summed_repulsion: the occupancy's shape differs from the frame's");
  }
  if (!(influence > 0.0) || !(radius >= 0.0)) {
    throw std::invalid_argument("summed_repulsion: influence must be > 0 and radius >= 0");
  }
  const double res = frame.resolution;
  // The robot in real (row, col).
  const double rc_col = frame.col_of(x), rc_row = frame.row_of(y);
  const Index reach = static_cast<Index>(std::ceil((influence + radius) / res)) + 1;
  const Index r0 = std::max<Index>(0, static_cast<Index>(std::floor(rc_row)) - reach);
  const Index c0 = std::max<Index>(0, static_cast<Index>(std::floor(rc_col)) - reach);
  const Index r1 = std::min<Index>(frame.rows, static_cast<Index>(std::ceil(rc_row)) + reach + 1);
  const Index c1 = std::min<Index>(frame.cols, static_cast<Index>(std::ceil(rc_col)) + reach + 1);
  double sum_r = 0.0, sum_c = 0.0, weights = 0.0, nearest = std::numeric_limits<double>::infinity();
  for (Index r = r0; r < r1; ++r) {
    for (Index c = c0; c < c1; ++c) {
      if (!occupancy(r, c)) continue;
      const double ar = rc_row - static_cast<double>(r), ac = rc_col - static_cast<double>(c);
      const double norm = std::hypot(ar, ac);
      const double gap = norm * res - radius;
      if (!(gap < influence) || norm == 0.0) continue;
      const double d = std::max(gap, 0.2 * res);
      const double w = 1.0 / d - 1.0 / influence;
      sum_r += w * ar / norm;
      sum_c += w * ac / norm;
      weights += w;
      nearest = std::min(nearest, d);
    }
  }
  const double n = std::hypot(sum_r, sum_c);
  if (weights <= 0.0 || n == 0.0) return {0.0, 0.0};
  const double size = cap * (n / weights) * ((influence - nearest) / influence);
  return {sum_r / n * size, sum_c / n * size};
}

}  // namespace hapf
