#include "arrays.hpp"
#include "hapf/fields.hpp"
#include "hapf/memory.hpp"

namespace hapf::py_bind {
namespace {

std::string repr(const FieldParams& p) {
  return "FieldParams(attractive_gain=" + float_repr(p.attractive_gain) +
         ", repulsive_gain=" + float_repr(p.repulsive_gain) +
         ", influence_distance=" + float_repr(p.influence_distance) +
         ", distance_scale=" + float_repr(p.distance_scale) +
         ", distance_offset=" + float_repr(p.distance_offset) + ")";
}


py::tuple params_state(const FieldParams& p) {
  return py::make_tuple(p.attractive_gain, p.repulsive_gain, p.influence_distance,
                        p.distance_scale, p.distance_offset);
}

}  // namespace

void bind_fields(py::module_& m) {
  py::class_<FieldParams>(m, "FieldParams",
                          "Potential-field parameters: U_att = 1/2 xi |x - goal|^2 (cells), "
                          "U_rep = 1/2 eta (1/rho - 1/rho0)^2 where rho <= rho0 else 0, with rho = "
                          "d / distance_scale + distance_offset and d the obstacle distance in "
                          "cells. Defaults are the paper's Table 2.")
      .def(py::init([](double attractive_gain, double repulsive_gain, double influence_distance,
                       double distance_scale, double distance_offset) {
             FieldParams p{attractive_gain, repulsive_gain, influence_distance, distance_scale,
                           distance_offset};
             p.validate();
             return p;
           }),
           py::kw_only(), py::arg("attractive_gain") = FieldParams{}.attractive_gain,
           py::arg("repulsive_gain") = FieldParams{}.repulsive_gain,
           py::arg("influence_distance") = FieldParams{}.influence_distance,
           py::arg("distance_scale") = FieldParams{}.distance_scale,
           py::arg("distance_offset") = FieldParams{}.distance_offset,
           "Field parameters; ValueError names any parameter out of range.")
      .def_property("attractive_gain", [](const FieldParams& p) { return p.attractive_gain; },
                    &set_checked<FieldParams, double, &FieldParams::attractive_gain>, "xi, finite and >= 0.")
      .def_property("repulsive_gain", [](const FieldParams& p) { return p.repulsive_gain; },
                    &set_checked<FieldParams, double, &FieldParams::repulsive_gain>, "eta, finite and >= 0.")
      .def_property("influence_distance", [](const FieldParams& p) { return p.influence_distance; },
                    &set_checked<FieldParams, double, &FieldParams::influence_distance>,
                    "rho0, > 0 (+inf: obstacles repel everywhere).")
      .def_property("distance_scale", [](const FieldParams& p) { return p.distance_scale; },
                    &set_checked<FieldParams, double, &FieldParams::distance_scale>,
                    "Divides the obstacle distance in cells; finite and > 0.")
      .def_property("distance_offset", [](const FieldParams& p) { return p.distance_offset; },
                    &set_checked<FieldParams, double, &FieldParams::distance_offset>,
                    "Added to the scaled distance; finite and >= 0 (0 makes obstacles +inf).")
      .def_static("paper_table1", &FieldParams::paper_table1,
                  "The paper's Table 1 (APF): rho0 2, eta 450, xi 0.0025 on rho = d / 100 + 1.")
      .def_static("paper_table2", &FieldParams::paper_table2,
                  "The paper's Table 2 (hybrid): rho0 20, eta 1000, xi 0.0025 on rho = d in cells.")
      .def("validate", &FieldParams::validate, "Raises ValueError naming a parameter out of range.")
      .def("rho", &FieldParams::rho, py::arg("distance"),
           "rho for an obstacle distance in cells.")
      .def(
          "__eq__",
          [](const FieldParams& a, const FieldParams& b) {
            return params_state(a).equal(params_state(b));
          },
          py::arg("other"), "Equal when every parameter is.")
      .def("__repr__", [](const FieldParams& p) { return repr(p); })
      .def(py::pickle(&params_state, [](const py::tuple& t) {
        if (t.size() != 5) throw py::value_error("FieldParams: bad pickle state");
        FieldParams p{t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>(),
                      t[3].cast<double>(), t[4].cast<double>()};
        p.validate();
        return p;
      }));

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
               std::to_string(f.goal.col) + "), params=" + repr(f.params) + ")";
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
            FieldRecycler::instance().take(d.array.shape(0), d.array.shape(1));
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
