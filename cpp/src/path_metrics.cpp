#include "hapf/path_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace hapf {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Nearest cell of a point, or {-1, -1} when the point is off the grid or NaN.
Cell nearest_cell(double row, double col, Index rows, Index cols) {
  const double r = std::round(row);
  const double c = std::round(col);
  if (!(r >= 0.0 && r < static_cast<double>(rows) && c >= 0.0 && c < static_cast<double>(cols))) {
    return {-1, -1};
  }
  return {static_cast<Index>(r), static_cast<Index>(c)};
}

bool free_at(double row, double col, FieldView distance) {
  const Cell cell = nearest_cell(row, col, distance.rows(), distance.cols());
  return cell.row >= 0 && distance(cell.row, cell.col) > 0.0;
}

}  // namespace

bool segment_collision_free(double row0, double col0, double row1, double col1,
                            FieldView distance) {
  if (!free_at(row1, col1, distance)) return false;
  const double dr = row1 - row0;
  const double dc = col1 - col0;
  // Four samples per cell of segment length: a segment cannot skip over a whole cell.
  const auto samples = static_cast<Index>(std::ceil(4.0 * std::hypot(dr, dc)));
  for (Index k = 1; k < samples; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(samples);
    if (!free_at(row0 + t * dr, col0 + t * dc, distance)) return false;
  }
  return true;
}

bool path_collision_free(const PathArray& path, FieldView distance) {
  for (Index i = 0; i < path.rows(); ++i) {
    if (i == 0 ? !free_at(path(0, 0), path(0, 1), distance)
               : !segment_collision_free(path(i - 1, 0), path(i - 1, 1), path(i, 0), path(i, 1),
                                         distance)) {
      return false;
    }
  }
  return true;
}

PathMetrics path_metrics(const PathArray& path, FieldView distance, FieldView potential) {
  if (distance.rows() != potential.rows() || distance.cols() != potential.cols()) {
    throw std::invalid_argument("path_metrics: distance and potential shapes differ");
  }
  if (path.rows() == 0) return PathMetrics{};
  return path_metrics(path, path_samples(path, distance), path_samples(path, potential),
                      path_collision_free(path, distance));
}

double path_sample(const PathArray& path, Index i, FieldView field) {
  const Cell c = nearest_cell(path(i, 0), path(i, 1), field.rows(), field.cols());
  return c.row >= 0 ? field(c.row, c.col) : std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> path_samples(const PathArray& path, FieldView field) {
  std::vector<double> out(static_cast<size_t>(path.rows()));
  for (Index i = 0; i < path.rows(); ++i) out[static_cast<size_t>(i)] = path_sample(path, i, field);
  return out;
}

PathMetrics path_metrics(const PathArray& path, const std::vector<double>& clearance,
                         const std::vector<double>& potential, bool collision_free) {
  const auto n = static_cast<size_t>(path.rows());
  if (clearance.size() != n || potential.size() != n) {
    throw std::invalid_argument("path_metrics: one clearance and one potential sample per point");
  }
  PathMetrics m;
  if (n == 0) return m;
  m.collision_free = collision_free;
  double clearance_sum = 0.0;
  m.min_clearance = std::numeric_limits<double>::infinity();
  double previous_heading = 0.0;
  bool have_heading = false;
  for (Index i = 0; i < path.rows(); ++i) {
    const auto k = static_cast<size_t>(i);
    const double d = clearance[k];
    m.min_clearance = std::min(m.min_clearance, d);
    clearance_sum += d;
    if (i == 0) continue;
    const double dr = path(i, 0) - path(i - 1, 0);
    const double dc = path(i, 1) - path(i - 1, 1);
    const double step = std::hypot(dr, dc);
    if (step == 0.0) continue;  // A repeated point has no heading.
    m.length += step;
    m.potential_cost += step * 0.5 * (potential[k - 1] + potential[k]);
    const double heading = std::atan2(dr, dc);
    if (have_heading) {
      double turn = std::fabs(heading - previous_heading);
      if (turn > kPi) turn = 2.0 * kPi - turn;  // The short way round.
      m.smoothness += turn;
    }
    previous_heading = heading;
    have_heading = true;
  }
  m.mean_clearance = clearance_sum / static_cast<double>(path.rows());
  return m;
}

}  // namespace hapf
