#include "bind_params.hpp"
#include "hapf/obstacle_layer.hpp"
#include "shape_arrays.hpp"

namespace hapf::py_bind {

void bind_obstacle_layer(py::module_& m) {
  bind_params<ObstacleLayerParams>(m, "ObstacleLayerParams",
                                   "Nav2's obstacle layer ranges, metres (its names and defaults).");
  py::class_<ObstacleLayer>(m, "ObstacleLayer",
                            "A costmap's obstacle layer built from scans, as Nav2's: each scan clears "
                            "the cells its rays cross up to their hit (or raytrace_max_range), then "
                            "marks its hits nearer than obstacle_max_range. The static map is never "
                            "cleared.")
      .def(py::init([](const py::handle& occupancy, double resolution, std::pair<double, double> origin,
                       const ObstacleLayerParams& params) {
             const BorrowedOccupancy occ = borrow_occupancy(occupancy, "static_occupancy");
             const GridFrame frame{occ.array.shape(0), occ.array.shape(1), resolution, origin.first,
                                   origin.second};
             return ObstacleLayer(occ.view(), frame, params);
           }),
           py::arg("static_occupancy"), py::kw_only(), py::arg("resolution") = 1.0,
           py::arg("origin") = std::pair<double, double>(0.0, 0.0),
           py::arg("params") = ObstacleLayerParams{},
           "A layer over the known static map (copied), placed by resolution and origin.")
      .def(
          "update",
          [](ObstacleLayer& layer, DynamicMap& map, const py::handle& sensor, const py::handle& ranges,
             const LidarParams& lidar) {
            const Pose2 at = to_pose(sensor, "sensor");
            const auto r = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
                as_ndarray(ranges, "ranges"));
            if (!r || r.ndim() != 1) throw py::value_error("ranges must be a 1-D array of metres");
            const std::vector<double> values(r.data(), r.data() + r.shape(0));
            py::gil_scoped_release release;
            return layer.update(map, at, values, lidar);
          },
          py::arg("map"), py::arg("sensor"), py::arg("ranges"), py::arg("lidar"),
          "One scan from the sensor pose (x, y, yaw) with the beam geometry of `lidar`: clears, "
          "marks, and applies what changed to the DynamicMap `map` in one update (returned). "
          "ValueError before any change when the ranges or the map do not fit.")
      .def(
          "clear_beyond",
          [](ObstacleLayer& layer, DynamicMap& map, const py::handle& point, double reset_distance) {
            const std::vector<double> p = to_floats(point, "point", 2, "(x, y): metres");
            py::gil_scoped_release release;
            return layer.clear_beyond(map, p[0], p[1], reset_distance);
          },
          py::arg("map"), py::arg("point"), py::arg("reset_distance"),
          "Clears every mark whose cell's centre is farther than reset_distance metres from the "
          "world point (x, y), and applies the cells freed to the DynamicMap `map` in one update "
          "(returned): Nav2's ClearCostmapExceptRegion. ValueError before any change when the "
          "map does not fit or the point or the distance is not finite.")
      .def_property_readonly(
          "marks", [](py::object self) { return occupancy_view(self.cast<const ObstacleLayer&>().marks(), self); },
          "Read-only bool view of the cells marked now.")
      .def(
          "young_marks",
          [](const ObstacleLayer& layer, std::int64_t updates) {
            return to_numpy_owned(layer.young_marks(updates), py::dtype::of<bool>());
          },
          py::arg("updates"),
          "Bool array: the marks made within the last `updates` updates and still marked (what "
          "moves keeps making new marks; what stands lets its marks age).")
      .def_property_readonly("updates", &ObstacleLayer::updates, "Updates so far.")
      .def_property_readonly("params", &ObstacleLayer::params, "The parameters.");
}

}  // namespace hapf::py_bind
