#include "hapf/apf_planner.hpp"

#include "hapf/budget.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace hapf {
namespace {

using Point = Eigen::RowVector2d;

// The field's value at a real position: nearest cell, or bilinear over the four cells
// around it (clamped at the border).
double sample(FieldView f, const Point& p, GradientSampling mode) {
  const Index rows = f.rows();
  const Index cols = f.cols();
  if (mode == GradientSampling::NEAREST) {
    return f(static_cast<Index>(std::round(p(0))), static_cast<Index>(std::round(p(1))));
  }
  const double r = std::clamp(p(0), 0.0, static_cast<double>(rows - 1));
  const double c = std::clamp(p(1), 0.0, static_cast<double>(cols - 1));
  const Index r0 = std::min(static_cast<Index>(r), rows - 1);
  const Index c0 = std::min(static_cast<Index>(c), cols - 1);
  const Index r1 = std::min(r0 + 1, rows - 1);
  const Index c1 = std::min(c0 + 1, cols - 1);
  const double tr = r - static_cast<double>(r0);
  const double tc = c - static_cast<double>(c0);
  const double top = (1.0 - tc) * f(r0, c0) + tc * f(r0, c1);
  const double bottom = (1.0 - tc) * f(r1, c0) + tc * f(r1, c1);
  return (1.0 - tr) * top + tr * bottom;
}

// -grad U at p. Next to an obstacle whose potential is +inf the difference is infinite
// (or NaN between two such obstacles): the descent direction is then away from the
// infinite side, so an infinite component counts as +-1 and dominates the finite ones;
// NaN carries no direction and counts as 0.
Point descent_direction(const Fields& fields, const Point& p, GradientSampling mode) {
  Point g(-sample(fields.gradient_row, p, mode), -sample(fields.gradient_col, p, mode));
  if (std::isinf(g(0)) || std::isinf(g(1))) {
    for (int i = 0; i < 2; ++i) g(i) = std::isinf(g(i)) ? std::copysign(1.0, g(i)) : 0.0;
  }
  for (int i = 0; i < 2; ++i) {
    if (std::isnan(g(i))) g(i) = 0.0;
  }
  return g;
}

bool is_free(FieldView distance, const Point& p) {
  const double r = std::round(p(0));
  const double c = std::round(p(1));
  if (!(r >= 0.0 && r < static_cast<double>(distance.rows()) && c >= 0.0 &&
        c < static_cast<double>(distance.cols()))) {
    return false;
  }
  // Obstacles are exactly the cells at distance 0 from an obstacle.
  return distance(static_cast<Index>(r), static_cast<Index>(c)) > 0.0;
}

}  // namespace

ApfResult plan_apf(const Fields& fields, const Cell& start, const Cell& goal,
                   const ApfParams& params) {
  params.validate();
  const Index rows = fields.total.rows();
  const Index cols = fields.total.cols();
  require_in_bounds(rows, cols, start, "start");
  require_in_bounds(rows, cols, goal, "goal");

  const Point target(static_cast<double>(goal.row), static_cast<double>(goal.col));
  std::vector<Point> route{Point(static_cast<double>(start.row), static_cast<double>(start.col))};
  ApfResult result;
  std::int64_t iterations = 0;

  if (!is_free(fields.distance, route.back())) {
    result.status = PlanStatus::START_BLOCKED;
  } else {
    const Budget budget = Budget::steps(params.max_iterations, params.time_limit);
    // Algorithm 1, lines 10-14: while not at the goal and within budget, step down -grad U.
    for (;;) {
      const Point current = route.back();
      // Step 1: the goal test comes first, so a start inside the tolerance takes no step.
      if ((current - target).norm() <= params.goal_tolerance) {
        result.status = PlanStatus::REACHED;
        break;
      }
      if (const auto spent = budget.exhausted(iterations)) {  // MAX_ITERATIONS or TIME_LIMIT
        result.status = *spent;
        break;
      }
      // Step 2: the descent direction at the current position.
      const Point g = descent_direction(fields, current, params.sampling);
      const double norm = g.norm();
      if (norm <= params.gradient_tolerance) {
        result.status = PlanStatus::LOCAL_MINIMUM;
        break;
      }
      // Step 3: a step of fixed length along the normalised direction (UpdatePosition).
      const Point next = current + params.step * g / norm;
      if (!is_free(fields.distance, next)) {
        result.status = PlanStatus::COLLISION;
        break;
      }
      route.push_back(next);
      ++iterations;
      // Step 4: trapped in place? The window's oldest point must have been left behind.
      // Why this test: on a grid, descent around a minimum does not stop; it cycles
      // between a few cells, so a vanishing gradient alone would let it run to max_iterations.
      const auto window = static_cast<size_t>(params.oscillation_window);
      if (route.size() > window) {
        const Point& anchor = route[route.size() - 1 - window];
        bool stayed = true;
        for (size_t i = route.size() - window; i < route.size() && stayed; ++i) {
          stayed = (route[i] - anchor).norm() <= params.oscillation_radius;
        }
        if (stayed) {
          result.status = PlanStatus::OSCILLATION;
          break;
        }
      }
    }
  }

  result.iterations = iterations;
  result.path.resize(static_cast<Index>(route.size()), 2);
  for (size_t i = 0; i < route.size(); ++i) result.path.row(static_cast<Index>(i)) = route[i];
  result.stop_point = route.back();
  result.metrics = path_metrics(result.path, fields.distance, fields.total);
  return result;
}

}  // namespace hapf
