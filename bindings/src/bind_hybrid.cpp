#include "arrays.hpp"
#include "bind_search_result.hpp"
#include "hapf/hybrid.hpp"

namespace hapf::py_bind {

void bind_hybrid(py::module_& m) {
  py::list potentials;
  for (const auto& entry : EnumNames<HybridPotential>::names) potentials.append(entry.second);
  m.attr("_HYBRID_POTENTIALS") = py::tuple(potentials);  // the values of plan_hybrid's potential=

  py::class_<HybridResult, AStarResult>(
      m, "HybridResult", "The outcome of a hybrid plan: the A* result and the fields it ran on.")
      .def_property_readonly(
          "distance", [](py::object self) { return field_view(self.cast<const HybridResult&>().distance, self); },
          "The distance transform (read-only float64 view), in cells.")
      .def_property_readonly(
          "potential_field",
          [](py::object self) {
            const HybridResult& r = self.cast<const HybridResult&>();
            const FieldArray* field = nullptr;
            {
              py::gil_scoped_release release;  // built on first access: a pass over the grid
              field = &r.potential_field();
            }
            return field_view(*field, self);
          },
          "The field that entered the cost (read-only float64 view), built on first access.")
      .def_property_readonly("field_params", [](const HybridResult& r) { return r.field_params; },
                             "The FieldParams of the field (a copy).")
      .def_property_readonly("goal", [](const HybridResult& r) { return to_tuple(r.goal); },
                             "The goal (row, col) the field was built for.")
      .def_property_readonly(
          "potential", [](const HybridResult& r) { return std::string(to_string(r.potential)); },
          "Which field entered the cost: 'total' or 'repulsive'.")
      .def("__repr__", [](const HybridResult& r) {
        return "HybridResult(" + search_repr(r) + ", potential='" + to_string(r.potential) + "')";
      });

  m.def(
      "plan_hybrid",
      [](const py::handle& occupancy, const py::handle& start, const py::handle& goal,
         const FieldParams* field_params, const AStarParams* astar_params,
         const std::string& potential) {
        const BorrowedOccupancy occ = borrow_occupancy(occupancy);
        const Cell s = to_cell(start, "start");
        const Cell g = to_cell(goal, "goal");
        const FieldParams fp = field_params ? *field_params : FieldParams::paper_table2();
        const AStarParams ap = astar_params ? *astar_params : AStarParams{};
        const HybridPotential which = from_string<HybridPotential>(potential);
        py::gil_scoped_release release;
        return plan_hybrid(occ.view(), s, g, fp, ap, which);
      },
      py::arg("occupancy"), py::arg("start"), py::arg("goal"), py::arg("field_params") = py::none(),
      py::arg("astar_params") = py::none(), py::kw_only(), py::arg("potential") = "total",
      "The paper's hybrid (Algorithm 2): the distance transform, the field for `goal` "
      "(field_params, default Table 2), then A* (astar_params) on the total potential "
      "(potential='total', the paper's) or on the repulsive part alone ('repulsive'). Only the "
      "distance and that field are built; compute_fields gives all the fields.");
}

}  // namespace hapf::py_bind
