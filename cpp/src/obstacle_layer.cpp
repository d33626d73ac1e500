#include "hapf/obstacle_layer.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hapf {
namespace {

// The cells as an (N, 2) list of (row, col), for DynamicMap::update.
CellList cell_list(const std::vector<Cell>& cells) {
  CellList out(static_cast<Index>(cells.size()), 2);
  for (size_t k = 0; k < cells.size(); ++k) {
    out(static_cast<Index>(k), 0) = cells[k].row;
    out(static_cast<Index>(k), 1) = cells[k].col;
  }
  return out;
}

}  // namespace

ObstacleLayer::ObstacleLayer(const OccupancyView& static_occupancy, const GridFrame& frame,
                             const ObstacleLayerParams& params)
    : static_(static_occupancy), frame_(frame), params_(params) {
  params_.validate();
  if (static_.rows() != frame.rows || static_.cols() != frame.cols) {
    throw std::invalid_argument("ObstacleLayer: the occupancy's shape differs from the frame's");
  }
  if (!(std::isfinite(frame.resolution) && frame.resolution > 0.0)) {
    throw_invalid("resolution", "finite and > 0", frame.resolution);
  }
  marks_ = OccupancyArray::Zero(static_.rows(), static_.cols());
  marked_at_.setZero(static_.rows(), static_.cols());
}

bool ObstacleLayer::young(Index r, Index c, std::int64_t updates) const {
  const std::int64_t since = updates_ - updates;
  if (!marks_(r, c) || marked_at_(r, c) <= since) return false;
  // Standing: a static cell, or a mark older than `updates`. A young mark beside a standing
  // cell is the lidar's noise at that thing's face (a hit on a cell's edge lands in front
  // of it half the time), not something on the move.
  const auto standing = [&](Index rr, Index cc) {
    return static_(rr, cc) != 0 || (marks_(rr, cc) != 0 && marked_at_(rr, cc) <= since);
  };
  const Index rows = marks_.rows(), cols = marks_.cols();
  return !((r > 0 && standing(r - 1, c)) || (r + 1 < rows && standing(r + 1, c)) ||
           (c > 0 && standing(r, c - 1)) || (c + 1 < cols && standing(r, c + 1)));
}

OccupancyArray ObstacleLayer::young_marks(std::int64_t updates) const {
  if (updates < 0) throw std::invalid_argument("young_marks: updates must be >= 0");
  OccupancyArray out = OccupancyArray::Zero(marks_.rows(), marks_.cols());
  for (Index r = 0; r < marks_.rows(); ++r) {
    for (Index c = 0; c < marks_.cols(); ++c) out(r, c) = young(r, c, updates) ? 1 : 0;
  }
  return out;
}

MapUpdate ObstacleLayer::update(DynamicMap& map, const Pose2& sensor,
                                const std::vector<double>& ranges, const LidarParams& lidar) {
  lidar.validate();
  if (static_cast<Index>(ranges.size()) != lidar.beams) {
    throw std::invalid_argument("ObstacleLayer.update: " + std::to_string(ranges.size()) +
                                " ranges for " + std::to_string(lidar.beams) + " beams");
  }
  if (map.rows() != frame_.rows || map.cols() != frame_.cols) {
    throw std::invalid_argument("ObstacleLayer.update: the map's shape differs from the layer's");
  }
  if (!std::isfinite(sensor.x) || !std::isfinite(sensor.y) || !std::isfinite(sensor.yaw)) {
    throw std::invalid_argument("ObstacleLayer.update: the sensor pose must be finite");
  }
  ++updates_;
  // Nav2 clears, then marks; a cell both cleared and marked by one scan stays marked (and
  // keeps the age it had).
  std::vector<Cell> cleared, marked;
  std::vector<std::int64_t> cleared_at;
  const auto clear = [&](Index r, Index c) {
    if (marks_(r, c)) {
      marks_(r, c) = 0;
      cleared.push_back({r, c});
      cleared_at.push_back(marked_at_(r, c));
    }
  };
  std::vector<double> cos_, sin_;
  beam_directions(lidar, sensor.yaw, cos_, sin_);
  // 1. Clearing: every cell a ray crosses wholly before its hit, within raytrace_max_range.
  for (int i = 0; i < lidar.beams; ++i) {
    const size_t k = static_cast<size_t>(i);
    const double range = ranges[k];
    if (std::isnan(range) || range == -std::numeric_limits<double>::infinity()) continue;
    const double reach = std::min(range, params_.raytrace_max_range);
    traverse_grid_ray(frame_, sensor.x, sensor.y, cos_[k], sin_[k], reach,
                      [&](Index r, Index c, double, double t_exit) {
                        if (t_exit < range) clear(r, c);
                        return false;
                      });
  }
  // 2. Marking: the cell holding each hit nearer than obstacle_max_range.
  const double res = frame_.resolution;
  for (int i = 0; i < lidar.beams; ++i) {
    const size_t k = static_cast<size_t>(i);
    const double range = ranges[k];
    if (!std::isfinite(range) || range >= params_.obstacle_max_range) continue;
    // A hit lies on the boundary of the square it met: a hair further in names that cell.
    const double t = range + 1e-6 * res;
    const double hx = sensor.x + t * cos_[k], hy = sensor.y + t * sin_[k];
    if (!(hx >= frame_.origin_x && hy >= frame_.origin_y)) continue;
    const Cell cell = frame_.cell_of(hx, hy);
    const Index r = cell.row, c = cell.col;
    if (!in_bounds(frame_.rows, frame_.cols, cell)) continue;
    if (!marks_(r, c)) {
      marks_(r, c) = 1;
      marked_at_(r, c) = updates_;
      marked.push_back({r, c});
    }
  }
  // 3. The robot's map is the static map and the marks: apply what changed there.
  std::vector<Cell> occupied, freed;
  for (const Cell& cell : marked) {
    if (!static_(cell.row, cell.col)) occupied.push_back(cell);
  }
  for (size_t k = 0; k < cleared.size(); ++k) {
    const Cell& cell = cleared[k];
    if (!marks_(cell.row, cell.col)) {
      if (!static_(cell.row, cell.col)) freed.push_back(cell);
    } else {
      marked_at_(cell.row, cell.col) = cleared_at[k];  // cleared and marked again: as old as it was
    }
  }
  return map.update(cell_list(occupied), cell_list(freed));
}

MapUpdate ObstacleLayer::clear_beyond(DynamicMap& map, double x, double y, double reset_distance) {
  if (map.rows() != frame_.rows || map.cols() != frame_.cols) {
    throw std::invalid_argument("ObstacleLayer.clear_beyond: the map's shape differs from the layer's");
  }
  if (!std::isfinite(x) || !std::isfinite(y)) {
    throw std::invalid_argument("ObstacleLayer.clear_beyond: the point must be finite");
  }
  if (!(reset_distance >= 0.0) || !std::isfinite(reset_distance)) {
    throw std::invalid_argument("ObstacleLayer.clear_beyond: reset_distance must be finite and >= 0");
  }
  std::vector<Cell> freed;
  for (Index r = 0; r < frame_.rows; ++r) {
    for (Index c = 0; c < frame_.cols; ++c) {
      if (!marks_(r, c)) continue;
      const WorldPoint p = frame_.centre(r, c);
      if (std::hypot(p.x - x, p.y - y) <= reset_distance) continue;
      marks_(r, c) = 0;
      if (!static_(r, c)) freed.push_back({r, c});
    }
  }
  return map.update(CellList(0, 2), cell_list(freed));
}

}  // namespace hapf
