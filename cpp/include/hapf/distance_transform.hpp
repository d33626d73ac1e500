// Exact Euclidean distance transform of an occupancy grid.
//
// Reference: P. F. Felzenszwalb and D. P. Huttenlocher, "Distance Transforms of
// Sampled Functions", Theory of Computing 8(19):415-428, 2012. The squared
// distance is separable: a 1-D pass along each column, then the lower envelope of
// parabolas along each row. Both passes are linear, so the transform is O(rows * cols).
#pragma once

#include "hapf/grid.hpp"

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

}  // namespace hapf
