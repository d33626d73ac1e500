#include "arrays.hpp"
#include "hapf/distance_transform.hpp"
#include "hapf/memory.hpp"

namespace hapf::py_bind {

void bind_distance_transform(py::module_& m) {
  m.def(
      "distance_transform",
      [](const py::handle& occupancy) {
        const BorrowedOccupancy occ = borrow_occupancy(occupancy);
        require_memory(occ.array.shape(0), occ.array.shape(1), kDistanceBytesPerCell,
                       "distance_transform");
        std::unique_ptr<FieldArray> out =
            pooled_output(occ.array.shape(0), occ.array.shape(1));
        {
          py::gil_scoped_release release;
          distance_transform_into(occ.view(), *out);
        }
        return to_numpy(std::move(out));
      },
      py::arg("occupancy"),
      "Exact Euclidean distance transform: for every cell, the distance in cells from its centre "
      "to the nearest obstacle cell's centre; 0 on obstacles, +inf everywhere when there is no "
      "obstacle. occupancy is a 2-D bool or uint8 array (nonzero = obstacle); a C-contiguous "
      "array is read in place. Felzenszwalb & Huttenlocher's linear-time method.");
}

}  // namespace hapf::py_bind
