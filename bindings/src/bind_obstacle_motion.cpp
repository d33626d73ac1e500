#include "hapf/obstacle_motion.hpp"
#include "shape_arrays.hpp"

#include <string>

namespace hapf::py_bind {
namespace {

MotionType motion_type(const std::string& name) {
  if (name == "static") return MotionType::Static;
  if (name == "linear") return MotionType::Linear;
  if (name == "patrol") return MotionType::Patrol;
  if (name == "random_walk") return MotionType::RandomWalk;
  if (name == "replay") return MotionType::Replay;
  if (name == "scripted") return MotionType::Scripted;
  throw py::value_error("motion type must be static, linear, patrol, random_walk, replay or scripted, got '" +
                        name + "'");
}

// One obstacle from a dict of shape ("disc" or "rect"), size, position, velocity and motion.
MovingObstacle to_obstacle(const py::handle& item) {
  const py::dict d = py::reinterpret_borrow<py::dict>(item);
  MovingObstacle o;
  const std::string shape = d["shape"].cast<std::string>();
  if (shape != "disc" && shape != "rect") throw py::value_error("shape must be disc or rect, got '" + shape + "'");
  o.disc = shape == "disc";
  if (o.disc) {
    o.radius = d["radius"].cast<double>();
  } else {
    const auto size = to_floats(d["size"], "size", 2, "(width, height)");
    o.width = size[0];
    o.height = size[1];
  }
  const auto position = to_floats(d["position"], "position", 2, "(x, y)");
  o.x = position[0];
  o.y = position[1];
  if (d.contains("velocity")) {
    const auto v = to_floats(d["velocity"], "velocity", 2, "(vx, vy)");
    o.vx = v[0];
    o.vy = v[1];
  }
  o.type = motion_type(d["type"].cast<std::string>());
  if (d.contains("speed")) o.speed = d["speed"].cast<double>();
  if (d.contains("waypoints")) o.waypoints = to_points(d["waypoints"], "waypoints");
  if (d.contains("track")) {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
        as_ndarray(d["track"], "track"));
    if (!a || a.ndim() != 2 || a.shape(1) != 3) throw py::value_error("track must be a (K, 3) array of (t, x, y)");
    const auto r = a.unchecked<2>();
    for (py::ssize_t k = 0; k < a.shape(0); ++k) o.track.push_back({r(k, 0), r(k, 1), r(k, 2)});
  }
  if (d.contains("present")) o.present = d["present"].cast<bool>();
  return o;
}

}  // namespace

void bind_obstacle_motion(py::module_& m) {
  py::class_<ObstacleMotion>(m, "ObstacleMotion",
                             "The obstacles' true motion: static, linear, patrol and random walk, "
                             "bouncing off the static map's walls (metres, m/s).")
      .def(py::init([](const GridMap& grid, const py::handle& static_distance, const py::list& obstacles) {
             const BorrowedField d = borrow_field(static_distance, "static_distance");
             std::vector<MovingObstacle> list;
             for (const py::handle& item : obstacles) list.push_back(to_obstacle(item));
             return ObstacleMotion(grid, FieldArray(d.view()), std::move(list));
           }),
           py::arg("grid"), py::arg("static_distance"), py::arg("obstacles"),
           "Over the GridMap and its distance transform (cells), the obstacles as dicts of shape "
           "('disc' or 'rect'), radius or size (width, height), position, velocity, type "
           "('static', 'linear', 'patrol', 'random_walk', 'replay', 'scripted'), speed, waypoints, "
           "a replay's track ((K, 3) of t, x, y; seconds and metres) and present (a scripted "
           "obstacle's, at the start).")
      .def(
          "step",
          [](ObstacleMotion& motion, double dt, const py::handle& turns) {
            const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
                as_ndarray(turns, "turns"));
            if (!a || a.ndim() != 1) throw py::value_error("turns must be a 1-D array of radians");
            const std::vector<double> t(a.data(), a.data() + a.shape(0));
            py::gil_scoped_release release;
            motion.step(dt, t);
          },
          py::arg("dt"), py::arg("turns"),
          "One step of dt seconds; `turns` holds one heading change (radians) per random walk, "
          "in their order (ValueError before anything moves when it does not).")
      .def_property_readonly("random_walks", &ObstacleMotion::random_walks,
                             "How many random walks there are (the turns a step takes).")
      .def_property_readonly("time", &ObstacleMotion::time, "Seconds since the start (the steps' dt summed).")
      .def("set_scripted", &ObstacleMotion::set_scripted, py::arg("index"), py::arg("x"), py::arg("y"),
           py::arg("vx"), py::arg("vy"), py::arg("present"),
           "Moves a scripted obstacle (its motion computed by the caller, as a crowd simulator's "
           "agents): position, velocity (metres, m/s) and presence. IndexError for a bad index, "
           "ValueError for one not scripted or a non-finite state.")
      .def_property_readonly(
          "present",
          [](const ObstacleMotion& motion) {
            py::array_t<bool> out(static_cast<py::ssize_t>(motion.obstacles().size()));
            auto w = out.mutable_unchecked<1>();
            for (size_t i = 0; i < motion.obstacles().size(); ++i) w(static_cast<py::ssize_t>(i)) = motion.obstacles()[i].present;
            return out;
          },
          "(N,) bool: which obstacles are in the world now (a replay outside its track is not).")
      .def_property_readonly(
          "positions",
          [](const ObstacleMotion& motion) {
            std::vector<Vec2> p;
            for (const auto& o : motion.obstacles()) p.push_back({o.x, o.y});
            return points_array(p);
          },
          "(N, 2) positions now, in the obstacles' order.")
      .def_property_readonly(
          "velocities",
          [](const ObstacleMotion& motion) {
            std::vector<Vec2> v;
            for (const auto& o : motion.obstacles()) v.push_back({o.vx, o.vy});
            return points_array(v);
          },
          "(N, 2) velocities now (patrols and static obstacles: 0).")
      .def_property_readonly(
          "legs",
          [](const ObstacleMotion& motion) {
            py::list legs;
            for (const auto& o : motion.obstacles()) legs.append(o.leg);
            return legs;
          },
          "Each patrol's next waypoint, counted from 0 (0 for the others).");
}

}  // namespace hapf::py_bind
