#include "arrays.hpp"
#include "hapf/grid.hpp"
#include "hapf/path_metrics.hpp"

namespace hapf::py_bind {

void bind_grid(py::module_& m) {
  py::class_<GridMap>(m, "GridMap",
                      "Occupancy grid (obstacle = True) placed in the ROS map frame: resolution in "
                      "metres per cell, origin the world (x, y) of the lower-left corner (the "
                      "bottom row's first cell). Row 0 is the top row, so cell (row, col) has its "
                      "centre at x = origin_x + (col + 0.5) * resolution, y = origin_y + (rows - "
                      "row - 0.5) * resolution.")
      .def(py::init([](const py::handle& occupancy, double resolution, std::pair<double, double> origin,
                       const py::handle& unknown) {
             const BorrowedOccupancy occ = borrow_occupancy(occupancy);
             OccupancyArray unknown_cells;
             if (!unknown.is_none()) {
               const BorrowedOccupancy u = borrow_occupancy(unknown, "unknown");
               require_same_shape(occ.array, "occupancy", u.array, "unknown");
               unknown_cells = u.view();
             }
             return GridMap(OccupancyArray(occ.view()), resolution, origin.first, origin.second,
                            std::move(unknown_cells));
           }),
           py::arg("occupancy"), py::kw_only(), py::arg("resolution") = 1.0,
           py::arg("origin") = std::pair<double, double>(0.0, 0.0), py::arg("unknown") = py::none(),
           "Copies a 2-D bool or uint8 occupancy (nonzero = obstacle), and optionally a mask of "
           "unknown cells of the same shape, into a new grid.")
      .def_property_readonly("rows", &GridMap::rows, "Number of rows.")
      .def_property_readonly("cols", &GridMap::cols, "Number of columns.")
      .def_property_readonly(
          "shape", [](const GridMap& g) { return py::make_tuple(g.rows(), g.cols()); },
          "(rows, cols).")
      .def_property_readonly(
          "occupancy",
          [](py::object self) { return occupancy_view(self.cast<const GridMap&>().occupancy(), self); },
          "Read-only bool view of the occupancy (no copy).")
      .def_property_readonly(
          "unknown",
          [](py::object self) -> py::object {
            const GridMap& g = self.cast<const GridMap&>();
            if (g.unknown().size() == 0) return py::none();
            return occupancy_view(g.unknown(), self);
          },
          "Read-only bool view of the unknown cells, or None when every cell is known.")
      .def_property_readonly("resolution", &GridMap::resolution, "Metres per cell.")
      .def_property_readonly(
          "origin", [](const GridMap& g) { return py::make_tuple(g.origin_x(), g.origin_y()); },
          "World (x, y) of the lower-left corner (the bottom row's first cell), in metres.")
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
          py::arg("cell"), "World (x, y) in metres (ROS map frame) of a cell's centre; IndexError off the grid.")
      .def(
          "cells_to_world",
          [](const GridMap& g, const py::handle& cells) {
            const PathArray p = to_path(cells, "cells");
            return to_numpy_owned(g.cells_to_world(p));
          },
          py::arg("cells"),
          "World (x, y) in metres of an (N, 2) array of (row, col) cell coordinates (a path; "
          "real values allowed), as an (N, 2) float64 array.")
      .def(
          "world_to_cells",
          [](const GridMap& g, const py::handle& points) {
            const PathArray p = to_path(points, "points");
            return to_numpy_owned(g.world_to_cells(p));
          },
          py::arg("points"),
          "Real-valued (row, col) cell coordinates of an (N, 2) array of world (x, y) points, "
          "as an (N, 2) float64 array: the inverse of cells_to_world (a cell's centre at "
          "integer coordinates), with no bounds check.")
      .def(
          "world_to_cell",
          [](const GridMap& g, double x, double y) { return to_tuple(g.world_to_cell({x, y})); },
          py::arg("x"), py::arg("y"),
          "The (row, col) cell containing world point (x, y) of the ROS map frame (floor, as "
          "Costmap2D::worldToMap); IndexError naming the point and the map's extent off the map.")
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
