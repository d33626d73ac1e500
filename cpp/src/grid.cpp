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

GridMap::GridMap(OccupancyArray occupancy, double resolution, double origin_x, double origin_y,
                 OccupancyArray unknown)
    : occupancy_(std::move(occupancy)),
      resolution_(resolution),
      origin_x_(origin_x),
      origin_y_(origin_y),
      unknown_(std::move(unknown)) {
  require_non_empty(occupancy_.rows(), occupancy_.cols(), "occupancy");
  if (!(std::isfinite(resolution) && resolution > 0.0)) {
    throw std::invalid_argument("resolution must be finite and > 0, got " +
                                std::to_string(resolution));
  }
  if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) {
    throw std::invalid_argument("origin must be finite");
  }
  if (unknown_.size() != 0 && (unknown_.rows() != rows() || unknown_.cols() != cols())) {
    throw std::invalid_argument("unknown shape (" + std::to_string(unknown_.rows()) + ", " +
                                std::to_string(unknown_.cols()) + ") differs from occupancy shape (" +
                                std::to_string(rows()) + ", " + std::to_string(cols()) + ")");
  }
  // Normalised to 0/1 so that the arrays can be shown to numpy as bool without a copy.
  occupancy_ = (occupancy_ != 0).cast<std::uint8_t>();
  if (unknown_.size() != 0) unknown_ = (unknown_ != 0).cast<std::uint8_t>();
}

Index GridMap::free_count() const { return size() - occupancy_.cast<Index>().sum(); }

WorldPoint GridMap::cell_to_world(const Cell& cell) const {
  require_in_bounds(rows(), cols(), cell, "cell");
  // Row 0 is the top row: it is rows - 1 rows above the bottom one.
  return {origin_x_ + (static_cast<double>(cell.col) + 0.5) * resolution_,
          origin_y_ + (static_cast<double>(rows() - cell.row) - 0.5) * resolution_};
}

Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> GridMap::cells_to_world(
    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>>& cells) const {
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> xy(cells.rows(), 2);
  const double top = static_cast<double>(rows()) - 0.5;  // row 0's centre, in rows above the bottom edge
  xy.col(0) = origin_x_ + (cells.col(1).array() + 0.5) * resolution_;
  xy.col(1) = origin_y_ + (top - cells.col(0).array()) * resolution_;
  return xy;
}

Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> GridMap::world_to_cells(
    const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>>& points) const {
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> rc(points.rows(), 2);
  const GridFrame f = frame();
  for (Index i = 0; i < points.rows(); ++i) {
    rc(i, 1) = f.col_of(points(i, 0));
    rc(i, 0) = f.row_of(points(i, 1));
  }
  return rc;
}

Cell GridMap::world_to_cell(const WorldPoint& point) const {
  if (std::isnan(point.x) || std::isnan(point.y)) {
    throw std::invalid_argument("world point must not be NaN");
  }
  const double col = std::floor((point.x - origin_x_) / resolution_);
  const double up = std::floor((point.y - origin_y_) / resolution_);  // rows above the bottom one
  // Compared as doubles first so that a far-off point cannot overflow the integer cast.
  if (!(up >= 0.0 && up < static_cast<double>(rows()) && col >= 0.0 &&
        col < static_cast<double>(cols()))) {
    std::ostringstream msg;
    msg << "world point (" << point.x << ", " << point.y << ") is off the map: x in [" << origin_x_
        << ", " << origin_x_ + static_cast<double>(cols()) * resolution_ << "), y in [" << origin_y_
        << ", " << origin_y_ + static_cast<double>(rows()) * resolution_ << ")";
    throw std::out_of_range(msg.str());
  }
  return {rows() - 1 - static_cast<Index>(up), static_cast<Index>(col)};
}

}  // namespace hapf
