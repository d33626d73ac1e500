#include "hapf/astar.hpp"

#include "hapf/distance_transform.hpp"
#include "hapf/memory.hpp"
#include "hapf/open_list.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace hapf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSqrt2 = 1.41421356237309504880;

constexpr int kMoveCount = 8;

}  // namespace

const char* to_string(AStarStatus status) {
  switch (status) {
    case AStarStatus::REACHED: return "REACHED";
    case AStarStatus::NO_PATH: return "NO_PATH";
    case AStarStatus::START_BLOCKED: return "START_BLOCKED";
    case AStarStatus::GOAL_BLOCKED: return "GOAL_BLOCKED";
    case AStarStatus::EXPANSION_LIMIT: return "EXPANSION_LIMIT";
    case AStarStatus::TIME_LIMIT: return "TIME_LIMIT";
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
  if (max_expansions < 0) throw_invalid("max_expansions", ">= 0 (0: no limit)", static_cast<double>(max_expansions));
  if (!(std::isfinite(time_limit) && time_limit >= 0.0)) {
    throw_invalid("time_limit", "finite and >= 0 (0: no limit)", time_limit);
  }
}

AStarPlanner::AStarPlanner(OccupancyMap occupancy, FieldMap potential, const AStarParams& params,
                           std::optional<FieldMap> distance, bool check_potential)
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
  // its length, so the potential is checked once here rather than trusted: a
  // branch-free pass over the rows, then a search for the culprit only if one failed.
  const auto bad = [&](Index r) {
    return ((occupancy_.row(r) == 0) &&
            !((potential_.row(r) >= 0.0) && (potential_.row(r) < kInf)))
        .any();
  };
  for (Index r = 0; check_potential && r < rows_; ++r) {
    if (!bad(r)) continue;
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
  // Open-list entries hold 32-bit cell indices.
  if (rows_ * cols_ > static_cast<Index>(std::numeric_limits<std::uint32_t>::max())) {
    throw std::invalid_argument("occupancy has more than 2^32 - 1 cells");
  }
  require_memory(rows_, cols_, 13.0, "AStarPlanner");  // g (8), move (1), stamp (4)
  const auto n = static_cast<size_t>(rows_ * cols_);
  g_.reset(new double[n]);
  from_.reset(new std::uint8_t[n]);
  stamp_.reset(static_cast<std::uint32_t*>(std::calloc(n, sizeof(std::uint32_t))));
  if (!stamp_) throw std::bad_alloc();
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

double AStarPlanner::heuristic(const Heuristic& h, Index row, Index col, const Cell& goal) {
  const double dr = std::fabs(static_cast<double>(row - goal.row));
  const double dc = std::fabs(static_cast<double>(col - goal.col));
  double estimate = 0.0;
  if (h.connectivity == 4) {
    estimate = dr + dc;
  } else {
    const double lo = std::min(dr, dc);
    estimate = (std::max(dr, dc) - lo) + kSqrt2 * lo;
  }
  if (h.cubic > 0.0) {
    const double x = std::max(0.0, std::sqrt(dr * dr + dc * dc) - kSqrt2);
    estimate += h.cubic * x * x * x;
  }
  return h.weight * estimate;
}

const AStarPlanner::Move* AStarPlanner::kMoves() {
  // Straight moves first: a 4-connected search uses the first four.
  static constexpr Move moves[kMoveCount] = {{-1, 0, 1.0},    {1, 0, 1.0},      {0, -1, 1.0},
                                             {0, 1, 1.0},     {-1, -1, kSqrt2}, {-1, 1, kSqrt2},
                                             {1, -1, kSqrt2}, {1, 1, kSqrt2}};
  return moves;
}

template <CostModel Model, typename OpenListType>
AStarStatus AStarPlanner::search(Index start_id, Index goal_id, const Cell& goal, const Heuristic& h,
                          double lambda, std::uint32_t open_mark, AStarResult& result) {
  const std::uint32_t closed_mark = open_mark + 1;
  const Move* moves = kMoves();
  const int move_count = params_.connectivity;
  const bool corner_cutting = params_.corner_cutting;
  const std::uint8_t* occ = occupancy_.data();
  const double* pot = potential_.data();
  // The state in locals: stores through them cannot change them, so the compiler keeps
  // them in registers instead of reloading the members after every store.
  double* g_at = g_.get();
  std::uint8_t* from_at = from_.get();
  std::uint32_t* stamp_at = stamp_.get();
  const Index rows = rows_;
  const Index cols = cols_;
  OpenListType open;
  open.reserve(1024);
  const auto push = [&](double f, double g, Index cell) {
    open.push(open_entry(f, g, static_cast<std::uint32_t>(cell)));
  };
  g_at[start_id] = 0.0;
  stamp_at[start_id] = open_mark;
  push(heuristic(h, start_id / cols, start_id % cols, goal), 0.0, start_id);
  const std::int64_t max_expansions = params_.max_expansions;
  const bool timed = params_.time_limit > 0.0;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(timed ? params_.time_limit : 0.0));

  // Algorithm 2, lines 6-15.
  while (!open.empty()) {
    // Step 1: pop the open cell with the lowest f.
    const std::uint32_t cur32 = open.pop().cell();
    const Index cur = cur32;
    // A closed cell's entry was superseded: the cheaper entry of the same cell has the
    // same h, hence a smaller f, popped first and closed it. So entries need no g.
    if (stamp_at[cur] == closed_mark) continue;
    // Step 2: the goal popped is optimal (consistent heuristic).
    if (cur == goal_id) {
      stamp_at[cur] = closed_mark;
      ++result.expansions;
      return AStarStatus::REACHED;
    }
    // Bounded work: the limits are checked before an expansion; the clock only every
    // 1024 expansions, so that it costs nothing measurable.
    if (max_expansions > 0 && result.expansions >= max_expansions) return AStarStatus::EXPANSION_LIMIT;
    if (timed && (result.expansions & 1023) == 0 && std::chrono::steady_clock::now() > deadline) {
      return AStarStatus::TIME_LIMIT;
    }
    stamp_at[cur] = closed_mark;
    ++result.expansions;
    // Step 3: relax every allowed neighbour with the model's edge cost.
    // A 32-bit division: the cell index fits (checked at construction), and it is
    // several times cheaper than a 64-bit one.
    const Index r = cur32 / static_cast<std::uint32_t>(cols);
    const Index c = cur - r * cols;
    // Only border cells need bounds checks on their neighbours.
    const bool inner = r > 0 && c > 0 && r + 1 < rows && c + 1 < cols;
    const double u_here = pot[cur];
    const double g_here = g_at[cur];
    for (int k = 0; k < move_count; ++k) {
      const Move& m = moves[k];
      const Index nr = r + m.dr;
      const Index nc = c + m.dc;
      if (!inner && (nr < 0 || nr >= rows || nc < 0 || nc >= cols)) continue;
      const Index next = cur + m.dr * cols + m.dc;
      if (occ[next] != 0) continue;
      // No corner cutting (the MovingAI rule): both cells the diagonal passes must be free.
      if (k >= 4 && !corner_cutting && (occ[cur + m.dr * cols] != 0 || occ[cur + m.dc] != 0)) {
        continue;
      }
      const std::uint32_t mark = stamp_at[next];
      if (mark == closed_mark) continue;
      const double u_next = pot[next];
      double step_cost;
      if constexpr (Model == CostModel::ADDITIVE) {
        step_cost = m.length + lambda * u_next;
      } else if constexpr (Model == CostModel::LENGTH_WEIGHTED) {
        step_cost = m.length * (1.0 + lambda * u_next);
      } else {
        step_cost = m.length * (1.0 + lambda * 0.5 * (u_here + u_next));
      }
      const double tentative = g_here + step_cost;
      if (mark != open_mark || tentative < g_at[next]) {
        stamp_at[next] = open_mark;
        g_at[next] = tentative;
        from_at[next] = static_cast<std::uint8_t>(k);
        push(tentative + heuristic(h, nr, nc, goal), tentative, next);
      }
    }
  }
  return AStarStatus::NO_PATH;
}

AStarResult AStarPlanner::plan(const Cell& start, const Cell& goal, double attractive_gain) {
  require_in_bounds(rows_, cols_, start, "start");
  require_in_bounds(rows_, cols_, goal, "goal");
  if (!(std::isfinite(attractive_gain) && attractive_gain >= 0.0)) {
    throw_invalid("attractive_gain", "finite and >= 0", attractive_gain);
  }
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
  if (++generation_ >= (1u << 31)) {
    std::fill(stamp_.get(), stamp_.get() + rows_ * cols_, 0u);
    generation_ = 1;
  }
  const std::uint32_t open_mark = 2 * generation_;
  const std::uint32_t closed_mark = open_mark + 1;
  const double lambda = params_.potential_weight;
  const CostModel model = params_.cost_model;
  const double cubic_divisor = model == CostModel::ADDITIVE ? 6.0 * kSqrt2 : 6.0;
  const Heuristic h{params_.heuristic_weight, lambda * attractive_gain / cubic_divisor,
                    params_.connectivity};
  const Index start_id = start.row * cols_ + start.col;
  const Index goal_id = goal.row * cols_ + goal.col;

  // The radix heap needs f never to decrease along the search: true of every
  // heuristic here at weight 1 (consistent), not of a weighted one.
  const auto run = [&](auto model_tag) {
    constexpr CostModel kModel = decltype(model_tag)::value;
    if (h.weight == 1.0) {
      return search<kModel, RadixHeap>(start_id, goal_id, goal, h, lambda, open_mark, result);
    }
    return search<kModel, FourAryHeap>(start_id, goal_id, goal, h, lambda, open_mark, result);
  };
  AStarStatus status = AStarStatus::NO_PATH;
  switch (model) {
    case CostModel::ADDITIVE:
      status = run(std::integral_constant<CostModel, CostModel::ADDITIVE>{});
      break;
    case CostModel::LENGTH_WEIGHTED:
      status = run(std::integral_constant<CostModel, CostModel::LENGTH_WEIGHTED>{});
      break;
    case CostModel::TRAPEZOID:
      status = run(std::integral_constant<CostModel, CostModel::TRAPEZOID>{});
      break;
  }

  if (params_.record_expanded) {
    result.expanded.resize(rows_, cols_);
    for (Index i = 0; i < rows_ * cols_; ++i) {
      result.expanded.data()[i] = stamp_[i] == closed_mark ? 1 : 0;
    }
  }
  if (status != AStarStatus::REACHED) {
    result.status = status;
    return result;
  }

  // Step 4: walk the recorded moves back from the goal.
  result.status = AStarStatus::REACHED;
  result.cost = g_[goal_id];
  const auto previous = [&](Index v) {
    const Move& m = kMoves()[from_[v]];
    return v - m.dr * cols_ - m.dc;
  };
  Index count = 1;
  for (Index v = goal_id; v != start_id; v = previous(v)) ++count;
  result.path.resize(count, 2);
  Index straight = 0;
  Index diagonal = 0;
  Index i = count - 1;
  for (Index v = goal_id;; v = previous(v), --i) {
    result.path(i, 0) = v / cols_;
    result.path(i, 1) = v % cols_;
    if (v == start_id) break;
    (from_[v] >= 4) ? ++diagonal : ++straight;
  }
  // Counted, not summed, so the length is exactly a + b sqrt 2.
  result.length = static_cast<double>(straight) + kSqrt2 * static_cast<double>(diagonal);
  if (params_.compute_metrics) {
    result.metrics = path_metrics(result.path.cast<double>(), distance(), potential_);
  }
  return result;
}

AStarResult plan_astar(OccupancyView occupancy, FieldView potential, const Cell& start,
                       const Cell& goal, const AStarParams& params, double attractive_gain) {
  OccupancyArray occ_storage;
  FieldArray pot_storage;
  AStarPlanner planner(packed_view(occupancy, occ_storage), packed_view(potential, pot_storage),
                       params);
  return planner.plan(start, goal, attractive_gain);
}

}  // namespace hapf
