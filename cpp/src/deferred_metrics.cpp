#include "hapf/deferred_metrics.hpp"

#include "hapf/distance_transform.hpp"

#include <cstring>
#include <stdexcept>

namespace hapf {

std::shared_ptr<DeferredMetrics> DeferredMetrics::of_path(const PathArray& path, OccupancyView occupancy,
                                                          FieldView potential) {
  if (occupancy.rows() != potential.rows() || occupancy.cols() != potential.cols()) {
    throw std::invalid_argument("DeferredMetrics: occupancy and potential shapes differ");
  }
  // Why copy the occupancy and only the potential's samples: the caller's arrays may change
  // before the metrics are read, and the map is 1 byte a cell where the potential is 8.
  // Row by row with memcpy: Eigen's copy of a view with a run-time stride goes a byte at
  // a time, and took 140 us of a 0.77 ms one-shot query on map 1 (a memcpy: 18 us).
  auto occ = std::make_shared<OccupancyArray>(occupancy.rows(), occupancy.cols());
  for (Index r = 0; r < occupancy.rows(); ++r) {
    std::memcpy(occ->data() + r * occupancy.cols(), occupancy.data() + r * occupancy.outerStride(),
                static_cast<std::size_t>(occupancy.cols()));
  }
  auto u = std::make_shared<std::vector<double>>(path_samples(path, potential));
  return std::make_shared<DeferredMetrics>([path, occ, u] {
    if (path.rows() == 0) return PathMetrics{};
    const FieldArray distance = distance_transform(*occ);
    return path_metrics(path, path_samples(path, distance), *u, path_collision_free(path, distance));
  });
}

}  // namespace hapf
