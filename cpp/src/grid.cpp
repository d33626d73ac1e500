#include "hapf/grid.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace hapf {

void require_in_bounds(Index rows, Index cols, const Cell& cell, const char* what) {
  if (!in_bounds(rows, cols, cell)) {
    throw std::out_of_range(std::string(what) + " (" + std::to_string(cell.row) + ", " +
                            std::to_string(cell.col) + ") is off the " + std::to_string(rows) +
                            " x " + std::to_string(cols) + " grid");
  }
}

void throw_invalid(const char* name, const char* rule, double value) {
  std::ostringstream msg;
  msg << name << " must be " << rule << ", got " << value;
  throw std::invalid_argument(msg.str());
}

void require_non_empty(Index rows, Index cols, const char* what) {
  if (rows <= 0 || cols <= 0) {
    throw std::invalid_argument(std::string(what) + " must not be empty, got shape (" +
                                std::to_string(rows) + ", " + std::to_string(cols) + ")");
  }
}

namespace {
template <typename Array, typename View>
Eigen::Map<const Array> packed(const View& view, Array& storage) {
  if (view.outerStride() == view.cols()) return {view.data(), view.rows(), view.cols()};
  storage = view;
  return {storage.data(), storage.rows(), storage.cols()};
}
}  // namespace

OccupancyMap packed_view(OccupancyView view, OccupancyArray& storage) {
  return packed(view, storage);
}

FieldMap packed_view(FieldView view, FieldArray& storage) { return packed(view, storage); }

GridMap::GridMap(OccupancyArray occupancy, double resolution, double origin_x, double origin_y)
    : occupancy_(std::move(occupancy)),
      resolution_(resolution),
      origin_x_(origin_x),
      origin_y_(origin_y) {
  require_non_empty(occupancy_.rows(), occupancy_.cols(), "occupancy");
  if (!(std::isfinite(resolution) && resolution > 0.0)) {
    throw std::invalid_argument("resolution must be finite and > 0, got " +
                                std::to_string(resolution));
  }
  if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) {
    throw std::invalid_argument("origin must be finite");
  }
  // Normalised to 0/1 so that the array can be shown to numpy as bool without a copy.
  occupancy_ = (occupancy_ != 0).cast<std::uint8_t>();
}

Index GridMap::free_count() const { return size() - occupancy_.cast<Index>().sum(); }

WorldPoint GridMap::cell_to_world(const Cell& cell) const {
  require_in_bounds(rows(), cols(), cell, "cell");
  return {origin_x_ + (static_cast<double>(cell.col) + 0.5) * resolution_,
          origin_y_ + (static_cast<double>(cell.row) + 0.5) * resolution_};
}

Cell GridMap::world_to_cell(const WorldPoint& point) const {
  if (std::isnan(point.x) || std::isnan(point.y)) {
    throw std::invalid_argument("world point must not be NaN");
  }
  const double col = std::floor((point.x - origin_x_) / resolution_);
  const double row = std::floor((point.y - origin_y_) / resolution_);
  // Compared as doubles first so that a far-off point cannot overflow the integer cast.
  if (!(row >= 0.0 && row < static_cast<double>(rows()) && col >= 0.0 &&
        col < static_cast<double>(cols()))) {
    throw std::out_of_range("world point (" + std::to_string(point.x) + ", " +
                            std::to_string(point.y) + ") is off the grid");
  }
  return {static_cast<Index>(row), static_cast<Index>(col)};
}

}  // namespace hapf
