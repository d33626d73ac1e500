#include "arrays.hpp"
#include "bind_params.hpp"
#include "bind_plan_result.hpp"
#include "hapf/navfn.hpp"

namespace hapf::py_bind {

void bind_navfn(py::module_& m) {
  bind_params<NavfnParams>(m, "NavfnParams",
                           "Parameters of the navigation-function planner: the cost model of its "
                           "cost-to-goal field, the moves, the descent and the budget.");

  py::class_<NavfnResult> result(m, "NavfnResult",
                                 "The outcome of one navfn plan, with the cost-to-goal field.");
  bind_plan_result<NavfnResult, PathArray>(
      result, "(N, 2) float64 (row, col) positions, start to goal (read-only); empty unless REACHED.");
  result.def_readonly("cost", &NavfnResult::cost, "g(start), the optimal cost; inf unless REACHED.")
      .def_readonly("length", &NavfnResult::length, "Geometric length of the path in cells.")
      .def_property_readonly(
          "cost_to_goal",
          [](py::object self) -> py::object {
            const NavfnResult& r = self.cast<const NavfnResult&>();
            if (r.cost_to_goal.size() == 0) return py::none();
            return field_view(r.cost_to_goal, self);
          },
          "The cost-to-goal field (read-only float64 view; inf where the goal is unreachable), "
          "or None when no field was built.")
      .def("__repr__", [](const NavfnResult& r) {
        return std::string("NavfnResult(status=") + to_string(r.status) + ", cost=" +
               float_repr(r.cost) + ", length=" + float_repr(r.length) +
               ", expansions=" + std::to_string(r.expansions.value_or(0)) +
               ", path_points=" + std::to_string(r.path.rows()) + ")";
      });

  m.def(
      "plan_navfn",
      [](const py::handle& occupancy, const py::handle& potential, const py::handle& start,
         const py::handle& goal, const NavfnParams* params) {
        const BorrowedOccupancy occ = borrow_occupancy(occupancy);
        const BorrowedField pot = borrow_field(potential, "potential");
        require_same_shape(occ.array, "occupancy", pot.array, "potential");
        const Cell s = to_cell(start, "start");
        const Cell g = to_cell(goal, "goal");
        const NavfnParams p = params ? *params : NavfnParams{};
        py::gil_scoped_release release;
        // The metrics on first read: a call that never reads them skips their distance
        // transform (deferred_metrics.hpp); the values are the same.
        return plan_navfn_metrics_on_read(occ.view(), pot.view(), s, g, p);
      },
      py::arg("occupancy"), py::arg("potential"), py::arg("start"), py::arg("goal"),
      py::arg("params") = py::none(),
      "The navigation-function planner: the cost-to-goal field from the goal by Dijkstra over the "
      "grid graph (any cost model; no local minimum but the goal), then its descent from the "
      "start: 'neighbour' (optimal, A*'s cost) or 'gradient' (NavFn's). The potential must be "
      "finite and >= 0 on free cells. Metrics are computed on first read of result.metrics. "
      "IndexError for a start or goal off the grid.");
}

}  // namespace hapf::py_bind
