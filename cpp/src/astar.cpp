#include "hapf/astar.hpp"

#include "hapf/distance_transform.hpp"

#include <cmath>
#include <limits>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hapf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSqrt2 = 1.41421356237309504880;

// Open-list entry. Ties on f go to the larger g (closer to the goal, fewer
// re-orderings), then to the smaller cell index, so that results are deterministic.
struct OpenEntry {
  double f;
  double g;
  Index cell;
};
struct OpenOrder {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.g != b.g) return a.g < b.g;
    return a.cell > b.cell;
  }
};

}  // namespace

const char* to_string(AStarStatus status) {
  switch (status) {
    case AStarStatus::REACHED: return "REACHED";
    case AStarStatus::NO_PATH: return "NO_PATH";
    case AStarStatus::START_BLOCKED: return "START_BLOCKED";
    case AStarStatus::GOAL_BLOCKED: return "GOAL_BLOCKED";
  }
  return "UNKNOWN";
}

const char* to_string(CostModel model) {
  switch (model) {
    case CostModel::ADDITIVE: return "additive";
    case CostModel::LENGTH_WEIGHTED: return "length_weighted";
    case CostModel::TRAPEZOID: return "trapezoid";
  }
  return "unknown";
}

CostModel cost_model_from_string(const std::string& name) {
  for (CostModel m : {CostModel::ADDITIVE, CostModel::LENGTH_WEIGHTED, CostModel::TRAPEZOID}) {
    if (name == to_string(m)) return m;
  }
  throw std::invalid_argument("cost_model must be 'additive', 'length_weighted' or 'trapezoid', got '" +
                              name + "'");
}

void AStarParams::validate() const {
  if (!(std::isfinite(potential_weight) && potential_weight >= 0.0)) {
    throw_invalid("potential_weight", "finite and >= 0", potential_weight);
  }
  if (connectivity != 4 && connectivity != 8) throw_invalid("connectivity", "4 or 8", connectivity);
  if (!(std::isfinite(heuristic_weight) && heuristic_weight >= 1.0)) {
    throw_invalid("heuristic_weight", "finite and >= 1", heuristic_weight);
  }
}

AStarPlanner::AStarPlanner(OccupancyMap occupancy, FieldMap potential, const AStarParams& params,
                           std::optional<FieldMap> distance)
    : occupancy_(occupancy),
      potential_(potential),
      distance_view_(distance),
      params_(params),
      rows_(occupancy.rows()),
      cols_(occupancy.cols()) {
  params_.validate();
  require_non_empty(rows_, cols_, "occupancy");
  if (potential.rows() != rows_ || potential.cols() != cols_) {
    throw std::invalid_argument("potential shape (" + std::to_string(potential.rows()) + ", " +
                                std::to_string(potential.cols()) + ") differs from occupancy shape (" +
                                std::to_string(rows_) + ", " + std::to_string(cols_) + ")");
  }
  if (distance && (distance->rows() != rows_ || distance->cols() != cols_)) {
    throw std::invalid_argument("distance shape differs from occupancy shape");
  }
  // The heuristic is admissible only if no free cell lowers the cost of a step below
  // its length, so the potential is checked once here rather than trusted.
  for (Index r = 0; r < rows_; ++r) {
    for (Index c = 0; c < cols_; ++c) {
      const double u = potential_(r, c);
      if (occupancy_(r, c) == 0 && !(std::isfinite(u) && u >= 0.0)) {
        std::ostringstream msg;
        msg << "potential must be finite and >= 0 on free cells, got " << u << " at (" << r
            << ", " << c << ")";
        throw std::invalid_argument(msg.str());
      }
    }
  }
  const auto n = static_cast<size_t>(rows_ * cols_);
  g_.assign(n, kInf);
  parent_.assign(n, -1);
  seen_.assign(n, 0);
  closed_.assign(n, 0);
}

AStarPlanner::AStarPlanner(const OccupancyArray& occupancy, const FieldArray& potential,
                           const AStarParams& params)
    : AStarPlanner(OccupancyMap(occupancy.data(), occupancy.rows(), occupancy.cols()),
                   FieldMap(potential.data(), potential.rows(), potential.cols()), params) {}

void AStarPlanner::set_params(const AStarParams& params) {
  params.validate();
  params_ = params;
}

FieldView AStarPlanner::distance() {
  if (distance_view_) return *distance_view_;
  if (distance_owned_.size() == 0) distance_owned_ = distance_transform(occupancy_);
  return distance_owned_;
}

double AStarPlanner::heuristic(Index cell, const Cell& goal) const {
  const double dr = std::fabs(static_cast<double>(cell / cols_ - goal.row));
  const double dc = std::fabs(static_cast<double>(cell % cols_ - goal.col));
  if (params_.connectivity == 4) return params_.heuristic_weight * (dr + dc);
  const double lo = std::min(dr, dc);
  const double hi = std::max(dr, dc);
  return params_.heuristic_weight * ((hi - lo) + kSqrt2 * lo);
}

bool AStarPlanner::move_allowed(Index r, Index c, const Move& m) const {
  const Index nr = r + m.dr;
  const Index nc = c + m.dc;
  if (nr < 0 || nr >= rows_ || nc < 0 || nc >= cols_ || occupancy_(nr, nc) != 0) return false;
  if (m.dr != 0 && m.dc != 0 && !params_.corner_cutting) {
    // No corner cutting (the MovingAI rule): both cells the diagonal passes must be free.
    return occupancy_(r + m.dr, c) == 0 && occupancy_(r, c + m.dc) == 0;
  }
  return true;
}

AStarResult AStarPlanner::plan(const Cell& start, const Cell& goal) {
  require_in_bounds(rows_, cols_, start, "start");
  require_in_bounds(rows_, cols_, goal, "goal");
  AStarResult result;
  result.cost = kInf;
  result.length = kInf;
  if (occupancy_(start.row, start.col) != 0) {
    result.status = AStarStatus::START_BLOCKED;
    return result;
  }
  if (occupancy_(goal.row, goal.col) != 0) {
    result.status = AStarStatus::GOAL_BLOCKED;
    return result;
  }

  // A new generation invalidates every entry of the previous query at once.
  if (++generation_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    generation_ = 1;
  }
  static constexpr Move kMoves[8] = {{-1, 0, 1.0},    {1, 0, 1.0},     {0, -1, 1.0},
                                     {0, 1, 1.0},     {-1, -1, kSqrt2}, {-1, 1, kSqrt2},
                                     {1, -1, kSqrt2}, {1, 1, kSqrt2}};
  const int move_count = params_.connectivity;
  const double lambda = params_.potential_weight;
  const CostModel model = params_.cost_model;
  const Index start_id = start.row * cols_ + start.col;
  const Index goal_id = goal.row * cols_ + goal.col;

  std::priority_queue<OpenEntry, std::vector<OpenEntry>, OpenOrder> open;
  g_[start_id] = 0.0;
  parent_[start_id] = -1;
  seen_[start_id] = generation_;
  open.push({heuristic(start_id, goal), 0.0, start_id});

  // Algorithm 2, lines 6-15.
  bool reached = false;
  while (!open.empty()) {
    // Step 1: pop the open cell with the lowest f.
    const OpenEntry top = open.top();
    open.pop();
    const Index cur = top.cell;
    // Lazy deletion: an entry superseded by a cheaper push is skipped.
    if (closed_[cur] == generation_ || top.g > g_[cur]) continue;
    closed_[cur] = generation_;
    ++result.expansions;
    // Step 2: the goal popped is optimal (consistent heuristic).
    if (cur == goal_id) {
      reached = true;
      break;
    }
    // Step 3: relax every allowed neighbour with the model's edge cost.
    const Index r = cur / cols_;
    const Index c = cur % cols_;
    const double u_here = potential_(r, c);
    for (int k = 0; k < move_count; ++k) {
      const Move& m = kMoves[k];
      if (!move_allowed(r, c, m)) continue;
      const Index next = cur + m.dr * cols_ + m.dc;
      if (closed_[next] == generation_) continue;
      const double u_next = potential_(r + m.dr, c + m.dc);
      double step_cost = 0.0;
      switch (model) {
        case CostModel::ADDITIVE: step_cost = m.length + lambda * u_next; break;
        case CostModel::LENGTH_WEIGHTED: step_cost = m.length * (1.0 + lambda * u_next); break;
        case CostModel::TRAPEZOID:
          step_cost = m.length * (1.0 + lambda * 0.5 * (u_here + u_next));
          break;
      }
      const double tentative = g_[cur] + step_cost;
      if (seen_[next] != generation_ || tentative < g_[next]) {
        seen_[next] = generation_;
        g_[next] = tentative;
        parent_[next] = cur;
        open.push({tentative + heuristic(next, goal), tentative, next});
      }
    }
  }

  if (params_.record_expanded) {
    result.expanded.resize(rows_, cols_);
    for (Index i = 0; i < rows_ * cols_; ++i) {
      result.expanded.data()[i] = closed_[i] == generation_ ? 1 : 0;
    }
  }
  if (!reached) {
    result.status = AStarStatus::NO_PATH;
    return result;
  }

  // Step 4: walk the parents back from the goal.
  result.status = AStarStatus::REACHED;
  result.cost = g_[goal_id];
  Index count = 1;
  for (Index v = goal_id; v != start_id; v = parent_[v]) ++count;
  result.path.resize(count, 2);
  Index straight = 0;
  Index diagonal = 0;
  Index i = count - 1;
  for (Index v = goal_id;; v = parent_[v], --i) {
    result.path(i, 0) = v / cols_;
    result.path(i, 1) = v % cols_;
    if (v == start_id) break;
    const Index p = parent_[v];
    ((p / cols_ != v / cols_) && (p % cols_ != v % cols_)) ? ++diagonal : ++straight;
  }
  // Counted, not summed, so the length is exactly a + b sqrt 2.
  result.length = static_cast<double>(straight) + kSqrt2 * static_cast<double>(diagonal);
  if (params_.compute_metrics) {
    result.metrics = path_metrics(result.path.cast<double>(), distance(), potential_);
  }
  return result;
}

AStarResult plan_astar(OccupancyView occupancy, FieldView potential, const Cell& start,
                       const Cell& goal, const AStarParams& params) {
  OccupancyArray occ_storage;
  FieldArray pot_storage;
  AStarPlanner planner(packed_view(occupancy, occ_storage), packed_view(potential, pot_storage),
                       params);
  return planner.plan(start, goal);
}

}  // namespace hapf
