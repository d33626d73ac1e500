// Path metrics computed when first read. A one-shot search from Python returns its result
// with these instead of the metrics themselves, so that a call that never reads them does
// not pay for the distance transform they need (three times the search on map 1).
// The values are those path_metrics gives, computed from the same inputs.
#pragma once

#include "hapf/grid.hpp"
#include "hapf/path_metrics.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace hapf {

/// An occupancy grid kept as one bit a cell (set: occupied, any non-zero byte), row by row.
class OccupancyBits {
 public:
  /// The bits of `occupancy` (read once; the view may have a row stride).
  explicit OccupancyBits(OccupancyView occupancy);
  /// The grid back as bytes, 1 for an occupied cell and 0 for a free one.
  OccupancyArray unpack() const;
  /// Rows of the grid.
  Index rows() const { return rows_; }
  /// Columns of the grid.
  Index cols() const { return cols_; }

 private:
  Index rows_;
  Index cols_;
  Index words_per_row_;
  std::vector<std::uint64_t> words_;
};

/// Path metrics computed once, on the first get(); safe to read from several threads.
class DeferredMetrics {
 public:
  /// Metrics that `compute` gives when first asked for.
  explicit DeferredMetrics(std::function<PathMetrics()> compute) : compute_(std::move(compute)) {}

  /// Metrics of `path` on `occupancy` (kept now, as bits) and `potential` (sampled at the points now): path_metrics with the distance transform of the copy.
  static std::shared_ptr<DeferredMetrics> of_path(const PathArray& path, OccupancyView occupancy,
                                                  FieldView potential);
  /// The same from a map already kept as bits (`potential` must have its shape).
  static std::shared_ptr<DeferredMetrics> of_path(const PathArray& path,
                                                  std::shared_ptr<const OccupancyBits> occupancy,
                                                  FieldView potential);

  /// The metrics: computed on the first call, then kept.
  const PathMetrics& get() const {
    std::call_once(once_, [this] {
      value_ = compute_();
      compute_ = nullptr;  // what it held (a copy of the map) is no longer needed
    });
    return value_;
  }

 private:
  mutable std::function<PathMetrics()> compute_;
  mutable std::once_flag once_;
  mutable PathMetrics value_;
};

}  // namespace hapf
