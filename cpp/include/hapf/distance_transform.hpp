// Exact Euclidean distance transform of an occupancy grid.
//
// Reference: P. F. Felzenszwalb and D. P. Huttenlocher, "Distance Transforms of
// Sampled Functions", Theory of Computing 8(19):415-428, 2012. The squared
// distance is separable: a 1-D pass along each column, then the lower envelope of
// parabolas along each row. Both passes are linear, so the transform is O(rows * cols).
#pragma once

#include "hapf/grid.hpp"

#include <atomic>
#include <cstdint>
#include <memory>

namespace hapf {

/// Bytes per cell a distance transform allocates at most on maps of 64 rows or more and up to 65536 columns (8.7 on the paper's map 1): the float64 output and its scratch (a band of column distances per thread, 8 bytes per band and column).
constexpr double kDistanceBytesPerCell = 12.5;

/// Distance in cells from each cell centre to the nearest obstacle centre; 0 on obstacles, +inf everywhere without obstacles (on the caller's thread below 2 Mi cells unless set_num_threads set a count).
FieldArray distance_transform(OccupancyView occupancy);

/// The same transform written into `out`, which must have the occupancy's shape.
void distance_transform_into(OccupancyView occupancy, Eigen::Ref<FieldArray> out);

/// Rows [row0, row1) of the transform only, into `out` ((row1 - row0) x cols): the column and row passes cover the bands of rows that hold them, and a pass over the occupancy the rest.
void distance_transform_rows_into(OccupancyView occupancy, Index row0, Index row1,
                                  Eigen::Ref<FieldArray> out);

/// The whole-map transform band by band, for a search that reads rows as it goes while other threads fill the rest (plan_hybrid); the same values as distance_transform.
/// Why: plan_hybrid's search ran on one core after the transform, while the other core
/// idled; with the bands computed on demand, the search starts as soon as the seeds are
/// known and a pool thread computes the bands it has not reached yet.
class BandedDistanceTransform {
 public:
  /// Computes the bands' seeds (steps 1a and 1b) of `occupancy` for `out` (its shape; both alive while this is); no row of `out` is final yet. Throws std::invalid_argument on a shape mismatch.
  BandedDistanceTransform(OccupancyView occupancy, Eigen::Ref<FieldArray> out);
  /// Waits for bands other threads are computing (every row final, or a band failed).
  ~BandedDistanceTransform();
  BandedDistanceTransform(const BandedDistanceTransform&) = delete;             ///< Not copyable: threads share it.
  BandedDistanceTransform& operator=(const BandedDistanceTransform&) = delete;  ///< Not copyable.

  /// True when a whole-map transform of `occupancy` would run on more than one thread (the rule of distance_transform): where banding pays.
  static bool runs_in_parallel(OccupancyView occupancy);

  /// Makes row r final: computes its band on this thread unless another has claimed it, else waits for that one; throws if that band failed.
  void ensure_row(Index r) {
    if (state_[static_cast<size_t>(r / band_)].load(std::memory_order_acquire) != kDone) ensure_band(r / band_);
  }
  /// Computes every band no thread has claimed, nearest to row `near` first, then waits for the rest: afterwards every row is final.
  void complete(Index near);
  /// Computes every band no thread has claimed: from the band of row `from` to that of row `toward`, then the bands beyond `from`, then those beyond `toward`, each run in that direction; then waits for the rest.
  void complete_from(Index from, Index toward);

 private:
  static constexpr std::uint8_t kFree = 0;
  static constexpr std::uint8_t kClaimed = 1;
  static constexpr std::uint8_t kDone = 2;
  static constexpr std::uint8_t kFailed = 3;
  void ensure_band(Index b);
  // Claims band b if it is free and computes it; false if another thread had claimed it.
  bool compute_if_free(Index b);
  // Waits until band b is no longer claimed; throws if it failed.
  void wait_for(Index b) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Index band_ = 1;
  Index bands_ = 0;
  std::unique_ptr<std::atomic<std::uint8_t>[]> state_;
};

}  // namespace hapf
