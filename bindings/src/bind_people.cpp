#include "bind_params.hpp"
#include "hapf/evasion.hpp"
#include "hapf/people_tracker.hpp"
#include "shape_arrays.hpp"

#include <optional>

namespace hapf::py_bind {
namespace {

std::vector<double> to_ranges(const py::handle& ranges) {
  const auto r = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
      as_ndarray(ranges, "ranges"));
  if (!r || r.ndim() != 1) throw py::value_error("ranges must be a 1-D array of metres");
  return {r.data(), r.data() + r.shape(0)};
}

// Movers from an (N, 5) array of (x, y, vx, vy, radius).
std::vector<MovingDisc> to_movers(const py::handle& obj) {
  const auto a = to_rows(obj, "movers", 5, "(x, y, vx, vy, radius)");
  std::vector<MovingDisc> out(static_cast<size_t>(a.shape(0)));
  for (size_t i = 0; i < out.size(); ++i) {
    out[i] = {a.at(i, 0), a.at(i, 1), a.at(i, 2), a.at(i, 3), a.at(i, 4)};
  }
  return out;
}

}  // namespace

void bind_people(py::module_& m) {
  bind_params<TrackerParams>(m, "TrackerParams",
                             "The people tracker's clustering, association and velocity fit.");
  bind_params<EvasionParams>(m, "EvasionParams",
                             "The evasion's horizon, safe gap and command lattice.");
  m.def(
      "scan_clusters",
      [](const py::handle& sensor, const py::handle& ranges, const LidarParams& lidar,
         const TrackerParams& params, const GridMap* background) {
        const Pose2 at = to_pose(sensor, "sensor");
        const std::vector<double> r = to_ranges(ranges);
        std::vector<ScanCluster> clusters;
        {
          py::gil_scoped_release release;
          std::optional<Background> b;
          if (background != nullptr) b.emplace(*background);
          clusters = scan_clusters(at, r, lidar, params, b ? &*b : nullptr);
        }
        return rows_array(clusters, 3, [](const ScanCluster& c, double* row) {
          row[0] = c.x, row[1] = c.y, row[2] = c.radius;
        });
      },
      py::arg("sensor"), py::arg("ranges"), py::arg("lidar"), py::kw_only(),
      py::arg("params") = TrackerParams{}, py::arg("background") = nullptr,
      "The person-sized clusters of one scan from the sensor pose (x, y, yaw) as an (N, 3) "
      "array of discs (x, y, radius; metres): runs of hits of neighbouring beams within "
      "cluster_gap, at most max_width wide, each centred one radius beyond its nearest hit. "
      "Hits on the `background` GridMap's obstacles (grown by a cell), when given, are "
      "set aside.");
  py::class_<PeopleTracker>(m, "PeopleTracker",
                            "People followed from scan to scan: clusters paired with tracks, "
                            "nearest first within the gate, each track's velocity the "
                            "least-squares slope of its last sightings.")
      .def(py::init([](const TrackerParams& params, const GridMap* background) {
             return background == nullptr ? PeopleTracker(params) : PeopleTracker(params, *background);
           }),
           py::kw_only(), py::arg("params") = TrackerParams{}, py::arg("background") = nullptr,
           "A tracker; with a `background` GridMap (the static map), hits on its obstacles "
           "(grown by a cell) are never people.")
      .def(
          "update",
          [](PeopleTracker& tracker, const py::handle& sensor, const py::handle& ranges,
             const LidarParams& lidar, double t) {
            const Pose2 at = to_pose(sensor, "sensor");
            const std::vector<double> r = to_ranges(ranges);
            py::gil_scoped_release release;
            tracker.update(at, r, lidar, t);
          },
          py::arg("sensor"), py::arg("ranges"), py::arg("lidar"), py::arg("t"),
          "One scan from the sensor pose (x, y, yaw) at time t (seconds, after the last "
          "update's). ValueError, before any change, on ranges that do not fit the lidar or "
          "a t not after the last.")
      .def(
          "tracks",
          [](const PeopleTracker& tracker) {
            return rows_array(tracker.tracks(), 8, [](const Track& t, double* row) {
              row[0] = static_cast<double>(t.id), row[1] = t.x, row[2] = t.y, row[3] = t.vx,
              row[4] = t.vy, row[5] = t.radius, row[6] = static_cast<double>(t.hits),
              row[7] = static_cast<double>(t.missed);
            });
          },
          "The tracks seen at least min_hits times, predicted to the last update: an (N, 8) "
          "array of id, x, y, vx, vy, radius, hits, missed (metres, m/s).")
      .def_property_readonly("updates", &PeopleTracker::updates, "Updates so far.")
      .def_property_readonly("params", &PeopleTracker::params, "The parameters.");
  m.def(
      "mover_gap",
      [](const py::handle& points, double dt, double radius, const py::handle& movers, double patience,
         double spread) {
        const std::vector<Vec2> p = to_points(points, "points");
        const std::vector<MovingDisc> ms = to_movers(movers);
        py::gil_scoped_release release;
        return mover_gap(p, dt, radius, ms, patience, spread);
      },
      py::arg("points"), py::arg("dt"), py::arg("radius"), py::arg("movers"), py::kw_only(),
      py::arg("patience") = 0.0, py::arg("spread") = 0.0,
      "The least gap (metres, + patience t at t seconds) between a robot of `radius` whose "
      "centre is at points[k] at (k + 1) dt and the movers ((N, 5): x, y, vx, vy, radius) "
      "walking on at their velocities, each radius grown by spread t; +inf with none.");
  m.def(
      "evade_movers",
      [](const GridMap& grid, const py::handle& distance, double threshold, const py::handle& state,
         const py::handle& command, double dt, const DiffDriveLimits& limits, double radius,
         const py::handle& movers, const EvasionParams& params, const py::object& preferred) {
        const double prefer = preferred.is_none() ? std::numeric_limits<double>::quiet_NaN()
                                                  : preferred.cast<double>();
        const BorrowedField d = borrow_field(distance, "distance");
        const std::vector<MovingDisc> ms = to_movers(movers);
        const GridFrame frame = grid.frame();
        const RobotState s = to_state(state);
        const Twist2 c = to_twist(command, "command");
        EvadedCommand out;
        {
          py::gil_scoped_release release;
          out = evade_movers(d.view(), frame, threshold, s, c, dt, limits, radius, ms, params, prefer);
        }
        return py::make_tuple(out.command.v, out.command.w, points_array(out.points), out.gap,
                              out.evaded ? py::object(py::float_(out.heading)) : py::object(py::none()));
      },
      py::arg("grid"), py::arg("distance"), py::arg("threshold"), py::arg("state"), py::arg("command"),
      py::arg("dt"), py::arg("limits"), py::kw_only(), py::arg("radius"), py::arg("movers"),
      py::arg("params") = EvasionParams{}, py::arg("preferred") = py::none(),
      "The command (v, w), unless a mover ((N, 5): x, y, vx, vy, radius; metres, m/s) "
      "walking on would come within safe_gap of the robot (edge `radius` metres from its "
      "centre) following it over the horizon; then the (v, w) of a lattice over the window "
      "whose roll-out keeps the widest gap and its centre out of the configuration space "
      "(distance <= threshold) over the horizon, nearest the command among equals. "
      "Among equal gaps the heading nearest `preferred` (radians: the last evasion's) wins, "
      "else the straightest. Returns (v, w, points, gap, heading): heading is the one "
      "turned to when it evaded, else None.");
}

}  // namespace hapf::py_bind
