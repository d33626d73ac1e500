#include "hapf/reachability.hpp"

#include "hapf/grid_graph.hpp"
#include "hapf/memory.hpp"

#include <vector>

namespace hapf {

OccupancyArray reachable_cells(OccupancyView occupancy, const Cell& start, int connectivity,
                               bool corner_cutting) {
  require_non_empty(occupancy.rows(), occupancy.cols(), "occupancy");
  require_in_bounds(occupancy.rows(), occupancy.cols(), start, "start");
  if (connectivity != 4 && connectivity != 8) throw_invalid("connectivity", "4 or 8", connectivity);
  require_memory(occupancy.rows(), occupancy.cols(), 1.0 + 8.0, "reachable_cells");
  OccupancyArray storage;
  const OccupancyMap occ = packed_view(occupancy, storage);
  const GridGraph graph(occ, connectivity, corner_cutting);
  OccupancyArray seen = OccupancyArray::Zero(occ.rows(), occ.cols());
  const Index start_id = graph.id(start);
  if (!graph.is_free(start_id)) return seen;
  // Breadth-first: each cell is queued once, when first seen.
  std::vector<Index> queue{start_id};
  seen.data()[start_id] = 1;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Index id = queue[head];
    graph.for_each_successor(id, id / graph.cols(), id % graph.cols(), [&](int, Index next, Index, Index) {
      if (seen.data()[next] == 0) {
        seen.data()[next] = 1;
        queue.push_back(next);
      }
    });
  }
  return seen;
}

}  // namespace hapf
