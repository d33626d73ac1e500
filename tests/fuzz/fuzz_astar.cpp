// libFuzzer target: A* against an independent Dijkstra on arbitrary small grids, every
// cost model, 4/8-connectivity, with and without corner cutting. An invalid potential
// value the search reads must be refused with std::invalid_argument; one it never reads
// cannot change its run, so its result must then be Dijkstra's with those values made
// valid (and large). Bytes: rows, cols (1-12), model, flags, lambda, start, goal, then per
// cell an occupancy bit and a potential byte (254: -1, 255: NaN).
#include "hapf/astar.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <vector>

namespace {
using namespace hapf;

double dijkstra(const OccupancyArray& occ, const FieldArray& u, Cell s, Cell t, const AStarParams& p) {
  const Index rows = occ.rows(), cols = occ.cols();
  std::vector<double> dist(static_cast<std::size_t>(rows * cols), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  dist[static_cast<std::size_t>(s.row * cols + s.col)] = 0;
  q.push({0, s.row * cols + s.col});
  while (!q.empty()) {
    const auto [d, v] = q.top();
    q.pop();
    if (d > dist[static_cast<std::size_t>(v)]) continue;
    const Index r = v / cols, c = v % cols;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if ((dr == 0 && dc == 0) || (p.connectivity == 4 && dr && dc)) continue;
        const Index nr = r + dr, nc = c + dc;
        if (nr < 0 || nr >= rows || nc < 0 || nc >= cols || occ(nr, nc)) continue;
        if (dr && dc && !p.corner_cutting && (occ(r + dr, c) || occ(r, c + dc))) continue;
        const double L = (dr && dc) ? std::sqrt(2.0) : 1.0;
        const double lam = p.potential_weight;
        double w = L * (1 + lam * u(nr, nc));
        if (p.cost_model == CostModel::ADDITIVE) w = L + lam * u(nr, nc);
        if (p.cost_model == CostModel::TRAPEZOID) w = L * (1 + lam * (u(r, c) + u(nr, nc)) / 2);
        const Index n = nr * cols + nc;
        if (d + w < dist[static_cast<std::size_t>(n)]) {
          dist[static_cast<std::size_t>(n)] = d + w;
          q.push({d + w, n});
        }
      }
    }
  }
  return dist[static_cast<std::size_t>(t.row * cols + t.col)];
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 9) return 0;
  const Index rows = 1 + data[0] % 12, cols = 1 + data[1] % 12;
  AStarParams p;
  p.cost_model = static_cast<CostModel>(data[2] % 3);
  p.connectivity = (data[3] & 1) ? 4 : 8;
  p.corner_cutting = (data[3] & 2) != 0;
  p.potential_weight = data[4] / 32.0;
  const Cell s{data[5] % rows, data[6] % cols};
  const Cell t{data[7] % rows, data[8] % cols};
  OccupancyArray occ(rows, cols);
  FieldArray u(rows, cols);
  bool invalid = false;
  for (Index i = 0; i < occ.size(); ++i) {
    const std::size_t at = 9 + 2 * static_cast<std::size_t>(i);
    occ.data()[i] = at < size ? data[at] & 1 : 0;
    const std::uint8_t v = at + 1 < size ? data[at + 1] : 0;
    u.data()[i] = v == 255 ? std::nan("") : v == 254 ? -1.0 : v / 16.0;
    invalid |= occ.data()[i] == 0 && (v == 255 || v == 254);
  }
  AStarResult r;
  try {
    r = plan_astar(occ, u, s, t, p);
  } catch (const std::invalid_argument&) {
    if (!invalid) __builtin_trap();  // refused a valid potential
    return 0;
  }
  if (occ(s.row, s.col) || occ(t.row, t.col)) {
    if (r.status != PlanStatus::START_BLOCKED && r.status != PlanStatus::GOAL_BLOCKED) __builtin_trap();
    return 0;
  }
  // Accepted: the bad values were never read, so the same run would follow from any valid
  // ones there; large ones keep Dijkstra's optimum off those cells, as A*'s was.
  FieldArray valid = u;
  for (Index i = 0; i < valid.size(); ++i) {
    if (occ.data()[i] == 0 && !(valid.data()[i] >= 0.0 && std::isfinite(valid.data()[i]))) valid.data()[i] = 1e6;
  }
  const double want = dijkstra(occ, valid, s, t, p);
  if (std::isinf(want) != (r.status == PlanStatus::NO_PATH)) __builtin_trap();
  if (!std::isinf(want) && std::fabs(r.cost - want) > 1e-9 * std::fmax(1.0, want)) __builtin_trap();
  if (r.expansions > occ.size()) __builtin_trap();
  return 0;
}
