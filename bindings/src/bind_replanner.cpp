#include "arrays.hpp"
#include "bind_search_result.hpp"
#include "hapf/replanner.hpp"

#include <string>

namespace hapf::py_bind {

void bind_replanner(py::module_& m) {
  py::class_<ReplanResult, AStarResult>(m, "ReplanResult",
                                        "The outcome of one Replanner query: an A* result, and "
                                        "whether the previous search was repaired.")
      .def_readonly("repaired", &ReplanResult::repaired,
                    "True when the previous search was repaired, False when it started afresh.")
      .def_readonly("updated_cells", &ReplanResult::updated_cells,
                    "Cells whose edges changed since the last query (0 on a fresh search).")
      .def("__repr__", [](const ReplanResult& r) {
        return "ReplanResult(" + search_repr(r) + ", repaired=" + (r.repaired ? "True" : "False") + ")";
      });

  py::class_<Replanner>(m, "Replanner",
                        "An incremental search on a DynamicMap's potential cost: Lifelong Planning "
                        "A* (Koenig, Likhachev & Furcy 2004) forward from the start, or D* Lite "
                        "(Koenig & Likhachev 2002) from the goal; each plan repairs the previous search.")
      .def(py::init([](const DynamicMap& map, const py::handle& goal, const FieldParams* field_params,
                       const AStarParams* astar_params, const std::string& potential,
                       const std::string& search) {
             const Cell g = to_cell(goal, "goal");
             const FieldParams fp = field_params ? *field_params : FieldParams::paper_table2();
             const AStarParams ap = astar_params ? *astar_params : AStarParams{};
             const HybridPotential which = from_string<HybridPotential>(potential);
             const ReplanSearch how = from_string<ReplanSearch>(search);
             py::gil_scoped_release release;
             return std::make_unique<Replanner>(map, g, fp, ap, which, how);
           }),
           py::arg("dynamic_map"), py::arg("goal"), py::kw_only(), py::arg("field_params") = py::none(),
           py::arg("astar_params") = py::none(), py::arg("potential") = "total",
           py::arg("search") = "lpa_star", py::keep_alive<1, 2>(),
           "A replanner to `goal` on `dynamic_map` (whose distance_cap must reach the field's "
           "influence), with the hybrid's field and search parameters (heuristic_weight 1); "
           "search is 'lpa_star' (forward, the default) or 'dstar_lite' (from the goal).")
      .def(
          "plan",
          [](Replanner& r, const py::handle& start) {
            const Cell s = to_cell(start, "start");
            py::gil_scoped_release release;
            return r.plan(s);
          },
          py::arg("start"),
          "The cheapest path from the (row, col) start on the current map: a repair of the "
          "previous search, or a fresh one when the change is larger than a fresh search.")
      .def_property_readonly(
          "cost_to_goal", [](py::object self) { return field_view(self.cast<const Replanner&>().cost_to_goal(), self); },
          "D* Lite's cost to the goal of every cell (read-only view; inf where not known); "
          "ValueError for an 'lpa_star' search.")
      .def_property_readonly("search", [](const Replanner& r) { return std::string(to_string(r.search())); },
                             "The search it runs: 'lpa_star' or 'dstar_lite'.")
      .def_property_readonly("goal", [](const Replanner& r) { return to_tuple(r.goal()); }, "The goal.");
}

}  // namespace hapf::py_bind
