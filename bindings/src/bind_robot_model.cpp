#include "bind_params.hpp"
#include "hapf/robot_model.hpp"
#include "shape_arrays.hpp"

namespace hapf::py_bind {

void bind_robot_model(py::module_& m) {
  bind_params<DiffDriveLimits>(m, "DiffDriveLimits",
                               "The limits of a differential drive (m/s, rad/s and their rates).");
  m.def(
      "clip_to_window",
      [](const py::handle& state, const py::handle& command, double dt, const DiffDriveLimits& limits) {
        const Twist2 out = clip_to_window(to_state(state), to_twist(command, "command"), dt, limits);
        return py::make_tuple(out.v, out.w);
      },
      py::arg("state"), py::arg("command"), py::arg("dt"), py::arg("limits"),
      "The command (v, w) nearest `command` in the dynamic window of `state` (x, y, yaw, v, "
      "w) for a step of dt seconds: within the limits and reachable at the accelerations. "
      "ValueError on NaN or a non-positive dt.");
  m.def(
      "integrate_arc",
      [](const py::handle& pose, const py::handle& velocity, double t) {
        const Pose2 p = integrate_arc(to_pose(pose), to_twist(velocity), t);
        return py::make_tuple(p.x, p.y, p.yaw);
      },
      py::arg("pose"), py::arg("velocity"), py::arg("t"),
      "The pose (x, y, yaw) after moving at constant (v, w) for t seconds: exactly on the arc.");
  m.def(
      "step_diff_drive",
      [](const py::handle& state, const py::handle& command, double dt, const DiffDriveLimits& limits) {
        const RobotState s = step_diff_drive(to_state(state), to_twist(command, "command"), dt, limits);
        return py::make_tuple(s.pose.x, s.pose.y, s.pose.yaw, s.velocity.v, s.velocity.w);
      },
      py::arg("state"), py::arg("command"), py::arg("dt"), py::arg("limits"),
      "One step of the differential drive: the command clipped to the window, then the arc; "
      "returns (x, y, yaw, v, w).");
  m.def("wrap_angle", &wrap_angle, py::arg("angle"), "The angle wrapped to [-pi, pi).");
}

}  // namespace hapf::py_bind
