// libFuzzer target: the Replanner (LPA* and D* Lite) after arbitrary edit sequences
// against A* from scratch. Bytes: rows, cols (2-24 each), a flags byte (cost model,
// connectivity, potential, corner cutting, search), the goal and the start (two bytes
// each), then edits of three bytes: row, col, and a flag whose low bit says occupied,
// whose bit 1 moves the start a row and whose bit 2 moves it one step along its last path.
#include "hapf/astar.hpp"
#include "hapf/distance_transform.hpp"
#include "hapf/replanner.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hapf;
  if (size < 7) return 0;
  const Index rows = 2 + data[0] % 23;
  const Index cols = 2 + data[1] % 23;
  const std::uint8_t flags = data[2];
  AStarParams ap;
  ap.cost_model = flags % 3 == 0   ? CostModel::ADDITIVE
                  : flags % 3 == 1 ? CostModel::LENGTH_WEIGHTED
                                   : CostModel::TRAPEZOID;
  ap.connectivity = (flags & 4) ? 4 : 8;
  ap.corner_cutting = flags & 8;
  ap.potential_weight = (flags & 16) ? 0.0 : 0.7;
  const bool total = !(flags & 32);
  FieldParams fp = FieldParams::paper_table2();
  fp.influence_distance = 4.0;
  const Cell goal{data[3] % rows, data[4] % cols};
  Cell start{data[5] % rows, data[6] % cols};
  DynamicMap map(OccupancyArray::Zero(rows, cols), 4.0);
  const ReplanSearch search = (flags & 64) ? ReplanSearch::DSTAR_LITE : ReplanSearch::LPA_STAR;
  Replanner planner(map, goal, fp, ap, total ? HybridPotential::TOTAL : HybridPotential::REPULSIVE,
                    search);
  CellList last_path(0, 2);
  AStarParams scratch = ap;
  scratch.compute_metrics = false;
  for (std::size_t at = 7; at + 3 <= size; at += 3) {
    CellList cell(1, 2);
    cell << data[at] % rows, data[at + 1] % cols;
    map.set_cells(cell, data[at + 2] & 1);
    if (data[at + 2] & 2) start.row = (start.row + 1) % rows;
    if ((data[at + 2] & 4) && last_path.rows() > 1) start = {last_path(1, 0), last_path(1, 1)};
    const ReplanResult got = planner.plan(start);
    last_path = got.path;
    if (map.occupancy()(start.row, start.col) || map.occupancy()(goal.row, goal.col)) continue;
    const FieldArray u = potential_field(distance_transform(map.occupancy()), goal, fp, total);
    const AStarResult want = plan_astar(map.occupancy(), u, start, goal, scratch);
    if (got.status != want.status) __builtin_trap();
    if (want.status == PlanStatus::REACHED && !(std::fabs(got.cost - want.cost) <= 1e-9 * want.cost)) {
      __builtin_trap();
    }
  }
  return 0;
}
