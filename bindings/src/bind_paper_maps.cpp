#include "arrays.hpp"
#include "hapf/paper_maps.hpp"

namespace hapf::py_bind {

void bind_paper_maps(py::module_& m) {
  py::class_<PaperMap>(m, "PaperMap", "One of the paper's maps with its start and goal.")
      .def_readonly("number", &PaperMap::number, "The paper's map number.")
      .def_readonly("grid", &PaperMap::grid, "The GridMap (400 x 600, resolution 1).")
      .def_property_readonly(
          "occupancy",
          [](py::object self) { return occupancy_view(self.cast<const PaperMap&>().grid.occupancy(), self); },
          "Read-only bool view of the occupancy (obstacle = True).")
      .def_property_readonly("start", [](const PaperMap& p) { return to_tuple(p.start); },
                             "Start (row, col), from the paper's Table 2.")
      .def_property_readonly("goal", [](const PaperMap& p) { return to_tuple(p.goal); },
                             "Goal (row, col), from the paper's Table 2.")
      .def("__repr__", [](const PaperMap& p) {
        return "PaperMap(number=" + std::to_string(p.number) + ", shape=(" +
               std::to_string(p.grid.rows()) + ", " + std::to_string(p.grid.cols()) +
               "), start=(" + std::to_string(p.start.row) + ", " + std::to_string(p.start.col) +
               "), goal=(" + std::to_string(p.goal.row) + ", " + std::to_string(p.goal.col) + "))";
      });

  m.def("paper_map", &paper_map, py::arg("number"),
        "The paper's map `number` (1 or 2) with its start and goal; ValueError for an unknown number.");
}

}  // namespace hapf::py_bind
