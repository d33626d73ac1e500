// A 2-D lidar: beams over a field of view, each stopping at the first thing it meets (an
// occupied cell's square, a disc or a box), so that what stands behind is unseen.
//
// Ranges follow REP 117 ("Specification for Laser Scan Range Values"): +inf where
// nothing is hit within range_max, -inf where the hit is nearer than range_min.
#pragma once

#include "hapf/grid.hpp"
#include "hapf/grid_ray.hpp"
#include "hapf/params.hpp"
#include "hapf/robot_model.hpp"
#include "hapf/shapes.hpp"

#include <cstdint>
#include <vector>

namespace hapf {

namespace rules {
/// A field of view in (0, 2 pi].
inline const Rule field_of_view{"in (0, 2 pi]", [](double v) { return v > 0.0 && v <= 6.283185307179586; }, {}};
/// At least 2 (beams at both ends of the field of view).
inline const Rule at_least_two{">= 2", [](double v) { return v >= 2.0; }, {}};
}  // namespace rules

// The lidar, X(type, name, default, rule, doc). The defaults are the BARN benchmark's
// Hokuyo UST-10 model: 720 beams over 270 degrees, 0.1 to 30 m.
#define HAPF_LIDAR_PARAMS(X)                                                                \
  X(int, beams, 720, rules::at_least_two,                                                  \
    "Beams; beam i points at yaw - fov/2 + i fov / (beams - 1).")                          \
  X(double, fov, 4.71238898038469, rules::field_of_view, "Field of view, radians.")        \
  X(double, range_min, 0.1, rules::finite_non_negative,                                    \
    "Metres: a nearer hit reads -inf (REP 117).")                                          \
  X(double, range_max, 30.0, rules::finite_positive,                                       \
    "Metres: no hit within it reads +inf (REP 117).")                                      \
  X(double, noise_std, 0.0, rules::finite_non_negative,                                    \
    "Metres: the standard deviation of the Gaussian noise on a hit's range.")              \
  X(std::int64_t, seed, 0, rules::count, "Seed of the noise.")

/// Parameters of a lidar.
struct LidarParams {
  HAPF_DECLARE_PARAMS(LidarParams, HAPF_LIDAR_PARAMS)

  /// Throws std::invalid_argument naming the first parameter out of range, or when range_min >= range_max.
  void validate() const;
  /// The direction (radians, map frame) of beam i from a sensor at heading `yaw`.
  double beam_angle(double yaw, int i) const { return yaw - 0.5 * fov + i * fov / (beams - 1); }
};

/// The unit directions (cos, sin) of the beams of `params` from a sensor at heading
/// `yaw`: each beam's offset from the first, from a table kept per thread for the last
/// (beams, fov) asked, turned by the first beam's angle. Why: a 720-beam scan otherwise
/// spends a fifth of its time in sin and cos.
void beam_directions(const LidarParams& params, double yaw, std::vector<double>& cos_out,
                     std::vector<double>& sin_out);

/// The ranges (metres) of one scan from the sensor at `pose` over the grid `frame` whose
/// occupancy is `occupancy` (nonzero: an obstacle), and the discs and boxes. Rays stop at
/// the first cell square, disc or box they meet; a sensor inside one reads 0 (so -inf
/// when range_min > 0). `blocks`, when given, must be the occupancy's (a Scene keeps
/// its static map's); else they are made for the call. `hits`, when given, receives for
/// each beam the shape its range came from (disc i as i, box j as discs.size() + j) or -1
/// (a cell, or nothing). Throws std::invalid_argument on a non-finite pose or shape.
std::vector<double> lidar_scan(const OccupancyView& occupancy, const GridFrame& frame,
                               const Pose2& pose, const std::vector<Disc>& discs,
                               const std::vector<Box>& boxes, const LidarParams& params,
                               const BlockOccupancy* blocks = nullptr,
                               std::vector<int>* hits = nullptr);

/// The distance along the unit ray (x, y) + t (dx, dy) at which it meets the disc (0 from
/// inside), or +inf.
double ray_disc_distance(double x, double y, double dx, double dy, const Disc& disc);
/// The distance along the unit ray at which it meets the box (0 from inside), or +inf.
double ray_box_distance(double x, double y, double dx, double dy, const Box& box);

}  // namespace hapf
