#include "hapf/footprint.hpp"
#include "shape_arrays.hpp"

namespace hapf::py_bind {

void bind_footprint(py::module_& m) {
  py::class_<Footprint>(m, "Footprint",
                        "A robot's footprint: a disc about its centre, or a simple polygon in the "
                        "robot frame (x forward, y left, metres) that holds the centre.")
      .def_static("disc", &Footprint::disc, py::arg("radius"),
                  "A disc of `radius` metres; ValueError unless finite and > 0.")
      .def_static(
          "polygon",
          [](const py::handle& vertices) { return Footprint::polygon(to_points(vertices, "footprint")); },
          py::arg("vertices"),
          "A polygon from an (N, 2) array of (x, y); ValueError unless it has 3 or more finite "
          "vertices, is simple, and holds the centre (0, 0) strictly inside.")
      .def_property_readonly("is_disc", &Footprint::is_disc, "True for a disc.")
      .def_property_readonly("radius", &Footprint::radius,
                             "The disc's radius, or the polygon's circumscribed radius (metres).")
      .def_property_readonly("inscribed_radius", &Footprint::inscribed_radius,
                             "The largest disc about the centre inside the footprint (metres).")
      .def_property_readonly(
          "vertices", [](const Footprint& f) { return points_array(f.vertices()); },
          "(N, 2) float64 vertices in the robot frame (empty for a disc).")
      .def(
          "placed", [](const Footprint& f, const py::handle& pose) { return points_array(f.placed(to_pose(pose))); },
          py::arg("pose"), "(N, 2) vertices in the world at pose (x, y, yaw).")
      .def(
          "clearance_to_disc",
          [](const Footprint& f, const py::handle& pose, const py::handle& disc) {
            const auto d = to_floats(disc, "disc", 3, "(x, y, radius)");
            return footprint_clearance(f, to_pose(pose), Disc{d[0], d[1], d[2]});
          },
          py::arg("pose"), py::arg("disc"),
          "Signed clearance (metres) at pose to the disc (x, y, radius): below 0 on overlap.")
      .def(
          "clearance_to_box",
          [](const Footprint& f, const py::handle& pose, const py::handle& box) {
            const auto b = to_floats(box, "box", 4, "(x, y, width, height)");
            return footprint_clearance(f, to_pose(pose), Box{b[0], b[1], b[2], b[3]});
          },
          py::arg("pose"), py::arg("box"),
          "Signed clearance (metres) at pose to the axis-aligned box (centre x, centre y, width, "
          "height): below 0 on overlap.")
      .def("__repr__",
           [](const Footprint& f) {
             if (f.is_disc()) return "Footprint.disc(" + float_repr(f.radius()) + ")";
             std::string out = "Footprint.polygon([";
             for (size_t i = 0; i < f.vertices().size(); ++i) {
               out += (i ? ", [" : "[") + float_repr(f.vertices()[i].x) + ", " +
                      float_repr(f.vertices()[i].y) + "]";
             }
             return out + "])";
           })
      .def(py::pickle(
          [](const Footprint& f) -> py::tuple {
            if (f.is_disc()) return py::make_tuple(f.radius(), py::none());
            return py::make_tuple(py::none(), points_array(f.vertices()));
          },
          [](const py::tuple& t) {
            return t[1].is_none() ? Footprint::disc(t[0].cast<double>())
                                  : Footprint::polygon(to_points(t[1], "footprint"));
          }));
}

}  // namespace hapf::py_bind
