// The result core that every planner returns: status, path, metrics and work counters.
// Planners add what is theirs (a search's cost, a descent's stop point) by deriving from it,
// so callers read every result the same way.
#pragma once

#include "hapf/deferred_metrics.hpp"
#include "hapf/grid.hpp"
#include "hapf/path_metrics.hpp"
#include "hapf/plan_status.hpp"

#include <cstdint>
#include <memory>
#include <optional>

namespace hapf {

/// A path of cells, N x 2 (row, col).
using CellPath = Eigen::Matrix<std::int64_t, Eigen::Dynamic, 2, Eigen::RowMajor>;

/// What every planner's result carries; Path is CellPath for searches, PathArray for descents.
template <typename Path>
struct PlanResult {
  PlanStatus status = PlanStatus::NO_PATH;  ///< Why the run ended.
  Path path;                                ///< Start first; a search's is empty unless REACHED.
  PathMetrics metrics;                      ///< Measures of `path`, when computed.
  std::optional<std::int64_t> iterations;   ///< Steps taken, for planners that step; empty otherwise.
  std::optional<std::int64_t> expansions;   ///< Cells expanded, for searches; empty otherwise.
  OccupancyArray expanded;                  ///< 1 where a cell was expanded, when recorded; else empty.
  std::shared_ptr<const DeferredMetrics> deferred_metrics;  ///< When set, the metrics to read instead of `metrics`, computed on first read.

  /// The metrics: the deferred ones when set (computing them on the first call), else `metrics`.
  const PathMetrics& path_metrics() const { return deferred_metrics ? deferred_metrics->get() : metrics; }
};

}  // namespace hapf
