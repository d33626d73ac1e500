#include "hapf/lidar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>

namespace hapf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

void require_finite(double v, const char* what) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string(what) + " must be finite");
}

// The beams [first, last] whose directions may meet a shape seen from the sensor within
// the half-angle `half` about the bearing `bearing`; empty (first > last) when none.
// Why: a scan of 720 beams among 20 shapes would otherwise test 14,400 pairs, when a
// shape a few metres away spans a handful of beams.
template <typename Each>
void beams_towards(const LidarParams& p, double yaw, double bearing, double half, Each&& each) {
  const double step = p.fov / (p.beams - 1);
  const double start = yaw - 0.5 * p.fov;
  // The bearing's offset from the first beam, taken into [0, 2 pi).
  double offset = std::fmod(bearing - half - start, 2.0 * kPi);
  if (offset < 0.0) offset += 2.0 * kPi;
  const double span = 2.0 * half;
  // A wide shape (or a sensor inside it) may be met by any beam.
  if (span >= p.fov || half >= 0.5 * kPi) {
    for (int i = 0; i < p.beams; ++i) each(i);
    return;
  }
  // The arc [offset, offset + span], seen once at offset and once wrapped by 2 pi.
  for (const double base : {offset, offset - 2.0 * kPi}) {
    const int first = std::max(0, static_cast<int>(std::ceil((base - 1e-12) / step)));
    const int last = std::min(p.beams - 1, static_cast<int>(std::floor((base + span + 1e-12) / step)));
    for (int i = first; i <= last; ++i) each(i);
  }
}

}  // namespace

void beam_directions(const LidarParams& params, double yaw, std::vector<double>& cos_out,
                     std::vector<double>& sin_out) {
  struct Table {
    int beams = 0;
    double fov = 0.0;
    std::vector<double> c, s;
  };
  thread_local Table table;
  if (table.beams != params.beams || table.fov != params.fov) {
    table.beams = params.beams;
    table.fov = params.fov;
    table.c.resize(static_cast<size_t>(params.beams));
    table.s.resize(static_cast<size_t>(params.beams));
    for (int i = 0; i < params.beams; ++i) {
      const double a = i * params.fov / (params.beams - 1);
      table.c[static_cast<size_t>(i)] = std::cos(a);
      table.s[static_cast<size_t>(i)] = std::sin(a);
    }
  }
  const double first = yaw - 0.5 * params.fov;
  const double c0 = std::cos(first), s0 = std::sin(first);
  cos_out.resize(static_cast<size_t>(params.beams));
  sin_out.resize(static_cast<size_t>(params.beams));
  for (size_t i = 0; i < cos_out.size(); ++i) {
    cos_out[i] = c0 * table.c[i] - s0 * table.s[i];
    sin_out[i] = s0 * table.c[i] + c0 * table.s[i];
  }
}

void LidarParams::validate() const {
  validate_params(*this);
  if (!(range_min < range_max)) {
    throw std::invalid_argument("range_min must be < range_max, got " + std::to_string(range_min) +
                                " and " + std::to_string(range_max));
  }
}

double ray_disc_distance(double x, double y, double dx, double dy, const Disc& disc) {
  // |o + t d - c|^2 = r^2 with |d| = 1: t^2 + 2 b t + c = 0.
  const double ox = x - disc.x, oy = y - disc.y;
  const double b = ox * dx + oy * dy;
  const double c = ox * ox + oy * oy - disc.radius * disc.radius;
  if (c <= 0.0) return 0.0;  // inside
  if (b >= 0.0) return kInf;  // moving away
  const double disc_ = b * b - c;
  if (disc_ < 0.0) return kInf;
  // The nearer root, as c / q (Numerical Recipes' stable form) to keep its digits.
  const double q = -b + std::sqrt(disc_);
  return c / q;
}

double ray_box_distance(double x, double y, double dx, double dy, const Box& box) {
  const double lo[2] = {box.x - 0.5 * box.width, box.y - 0.5 * box.height};
  const double hi[2] = {box.x + 0.5 * box.width, box.y + 0.5 * box.height};
  const double o[2] = {x, y}, d[2] = {dx, dy};
  double t0 = 0.0, t1 = kInf;
  for (int a = 0; a < 2; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < lo[a] || o[a] > hi[a]) return kInf;
      continue;
    }
    const double u = (lo[a] - o[a]) / d[a], v = (hi[a] - o[a]) / d[a];
    t0 = std::max(t0, std::min(u, v));
    t1 = std::min(t1, std::max(u, v));
  }
  return t0 <= t1 ? t0 : kInf;
}

std::vector<double> lidar_scan(const OccupancyView& occupancy, const GridFrame& frame,
                               const Pose2& pose, const std::vector<Disc>& discs,
                               const std::vector<Box>& boxes, const LidarParams& params,
                               const BlockOccupancy* blocks, std::vector<int>* hits) {
  params.validate();
  if (occupancy.rows() != frame.rows || occupancy.cols() != frame.cols) {
    throw std::invalid_argument("lidar_scan: the occupancy's shape differs from the frame's");
  }
  if (!(std::isfinite(frame.resolution) && frame.resolution > 0.0)) {
    throw_invalid("resolution", "finite and > 0", frame.resolution);
  }
  require_finite(frame.origin_x, "origin x");
  require_finite(frame.origin_y, "origin y");
  require_finite(pose.x, "pose x");
  require_finite(pose.y, "pose y");
  require_finite(pose.yaw, "pose yaw");
  for (const Disc& d : discs) {
    require_finite(d.x + d.y, "a disc's centre");
    if (!(std::isfinite(d.radius) && d.radius > 0.0)) throw_invalid("disc radius", "finite and > 0", d.radius);
  }
  for (const Box& b : boxes) {
    require_finite(b.x + b.y, "a box's centre");
    if (!(std::isfinite(b.width) && b.width > 0.0 && std::isfinite(b.height) && b.height > 0.0)) {
      throw std::invalid_argument("a box's width and height must be finite and > 0");
    }
  }
  const int n = params.beams;
  std::vector<double> ranges(static_cast<size_t>(n), kInf);
  std::vector<int> shape_of(hits ? static_cast<size_t>(n) : 0, -1);
  int shape_index = 0;
  std::vector<double> cos_, sin_;
  beam_directions(params, pose.yaw, cos_, sin_);
  // 1. The shapes, each on the beams its bearing and angular size can meet.
  const auto shape_pass = [&](double cx, double cy, double bound, auto&& distance) {
    const double dist = std::hypot(cx - pose.x, cy - pose.y);
    if (dist - bound > params.range_max) return;
    const double half = dist > bound ? std::asin(bound / dist) : kPi;
    beams_towards(params, pose.yaw, std::atan2(cy - pose.y, cx - pose.x), half, [&](int i) {
      const size_t k = static_cast<size_t>(i);
      const double d = distance(cos_[k], sin_[k]);
      if (d < ranges[k]) {
        ranges[k] = d;
        if (hits) shape_of[k] = shape_index;
      }
    });
  };
  for (const Disc& d : discs) {
    shape_pass(d.x, d.y, d.radius, [&](double dx, double dy) {
      return ray_disc_distance(pose.x, pose.y, dx, dy, d);
    });
    ++shape_index;
  }
  for (const Box& b : boxes) {
    shape_pass(b.x, b.y, 0.5 * std::hypot(b.width, b.height), [&](double dx, double dy) {
      return ray_box_distance(pose.x, pose.y, dx, dy, b);
    });
    ++shape_index;
  }
  // 2. The grid, each ray only as far as its nearest shape (or range_max).
  std::optional<BlockOccupancy> made;
  if (!blocks) made.emplace(occupancy, frame);
  const BlockOccupancy& cells = blocks ? *blocks : *made;
  for (int i = 0; i < n; ++i) {
    const size_t k = static_cast<size_t>(i);
    const double reach = std::min(ranges[k], params.range_max);
    const double cell = first_occupied_hit(occupancy, frame, cells, pose.x, pose.y, cos_[k], sin_[k], reach);
    if (cell < ranges[k]) {
      ranges[k] = cell;
      if (hits) shape_of[k] = -1;
    }
  }
  // 3. REP 117: out of range as +-inf, then the noise on the hits.
  std::mt19937_64 rng(static_cast<std::uint64_t>(params.seed));
  std::normal_distribution<double> noise(0.0, params.noise_std);
  for (double& r : ranges) {
    if (r > params.range_max) {
      r = kInf;
      continue;
    }
    if (params.noise_std > 0.0) r = std::max(0.0, r + noise(rng));
    if (r < params.range_min) r = -kInf;
    else if (r > params.range_max) r = kInf;
  }
  for (size_t k = 0; k < shape_of.size(); ++k) {
    if (!std::isfinite(ranges[k])) shape_of[k] = -1;  // out of range: nothing seen
  }
  if (hits) *hits = std::move(shape_of);
  return ranges;
}

}  // namespace hapf
