#include "arrays.hpp"
#include "hapf/configuration_space.hpp"

#include <string>

namespace hapf::py_bind {

void bind_configuration_space(py::module_& m) {
  m.def(
      "configuration_space",
      [](const py::handle& distance, double threshold) {
        const BorrowedField d = borrow_field(distance, "distance");
        OccupancyArray out;
        {
          py::gil_scoped_release release;
          out = configuration_space(d.view(), threshold);
        }
        return to_numpy_owned(std::move(out), py::dtype::of<bool>());
      },
      py::arg("distance"), py::arg("threshold"),
      "The configuration space of a disc robot: a bool array, True where the distance "
      "(cells) to an obstacle is at most threshold (the robot's radius in cells plus a margin).");
  m.def(
      "follow_configuration_space",
      [](const py::handle& distance, double threshold, const py::handle& box, py::array cspace) {
        const BorrowedField d = borrow_field(distance, "distance");
        if (cspace.dtype().kind() != 'b' || !(cspace.flags() & py::array::c_style) || !cspace.writeable() ||
            cspace.ndim() != 2) {
          throw py::type_error("cspace must be a writable C-contiguous 2-D bool array");
        }
        const auto b = box.cast<std::tuple<Index, Index, Index, Index>>();
        const CellBox cells{std::get<0>(b), std::get<1>(b), std::get<2>(b), std::get<3>(b)};
        Eigen::Map<OccupancyArray> view(static_cast<std::uint8_t*>(cspace.mutable_data()), cspace.shape(0),
                                        cspace.shape(1));
        CellList on, off;
        {
          py::gil_scoped_release release;
          follow_configuration_space(d.view(), threshold, cells, view, on, off);
        }
        return py::make_tuple(to_numpy_owned(std::move(on)), to_numpy_owned(std::move(off)));
      },
      py::arg("distance"), py::arg("threshold"), py::arg("box"), py::arg("cspace"),
      "Brings the bool array cspace (True where distance <= threshold) up to date within box "
      "(row0, col0, row1, col1), in place, and returns the (N, 2) cells it turned on and off.");
}

}  // namespace hapf::py_bind
