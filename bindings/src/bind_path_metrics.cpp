#include "arrays.hpp"
#include "hapf/path_metrics.hpp"

namespace hapf::py_bind {

std::string repr(const PathMetrics& m) {
  return "PathMetrics(length=" + float_repr(m.length) + ", min_clearance=" +
         float_repr(m.min_clearance) + ", mean_clearance=" + float_repr(m.mean_clearance) +
         ", smoothness=" + float_repr(m.smoothness) + ", potential_cost=" +
         float_repr(m.potential_cost) + ", collision_free=" + (m.collision_free ? "True" : "False") +
         ")";
}

void bind_path_metrics(py::module_& m) {
  py::class_<PathMetrics>(m, "PathMetrics",
                          "Measures of a path; clearance and potential are read at each point's "
                          "nearest cell.")
      .def_readonly("length", &PathMetrics::length, "Sum of segment lengths, in cells.")
      .def_readonly("min_clearance", &PathMetrics::min_clearance,
                    "Smallest obstacle distance over the points, in cells.")
      .def_readonly("mean_clearance", &PathMetrics::mean_clearance,
                    "Mean obstacle distance over the points, in cells.")
      .def_readonly("smoothness", &PathMetrics::smoothness,
                    "Sum of absolute heading changes between segments, in radians.")
      .def_readonly("potential_cost", &PathMetrics::potential_cost,
                    "Line integral of the potential along the path (trapezoid rule per segment).")
      .def_readonly("collision_free", &PathMetrics::collision_free,
                    "No point, nor a sample every 1/4 cell along a segment, on an obstacle or "
                    "off the grid.")
      .def("__repr__", [](const PathMetrics& pm) { return repr(pm); });

  m.def(
      "path_metrics",
      [](const py::handle& path, const py::handle& distance, const py::handle& potential) {
        const PathArray p = to_path(path, "path");
        const BorrowedField d = borrow_field(distance, "distance");
        const BorrowedField u = borrow_field(potential, "potential");
        require_same_shape(d.array, "distance", u.array, "potential");
        py::gil_scoped_release release;
        return path_metrics(p, d.view(), u.view());
      },
      py::arg("path"), py::arg("distance"), py::arg("potential"),
      "Metrics of an (N, 2) path of (row, col) points on a map whose obstacles are the cells where "
      "`distance` (the distance transform) is 0, with `potential` for the potential cost.");

  m.def(
      "path_collision_free",
      [](const py::handle& path, const py::handle& distance) {
        const PathArray p = to_path(path, "path");
        const BorrowedField d = borrow_field(distance, "distance");
        py::gil_scoped_release release;
        return path_collision_free(p, d.view());
      },
      py::arg("path"), py::arg("distance"),
      "True when every point of the (N, 2) path, and a sample every 1/4 cell along each segment, "
      "is a free cell (distance > 0) on the grid.");
}

}  // namespace hapf::py_bind
