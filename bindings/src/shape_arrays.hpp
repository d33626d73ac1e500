// Conversion of poses, velocities, shapes and vertex lists between Python and hapf's
// plane geometry (robot_model.hpp, shapes.hpp). No algorithms.
#pragma once

#include "arrays.hpp"
#include "hapf/robot_model.hpp"
#include "hapf/shapes.hpp"

#include <string>
#include <vector>

namespace hapf::py_bind {

/// `n` floats from a sequence or array, ValueError naming `name` when it has another length.
inline std::vector<double> to_floats(const py::handle& obj, const char* name, size_t n,
                                     const char* form) {
  const py::array_t<double, py::array::c_style | py::array::forcecast> a =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(as_ndarray(obj, name));
  if (!a || a.ndim() != 1 || static_cast<size_t>(a.shape(0)) != n) {
    throw py::value_error(std::string(name) + " must be " + form);
  }
  return {a.data(), a.data() + n};
}

/// A pose (x, y, yaw).
inline Pose2 to_pose(const py::handle& obj, const char* name = "pose") {
  const auto v = to_floats(obj, name, 3, "(x, y, yaw): metres, metres, radians");
  return {v[0], v[1], v[2]};
}

/// A velocity (v, w).
inline Twist2 to_twist(const py::handle& obj, const char* name = "velocity") {
  const auto v = to_floats(obj, name, 2, "(v, w): m/s, rad/s");
  return {v[0], v[1]};
}

/// A state (x, y, yaw, v, w).
inline RobotState to_state(const py::handle& obj, const char* name = "state") {
  const auto v = to_floats(obj, name, 5, "(x, y, yaw, v, w)");
  return {{v[0], v[1], v[2]}, {v[3], v[4]}};
}

/// The rows of an (N, k) float array, ValueError naming `name` for another shape; None is empty.
inline py::array_t<double, py::array::c_style | py::array::forcecast> to_rows(
    const py::handle& obj, const char* name, py::ssize_t k, const char* form) {
  if (obj.is_none()) return py::array_t<double>(std::vector<py::ssize_t>{0, k});
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(as_ndarray(obj, name));
  if (!a) throw py::type_error(std::string(name) + " must hold numbers");
  if (a.ndim() == 1 && a.shape(0) == 0) return py::array_t<double>(std::vector<py::ssize_t>{0, k});
  if (a.ndim() != 2 || a.shape(1) != k) {
    throw py::value_error(std::string(name) + " must be an (N, " + std::to_string(k) + ") array of " +
                          form + ", got shape " + shape_string(a));
  }
  return a;
}

/// Discs from an (N, 3) array of (x, y, radius).
inline std::vector<Disc> to_discs(const py::handle& obj, const char* name = "discs") {
  const auto a = to_rows(obj, name, 3, "(x, y, radius)");
  std::vector<Disc> out(static_cast<size_t>(a.shape(0)));
  for (size_t i = 0; i < out.size(); ++i) out[i] = {a.at(i, 0), a.at(i, 1), a.at(i, 2)};
  return out;
}

/// Boxes from an (M, 4) array of (centre x, centre y, width, height).
inline std::vector<Box> to_boxes(const py::handle& obj, const char* name = "boxes") {
  const auto a = to_rows(obj, name, 4, "(x, y, width, height)");
  std::vector<Box> out(static_cast<size_t>(a.shape(0)));
  for (size_t i = 0; i < out.size(); ++i) out[i] = {a.at(i, 0), a.at(i, 1), a.at(i, 2), a.at(i, 3)};
  return out;
}

/// Points from an (N, 2) array of (x, y).
inline std::vector<Vec2> to_points(const py::handle& obj, const char* name) {
  const auto a = to_rows(obj, name, 2, "(x, y)");
  std::vector<Vec2> out(static_cast<size_t>(a.shape(0)));
  for (size_t i = 0; i < out.size(); ++i) out[i] = {a.at(i, 0), a.at(i, 1)};
  return out;
}

/// Points as an (N, 2) float64 array.
inline py::array_t<double> points_array(const std::vector<Vec2>& points) {
  return rows_array(points, 2, [](const Vec2& p, double* row) { row[0] = p.x, row[1] = p.y; });
}

/// Doubles as a 1-D float64 array.
inline py::array_t<double> doubles_array(const std::vector<double>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

}  // namespace hapf::py_bind
