#include "arrays.hpp"
#include "hapf/rasterise.hpp"
#include "shape_arrays.hpp"

namespace hapf::py_bind {

void bind_rasterise(py::module_& m) {
  m.def(
      "disc_cells",
      [](const py::handle& center, double radius, std::pair<Index, Index> shape, bool inclusive) {
        const auto c = to_floats(center, "center", 2, "(row, col)");
        return to_numpy_owned(disc_cells(c[0], c[1], radius, shape.first, shape.second,
                                         inclusive ? Boundary::Inclusive : Boundary::Exclusive));
      },
      py::arg("center"), py::arg("radius"), py::arg("shape"), py::kw_only(), py::arg("inclusive"),
      "(N, 2) int64 cells, row by row, of a (rows, cols) grid whose centres lie within radius "
      "(cells) of the real (row, col) center: at the radius too when inclusive. The one disc "
      "rasteriser: the paper's maps and the trap suite draw exclusive discs, the simulator's "
      "moving obstacles inclusive ones.");
  m.def(
      "fill_disc",
      [](py::array occupancy, const py::handle& center, double radius, bool inclusive) {
        if (!((occupancy.dtype().kind() == 'b' || occupancy.dtype().kind() == 'u') && occupancy.itemsize() == 1) ||
            !(occupancy.flags() & py::array::c_style) || !occupancy.writeable() || occupancy.ndim() != 2) {
          throw py::type_error("occupancy must be a writable C-contiguous 2-D bool or uint8 array");
        }
        const auto c = to_floats(center, "center", 2, "(row, col)");
        Eigen::Map<OccupancyArray> view(static_cast<std::uint8_t*>(occupancy.mutable_data()),
                                        occupancy.shape(0), occupancy.shape(1));
        fill_disc(view, c[0], c[1], radius, inclusive ? Boundary::Inclusive : Boundary::Exclusive);
      },
      py::arg("occupancy"), py::arg("center"), py::arg("radius"), py::kw_only(), py::arg("inclusive"),
      "Sets the disc_cells of the writable bool/uint8 occupancy to True, in place.");
}

}  // namespace hapf::py_bind
