#include "arrays.hpp"
#include "bind_params.hpp"
#include "hapf/fields.hpp"
#include "hapf/memory.hpp"

namespace hapf::py_bind {
void bind_fields(py::module_& m) {
  bind_params<FieldParams>(m, "FieldParams",
                           "Potential-field parameters: U_att = 1/2 xi r^2 with r the distance "
                           "to the goal (cells), "
                           "U_rep = 1/2 eta (1/rho - 1/rho0)^2 where rho <= rho0 else 0, with rho = "
                           "d / distance_scale + distance_offset and d the obstacle distance in "
                           "cells. Defaults are the paper's Table 2.")
      .def_static("paper_table1", &FieldParams::paper_table1,
                  "The paper's Table 1 (APF): rho0 2, eta 450, xi 0.0025 on rho = d / 100 + 1.")
      .def_static("paper_table2", &FieldParams::paper_table2,
                  "The paper's Table 2 (hybrid): rho0 20, eta 1000, xi 0.0025 on rho = d in cells.")
      .def("rho", &FieldParams::rho, py::arg("distance"),
           "rho for an obstacle distance in cells.");

  py::class_<Fields>(m, "Fields",
                     "The distance transform and potential fields of one map and goal; every "
                     "array is a read-only (rows, cols) float64 view into this object.")
      .def_property_readonly(
          "distance", [](py::object self) { return field_view(self.cast<const Fields&>().distance, self); },
          "Euclidean distance to the nearest obstacle, in cells.")
      .def_property_readonly(
          "attractive", [](py::object self) { return field_view(self.cast<const Fields&>().attractive, self); },
          "Attractive potential U_att.")
      .def_property_readonly(
          "repulsive", [](py::object self) { return field_view(self.cast<const Fields&>().repulsive, self); },
          "Repulsive potential U_rep (+inf where rho is 0).")
      .def_property_readonly(
          "total", [](py::object self) { return field_view(self.cast<const Fields&>().total, self); },
          "Total potential U = U_att + U_rep.")
      .def_property_readonly(
          "gradient_row", [](py::object self) { return field_view(self.cast<const Fields&>().gradient_row, self); },
          "dU/drow: central differences inside, one-sided at the border (numpy.gradient).")
      .def_property_readonly(
          "gradient_col", [](py::object self) { return field_view(self.cast<const Fields&>().gradient_col, self); },
          "dU/dcol: central differences inside, one-sided at the border (numpy.gradient).")
      .def_property_readonly("goal", [](const Fields& f) { return to_tuple(f.goal); },
                             "The goal (row, col) of the attractive field.")
      .def_property_readonly("params", [](const Fields& f) { return f.params; },
                             "The FieldParams the fields were built with (a copy).")
      .def_property_readonly(
          "shape", [](const Fields& f) { return py::make_tuple(f.total.rows(), f.total.cols()); },
          "(rows, cols).")
      .def("__repr__", [](const Fields& f) {
        return "Fields(shape=(" + std::to_string(f.total.rows()) + ", " +
               std::to_string(f.total.cols()) + "), goal=(" + std::to_string(f.goal.row) + ", " +
               std::to_string(f.goal.col) + "), params=" + std::string(py::repr(py::cast(f.params))) + ")";
      });

  m.def(
      "potential_field",
      [](const py::handle& distance, const py::handle& goal, const FieldParams* params,
         bool attractive) {
        const BorrowedField d = borrow_field(distance, "distance");
        const Cell g = to_cell(goal, "goal");
        const FieldParams p = params ? *params : FieldParams{};
        // potential_field_into checks the parameters and the goal; only the output
        // buffer, taken here, needs its memory checked first.
        require_memory(d.array.shape(0), d.array.shape(1), 8.0, "potential_field");
        std::unique_ptr<FieldArray> out =
            pooled_output(d.array.shape(0), d.array.shape(1));
        {
          py::gil_scoped_release release;
          potential_field_into(d.view(), g, p, attractive, *out);
        }
        return to_numpy(std::move(out));
      },
      py::arg("distance"), py::arg("goal"), py::arg("params") = py::none(), py::kw_only(),
      py::arg("attractive") = true,
      "One potential from a known distance transform, in a single pass: the total U_att + U_rep, "
      "or U_rep alone with attractive=False. The field assembly of compute_fields without the "
      "other arrays.");

  m.def(
      "compute_fields",
      [](const py::handle& occupancy, const py::handle& goal, const FieldParams* params) {
        const BorrowedOccupancy occ = borrow_occupancy(occupancy);
        const Cell g = to_cell(goal, "goal");
        const FieldParams p = params ? *params : FieldParams{};
        Fields fields;
        {
          py::gil_scoped_release release;
          fields = compute_fields(occ.view(), g, p);
        }
        return fields;
      },
      py::arg("occupancy"), py::arg("goal"), py::arg("params") = py::none(),
      "Distance transform, attractive, repulsive and total potential and the total's gradient for "
      "a 2-D bool/uint8 occupancy and a (row, col) goal. params defaults to FieldParams() (Table 2). "
      "IndexError for a goal off the grid, ValueError for bad parameters.");
}

}  // namespace hapf::py_bind
