#include "hapf/path_smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace hapf {
namespace {

using Point = Eigen::RowVector2d;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The obstacle distance at a point's nearest cell; -inf off the grid or at NaN.
double clearance_at(FieldView distance, const Point& p) {
  const double r = std::round(p(0)), c = std::round(p(1));
  if (!(r >= 0.0 && r < static_cast<double>(distance.rows()) && c >= 0.0 &&
        c < static_cast<double>(distance.cols()))) {
    return -kInf;
  }
  return distance(static_cast<Index>(r), static_cast<Index>(c));
}

// The least clearance of a segment: the least obstacle distance over every cell whose
// square (cell (r, c) is [r - 1/2, r + 1/2] x [c - 1/2, c + 1/2]) the segment meets, by
// Amanatides and Woo's grid traversal ("A Fast Voxel Traversal Algorithm for Ray
// Tracing", Eurographics 1987). Why exact, not sampled: a sub-segment then meets a subset
// of the cells, so a checked segment's pieces need no check of their own, and every
// sample of path_collision_free lies in a cell met. Conservative where the segment runs
// through a corner or along a boundary: the cells on both sides count.
double segment_clearance(FieldView distance, const Point& a, const Point& b) {
  constexpr double kEps = 1e-9;
  const Index rows = distance.rows(), cols = distance.cols();
  double least = kInf;
  const auto visit = [&](Index r, Index c) {
    least = (r < 0 || r >= rows || c < 0 || c >= cols) ? -kInf : std::min(least, distance(r, c));
  };
  // Shifted so that cell (r, c) is the square [r, r + 1) x [c, c + 1).
  const double x0 = a(0) + 0.5, y0 = a(1) + 0.5, x1 = b(0) + 0.5, y1 = b(1) + 0.5;
  const auto on_boundary = [&](double v) { return std::fabs(v - std::round(v)) < kEps; };
  // An end point on a boundary belongs to the cells on both sides.
  for (const auto& [x, y] : {std::pair{x0, y0}, std::pair{x1, y1}}) {
    const Index r = static_cast<Index>(std::floor(x + kEps)), c = static_cast<Index>(std::floor(y + kEps));
    visit(r, c);
    if (on_boundary(x)) visit(r - 1, c);
    if (on_boundary(y)) visit(r, c - 1);
    if (on_boundary(x) && on_boundary(y)) visit(r - 1, c - 1);
  }
  const double dx = x1 - x0, dy = y1 - y0;
  Index ix = static_cast<Index>(std::floor(x0)), iy = static_cast<Index>(std::floor(y0));
  const Index ex = static_cast<Index>(std::floor(x1)), ey = static_cast<Index>(std::floor(y1));
  const Index sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  double tx = dx == 0.0 ? kInf : ((dx > 0 ? static_cast<double>(ix + 1) - x0 : x0 - static_cast<double>(ix)) / std::fabs(dx));
  double ty = dy == 0.0 ? kInf : ((dy > 0 ? static_cast<double>(iy + 1) - y0 : y0 - static_cast<double>(iy)) / std::fabs(dy));
  const double step_x = dx == 0.0 ? kInf : 1.0 / std::fabs(dx);
  const double step_y = dy == 0.0 ? kInf : 1.0 / std::fabs(dy);
  // A segment along a boundary line runs between two rows (or columns) of cells.
  if (dx == 0.0 && on_boundary(x0)) {
    for (Index c = std::min(iy, ey); c <= std::max(iy, ey) && least > -kInf; ++c) visit(ix - 1, c);
  }
  if (dy == 0.0 && on_boundary(y0)) {
    for (Index r = std::min(ix, ex); r <= std::max(ix, ex) && least > -kInf; ++r) visit(r, iy - 1);
  }
  visit(ix, iy);
  for (Index guard = std::abs(ex - ix) + std::abs(ey - iy) + 2; (ix != ex || iy != ey) && guard > 0 && least > -kInf; --guard) {
    if (std::min(tx, ty) > 1.0 + kEps) break;
    if (tx < ty - kEps) {
      ix += sx;
      tx += step_x;
    } else if (ty < tx - kEps) {
      iy += sy;
      ty += step_y;
    } else {  // through a corner: the two cells beside it count too
      visit(ix + sx, iy);
      visit(ix, iy + sy);
      ix += sx;
      iy += sy;
      tx += step_x;
      ty += step_y;
    }
    visit(ix, iy);
  }
  return least;
}

// A new segment must keep its clearance need and never touch an obstacle (clearance 0).
bool acceptable(double clearance, double need) { return clearance >= need && clearance > 0.0; }

}  // namespace

SmoothResult smooth_path(const PathArray& path, FieldView distance, FieldView potential,
                         const SmoothParams& params) {
  params.validate();
  require_non_empty(distance.rows(), distance.cols(), "distance");
  if (path.rows() == 0) throw std::invalid_argument("path must have at least one point");
  for (Index i = 0; i < path.rows(); ++i) {
    if (!path.row(i).allFinite()) throw std::invalid_argument("path points must be finite");
  }
  SmoothResult result;
  result.before = path_metrics(path, distance, potential);
  const Index n = path.rows();
  for (Index i = 0; i + 1 < n; ++i) {
    if (segment_clearance(distance, path.row(i), path.row(i + 1)) == -kInf) {
      throw std::invalid_argument("path leaves the grid of the distance transform");
    }
  }
  if (clearance_at(distance, path.row(0)) == -kInf) {
    throw std::invalid_argument("path leaves the grid of the distance transform");
  }
  // The bound: the input's own clearance as its metrics report it, the least over its points.
  const double bound = params.min_clearance < 0.0 ? result.before.min_clearance : params.min_clearance;
  result.min_clearance = bound;
  // A new segment, or a moved point's segments, must clear the bound exactly.
  const auto clears = [&](const Point& a, const Point& b) {
    return acceptable(segment_clearance(distance, a, b), bound);
  };

  // Step 1: shortcutting. From point i, the farthest j whose straight segment clears the
  // bound is kept next; where none does, the input's own segment i -> i + 1 is kept.
  std::vector<Point> kept{path.row(0)};
  std::vector<bool> cleared;  // whether each kept segment clears the bound
  for (Index i = 0; i + 1 < n;) {
    Index next = i + 1;
    for (Index j = n - 1; j > i; --j) {
      if (clears(path.row(i), path.row(j))) {
        next = j;
        break;
      }
    }
    cleared.push_back(next != i + 1 || clears(path.row(i), path.row(i + 1)));
    kept.push_back(path.row(next));
    i = next;
  }
  result.shortcut_points = static_cast<Index>(kept.size());

  // Step 2: resample every `spacing` cells the segments that clear the bound (their new
  // points then clear it too), keeping the shortcut's corners; then smooth.
  std::vector<Point> p{kept.front()};
  for (std::size_t k = 1; k < kept.size(); ++k) {
    const Point a = kept[k - 1], b = kept[k];
    const auto pieces = cleared[k - 1] ? std::max<Index>(1, static_cast<Index>(std::ceil((b - a).norm() / params.spacing))) : 1;
    for (Index s = 1; s <= pieces; ++s) {
      p.push_back(a + (static_cast<double>(s) / static_cast<double>(pieces)) * (b - a));
    }
  }
  const std::vector<Point> original = p;
  for (int it = 0; it < params.iterations; ++it) {
    bool any = false;
    for (std::size_t k = 1; k + 1 < p.size(); ++k) {
      const Point moved = p[k] + params.smooth_weight * (p[k - 1] + p[k + 1] - 2.0 * p[k]) +
                          params.data_weight * (original[k] - p[k]);
      const double before = (p[k] - p[k - 1]).norm() + (p[k + 1] - p[k]).norm();
      const double after = (moved - p[k - 1]).norm() + (p[k + 1] - moved).norm();
      if (after > before || (moved - p[k]).squaredNorm() < 1e-24) continue;
      if (!clears(p[k - 1], moved) || !clears(moved, p[k + 1])) continue;
      p[k] = moved;
      any = true;
    }
    if (!any) break;  // converged
  }
  result.path.resize(static_cast<Index>(p.size()), 2);
  for (std::size_t k = 0; k < p.size(); ++k) result.path.row(static_cast<Index>(k)) = p[k];
  result.after = path_metrics(result.path, distance, potential);
  return result;
}

}  // namespace hapf
