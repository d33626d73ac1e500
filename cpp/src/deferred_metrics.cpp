#include "hapf/deferred_metrics.hpp"

#include "hapf/distance_transform.hpp"

#include <stdexcept>

namespace hapf {

std::shared_ptr<DeferredMetrics> DeferredMetrics::of_path(const PathArray& path, OccupancyView occupancy,
                                                          FieldView potential) {
  if (occupancy.rows() != potential.rows() || occupancy.cols() != potential.cols()) {
    throw std::invalid_argument("DeferredMetrics: occupancy and potential shapes differ");
  }
  // Why copy the occupancy and only the potential's samples: the caller's arrays may change
  // before the metrics are read, and the map is 1 byte a cell where the potential is 8.
  auto occ = std::make_shared<OccupancyArray>(occupancy);
  auto u = std::make_shared<std::vector<double>>(path_samples(path, potential));
  return std::make_shared<DeferredMetrics>([path, occ, u] {
    if (path.rows() == 0) return PathMetrics{};
    const FieldArray distance = distance_transform(*occ);
    return path_metrics(path, path_samples(path, distance), *u, path_collision_free(path, distance));
  });
}

}  // namespace hapf
