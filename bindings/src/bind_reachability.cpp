#include "arrays.hpp"
#include "hapf/reachability.hpp"

namespace hapf::py_bind {

void bind_reachability(py::module_& m) {
  m.def(
      "reachable",
      [](const py::handle& occupancy, const py::handle& start, int connectivity, bool corner_cutting) {
        const BorrowedOccupancy occ = borrow_occupancy(occupancy);
        const Cell s = to_cell(start, "start");
        OccupancyArray seen;
        {
          py::gil_scoped_release release;
          seen = reachable_cells(occ.view(), s, connectivity, corner_cutting);
        }
        return to_numpy_owned(std::move(seen), py::dtype("bool"));
      },
      py::arg("occupancy"), py::arg("start"), py::kw_only(), py::arg("connectivity") = 8,
      py::arg("corner_cutting") = false,
      "Bool mask of the free cells reachable from the (row, col) start with the planners' moves "
      "and corner rule (all False when the start is an obstacle). IndexError off the grid.");
}

}  // namespace hapf::py_bind
