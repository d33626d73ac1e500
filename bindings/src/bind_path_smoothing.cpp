#include "arrays.hpp"
#include "bind_params.hpp"
#include "hapf/path_smoothing.hpp"

namespace hapf::py_bind {

void bind_path_smoothing(py::module_& m) {
  bind_params<SmoothParams>(m, "SmoothParams",
                            "Parameters of smooth_path: the clearance bound, the resampling and "
                            "the smoother's passes and weights.");

  py::class_<SmoothResult>(m, "SmoothResult", "A smoothed path with the metrics before and after.")
      .def_property_readonly(
          "path", [](py::object self) { return matrix_view(self.cast<const SmoothResult&>().path, self); },
          "(N, 2) float64 (row, col) points of the smoothed path (read-only).")
      .def_readonly("before", &SmoothResult::before, "PathMetrics of the input.")
      .def_readonly("after", &SmoothResult::after, "PathMetrics of the smoothed path.")
      .def_readonly("min_clearance", &SmoothResult::min_clearance, "The clearance bound kept, in cells.")
      .def_readonly("shortcut_points", &SmoothResult::shortcut_points,
                    "Points left after the line-of-sight shortcutting.")
      .def("__repr__", [](const SmoothResult& r) {
        return "SmoothResult(points=" + std::to_string(r.path.rows()) + ", length " +
               float_repr(r.before.length) + " -> " + float_repr(r.after.length) + ", smoothness " +
               float_repr(r.before.smoothness) + " -> " + float_repr(r.after.smoothness) +
               ", min_clearance=" + float_repr(r.min_clearance) + ")";
      });

  m.def(
      "smooth_path",
      [](const py::handle& path, const py::handle& distance, const py::handle& potential,
         const SmoothParams* params, const py::kwargs& options) {
        const PathArray p = to_path(path, "path");
        const BorrowedField d = borrow_field(distance, "distance");
        py::object u_array = potential.is_none() ? py::object(py::module_::import("numpy").attr("zeros_like")(d.array))
                                                 : py::reinterpret_borrow<py::object>(potential);
        const BorrowedField u = borrow_field(u_array, "potential");
        require_same_shape(d.array, "distance", u.array, "potential");
        if (params && options.size() > 0) {
          throw py::type_error("give params or keyword parameters, not both");
        }
        py::dict values(options);
        if (values.contains("min_clearance") && values["min_clearance"].is_none()) {
          values["min_clearance"] = -1.0;  // None: the input's own clearance
        }
        const SmoothParams sp = params ? *params : params_from_dict<SmoothParams>(values, "smooth_path");
        py::gil_scoped_release release;
        return smooth_path(p, d.view(), u.view(), sp);
      },
      py::arg("path"), py::arg("distance"), py::kw_only(), py::arg("potential") = py::none(),
      py::arg("params") = py::none(),
      "Line-of-sight shortcutting, then a smoother, of an (N, 2) path of (row, col) points on a "
      "distance transform (cells), for the path of any planner. No point or segment comes closer "
      "to an obstacle than min_clearance (keyword; None, the default: the input's own clearance), "
      "the result never collides and is never longer than its input. Keywords are SmoothParams' "
      "(min_clearance, spacing, iterations, smooth_weight, data_weight), or params=SmoothParams(...). "
      "potential (default zeros) is for the metrics only.");
}

}  // namespace hapf::py_bind
