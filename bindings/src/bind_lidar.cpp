#include "bind_params.hpp"
#include "hapf/lidar.hpp"
#include "shape_arrays.hpp"

namespace hapf::py_bind {

void bind_lidar(py::module_& m) {
  bind_params<LidarParams>(m, "LidarParams",
                           "A 2-D lidar's beams, field of view, ranges and noise (REP 117 ranges).");
  const LidarParams d{};
  m.def(
      "lidar_scan",
      [](const py::handle& occupancy, const py::handle& pose, double resolution,
         std::pair<double, double> origin, int beams, double fov, double range_min, double range_max,
         const py::handle& discs, const py::handle& boxes, double noise_std, std::int64_t seed) {
        const BorrowedOccupancy occ = borrow_occupancy(occupancy);
        LidarParams p;
        p.beams = beams;
        p.fov = fov;
        p.range_min = range_min;
        p.range_max = range_max;
        p.noise_std = noise_std;
        p.seed = seed;
        p.validate();
        const Pose2 at = to_pose(pose);
        const std::vector<Disc> ds = to_discs(discs);
        const std::vector<Box> bs = to_boxes(boxes);
        const GridFrame frame{occ.array.shape(0), occ.array.shape(1), resolution, origin.first,
                              origin.second};
        std::vector<double> ranges;
        {
          py::gil_scoped_release release;
          ranges = lidar_scan(occ.view(), frame, at, ds, bs, p);
        }
        return doubles_array(ranges);
      },
      py::arg("occupancy"), py::arg("pose"), py::kw_only(), py::arg("resolution") = 1.0,
      py::arg("origin") = std::pair<double, double>(0.0, 0.0), py::arg("beams") = d.beams,
      py::arg("fov") = d.fov, py::arg("range_min") = d.range_min, py::arg("range_max") = d.range_max,
      py::arg("discs") = py::none(), py::arg("boxes") = py::none(), py::arg("noise_std") = d.noise_std,
      py::arg("seed") = d.seed,
      "The `beams` ranges (float64 metres) of a 2-D lidar at pose (x, y, yaw) in the map's ROS "
      "frame over a bool/uint8 occupancy placed by resolution and origin (its lower-left "
      "corner). Beam i points at yaw - fov/2 + i fov / (beams - 1). Rays stop at the first "
      "occupied cell's square (an exact grid traversal), disc ((N, 3): x, y, radius) or "
      "axis-aligned box ((M, 4): centre x, centre y, width, height). REP 117: +inf where nothing "
      "is hit within range_max, -inf for a hit nearer than range_min. Gaussian noise of "
      "noise_std metres on the hits, drawn from seed.");
}

}  // namespace hapf::py_bind
