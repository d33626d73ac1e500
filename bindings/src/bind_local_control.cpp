#include "arrays.hpp"
#include "hapf/motion_guard.hpp"
#include "hapf/obstacle_layer.hpp"
#include "hapf/repulsion.hpp"
#include "shape_arrays.hpp"

#include <optional>

namespace hapf::py_bind {

void bind_local_control(py::module_& m) {
  m.def(
      "guard_command",
      [](const GridMap& grid, const py::handle& distance, double threshold, const py::handle& state,
         const py::handle& command, double dt, const DiffDriveLimits& limits, const ObstacleLayer* layer,
         std::int64_t mark_age, double radius, double mark_speed, const py::handle& movers) {
        const BorrowedField d = borrow_field(distance, "distance");
        const std::vector<Disc> moving = to_discs(movers, "movers");
        const GridFrame frame = grid.frame();
        const RobotState s = to_state(state);
        const Twist2 c = to_twist(command, "command");
        GuardedCommand out;
        {
          py::gil_scoped_release release;
          out = guard_command(d.view(), frame, threshold, s, c, dt, limits, layer, mark_age, radius,
                              mark_speed, &moving);
        }
        return py::make_tuple(out.command.v, out.command.w, points_array(out.points));
      },
      py::arg("grid"), py::arg("distance"), py::arg("threshold"), py::arg("state"), py::arg("command"),
      py::arg("dt"), py::arg("limits"), py::kw_only(), py::arg("layer") = nullptr, py::arg("mark_age") = 10,
      py::arg("radius") = 0.0, py::arg("mark_speed") = 0.0, py::arg("movers") = py::none(),
      "A diff drive's braking guard on its belief's distance (cells, placed by grid): the "
      "command (v, w), or 0.5, 0.25 or 0 times its speed on the same turn, whichever first keeps "
      "the centre out of the configuration space (distance <= threshold) over its stopping "
      "distance plus two steps. Returns (v, w, points): the command within the dynamic window, "
      "and the centre's predicted (x, y) after each dt. With the scans' ObstacleLayer and "
      "mark_speed > 0 (m/s), each predicted point k steps ahead also keeps radius + mark_speed "
      "k dt metres from every mark younger than mark_age updates (ObstacleLayer.young_marks: "
      "what may be walking), and from the edge of every mover ((N, 3) discs of x, y, radius: "
      "obstacles known to move); already that near one, only a motion that gains distance "
      "from them is taken.");
  m.def(
      "summed_repulsion",
      [](const GridMap& grid, const py::handle& occupancy, const py::handle& position, double radius,
         double influence, double cap) {
        const BorrowedOccupancy occ = borrow_occupancy(occupancy);
        const auto p = to_floats(position, "position", 2, "(x, y)");
        const GridFrame frame = grid.frame();
        Vec2 push;
        {
          py::gil_scoped_release release;
          push = summed_repulsion(occ.view(), frame, p[0], p[1], radius, influence, cap);
        }
        return py::make_tuple(push.x, push.y);
      },
      py::arg("grid"), py::arg("occupancy"), py::arg("position"), py::arg("radius"), py::arg("influence"),
      py::arg("cap"),
      "The repulsion (row, col) on a robot of radius metres at position (x, y) from the occupied "
      "cells within influence metres of its edge: Khatib's term summed, its size cap times how "
      "one-sided the cells are times how near the nearest is.");
}

}  // namespace hapf::py_bind
