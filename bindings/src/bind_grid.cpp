#include "arrays.hpp"
#include "hapf/grid.hpp"

namespace hapf::py_bind {

void bind_grid(py::module_& m) {
  py::class_<GridMap>(m, "GridMap",
                      "Occupancy grid (obstacle = True) with resolution in metres per cell and "
                      "the world position of its (0, 0) corner. Cell (row, col) has its centre at "
                      "x = origin_x + (col + 0.5) * resolution, y = origin_y + (row + 0.5) * "
                      "resolution.")
      .def(py::init([](const py::handle& occupancy, double resolution, std::pair<double, double> origin) {
             const BorrowedOccupancy occ = borrow_occupancy(occupancy);
             return GridMap(OccupancyArray(occ.view()), resolution, origin.first, origin.second);
           }),
           py::arg("occupancy"), py::kw_only(), py::arg("resolution") = 1.0,
           py::arg("origin") = std::pair<double, double>(0.0, 0.0),
           "Copies a 2-D bool or uint8 occupancy (nonzero = obstacle) into a new grid.")
      .def_property_readonly("rows", &GridMap::rows, "Number of rows.")
      .def_property_readonly("cols", &GridMap::cols, "Number of columns.")
      .def_property_readonly(
          "shape", [](const GridMap& g) { return py::make_tuple(g.rows(), g.cols()); },
          "(rows, cols).")
      .def_property_readonly(
          "occupancy",
          [](py::object self) { return occupancy_view(self.cast<const GridMap&>().occupancy(), self); },
          "Read-only bool view of the occupancy (no copy).")
      .def_property_readonly("resolution", &GridMap::resolution, "Metres per cell.")
      .def_property_readonly(
          "origin", [](const GridMap& g) { return py::make_tuple(g.origin_x(), g.origin_y()); },
          "World (x, y) of the grid's (0, 0) corner, in metres.")
      .def(
          "in_bounds", [](const GridMap& g, const py::handle& cell) { return g.in_bounds(to_cell(cell, "cell")); },
          py::arg("cell"), "True when the (row, col) cell lies on the grid.")
      .def(
          "is_free", [](const GridMap& g, const py::handle& cell) { return g.is_free(to_cell(cell, "cell")); },
          py::arg("cell"), "True when the (row, col) cell lies on the grid and is not an obstacle.")
      .def("free_count", &GridMap::free_count, "Number of free cells.")
      .def(
          "cell_to_world",
          [](const GridMap& g, const py::handle& cell) {
            const WorldPoint p = g.cell_to_world(to_cell(cell, "cell"));
            return py::make_tuple(p.x, p.y);
          },
          py::arg("cell"), "World (x, y) in metres of a cell's centre; IndexError off the grid.")
      .def(
          "world_to_cell",
          [](const GridMap& g, double x, double y) { return to_tuple(g.world_to_cell({x, y})); },
          py::arg("x"), py::arg("y"),
          "The (row, col) cell containing world point (x, y); IndexError off the grid.")
      .def("__repr__", [](const GridMap& g) {
        return "GridMap(shape=(" + std::to_string(g.rows()) + ", " + std::to_string(g.cols()) +
               "), obstacles=" + std::to_string(g.size() - g.free_count()) +
               ", resolution=" + float_repr(g.resolution()) + ", origin=(" +
               float_repr(g.origin_x()) + ", " + float_repr(g.origin_y()) + "))";
      });

  m.def(
      "_occupancy_data_address",
      [](const py::handle& occupancy) {
        return reinterpret_cast<std::uintptr_t>(borrow_occupancy(occupancy).view().data());
      },
      py::arg("occupancy"),
      "Private, for the tests only (not API): the address of the memory the core reads for this occupancy (equal to the "
      "array's own address when no copy is made).");
}

}  // namespace hapf::py_bind
