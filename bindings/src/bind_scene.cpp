#include "hapf/scene.hpp"
#include "shape_arrays.hpp"

namespace hapf::py_bind {

void bind_scene(py::module_& m) {
  py::class_<Scene>(m, "Scene",
                    "The simulator's truth: the static map and the obstacles' true shapes now, "
                    "with the per-step geometry (clearances swept over a motion, lidar scans).")
      .def(py::init<GridMap>(), py::arg("map"), "A scene over the GridMap (copied), with no shapes.")
      .def(
          "set_shapes",
          [](Scene& s, const py::handle& discs, const py::handle& boxes) {
            s.set_shapes(to_discs(discs), to_boxes(boxes));
          },
          py::arg("discs") = py::none(), py::arg("boxes") = py::none(),
          "Replaces the shapes: discs (N, 3) of (x, y, radius) and boxes (M, 4) of (centre x, "
          "centre y, width, height); all checked first.")
      .def(
          "set_shapes_from", [](Scene& s, const ObstacleMotion& motion) { s.set_shapes(motion); },
          py::arg("motion"), "The shapes from where the ObstacleMotion's obstacles are now.")
      .def_property_readonly(
          "discs",
          [](const Scene& s) {
            return rows_array(s.discs(), 3, [](const Disc& d, double* row) {
              row[0] = d.x, row[1] = d.y, row[2] = d.radius;
            });
          },
          "(N, 3) discs now.")
      .def_property_readonly(
          "boxes",
          [](const Scene& s) {
            return rows_array(s.boxes(), 4, [](const Box& b, double* row) {
              row[0] = b.x, row[1] = b.y, row[2] = b.width, row[3] = b.height;
            });
          },
          "(M, 4) boxes now.")
      .def(
          "clearance",
          [](const Scene& s, const Footprint& f, const py::handle& pose, double reach) {
            const Pose2 p = to_pose(pose);
            py::gil_scoped_release release;
            return s.clearance(f, p, reach);
          },
          py::arg("footprint"), py::arg("pose"), py::kw_only(), py::arg("reach") = 1.0,
          "Signed clearance (metres) of the footprint at pose to every shape, occupied cell "
          "(its square) and the map's edge: below 0 on overlap, exact below reach, else reach.")
      .def(
          "swept_clearance",
          [](const Scene& s, const Footprint& f, const py::handle& pose, const py::handle& velocity,
             double dt, double reach, double max_step) {
            const Pose2 p = to_pose(pose);
            const Twist2 v = to_twist(velocity);
            py::gil_scoped_release release;
            return s.swept_clearance(f, p, v, dt, reach, max_step);
          },
          py::arg("footprint"), py::arg("pose"), py::arg("velocity"), py::arg("dt"), py::kw_only(),
          py::arg("reach"), py::arg("max_step"),
          "The least clearance while the robot moves on the arc of (v, w) for dt from pose, the "
          "shapes standing, checked where no point of the footprint moved more than max_step "
          "metres since the last check (the end included, the start not).")
      .def(
          "shapes_swept_clearance",
          [](const Scene& s, const Footprint& f, const py::handle& pose, const py::handle& discs_before,
             const py::handle& boxes_before, double reach, double max_step) {
            const Pose2 p = to_pose(pose);
            const auto d = to_discs(discs_before, "discs_before");
            const auto b = to_boxes(boxes_before, "boxes_before");
            py::gil_scoped_release release;
            return s.shapes_swept_clearance(f, p, d, b, reach, max_step);
          },
          py::arg("footprint"), py::arg("pose"), py::arg("discs_before"), py::arg("boxes_before"),
          py::kw_only(), py::arg("reach"), py::arg("max_step"),
          "The least clearance while the shapes move in straight lines from where they were "
          "before to now, the robot standing at pose (sub-steps of at most max_step metres).")
      .def(
          "joint_swept_clearance",
          [](const Scene& s, const Footprint& f, const py::handle& pose, const py::handle& velocity,
             double dt, const py::handle& discs_before, const py::handle& boxes_before, double reach,
             double max_step) {
            const Pose2 p = to_pose(pose);
            const Twist2 v = to_twist(velocity);
            const auto d = to_discs(discs_before, "discs_before");
            const auto b = to_boxes(boxes_before, "boxes_before");
            py::gil_scoped_release release;
            return s.joint_swept_clearance(f, p, v, dt, d, b, reach, max_step);
          },
          py::arg("footprint"), py::arg("pose"), py::arg("velocity"), py::arg("dt"),
          py::arg("discs_before"), py::arg("boxes_before"), py::kw_only(), py::arg("reach"),
          py::arg("max_step"),
          "The least clearance while the robot moves on the arc of (v, w) for dt from pose and "
          "the shapes move at the same time in straight lines from before to now, checked at "
          "common instants where no point of the footprint moved more than max_step metres "
          "relative to any shape since the last check (the end included, the start not).")
      .def(
          "scan",
          [](const Scene& s, const py::handle& sensor, const LidarParams& params) {
            const Pose2 p = to_pose(sensor, "sensor");
            std::vector<double> ranges;
            {
              py::gil_scoped_release release;
              ranges = s.scan(p, params);
            }
            return doubles_array(ranges);
          },
          py::arg("sensor"), py::arg("params"),
          "A lidar's ranges (float64 metres, REP 117) from the sensor pose over the map and the "
          "shapes now.")
      .def(
          "scan_hits",
          [](const Scene& s, const py::handle& sensor, const LidarParams& params) {
            const Pose2 p = to_pose(sensor, "sensor");
            std::vector<double> ranges;
            std::vector<int> hits;
            {
              py::gil_scoped_release release;
              ranges = s.scan(p, params, &hits);
            }
            py::array_t<std::int32_t> h(static_cast<py::ssize_t>(hits.size()));
            std::copy(hits.begin(), hits.end(), h.mutable_data());
            return py::make_tuple(doubles_array(ranges), h);
          },
          py::arg("sensor"), py::arg("params"),
          "(ranges, hits): the scan, and for each beam the shape its range came from (disc i "
          "as i, box j as the number of discs + j) or -1 (a cell, or nothing in range).");
}

}  // namespace hapf::py_bind
