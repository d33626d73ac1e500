// The local planners (DWA, MPPI, RPP) and their shared costmap view and result: convert
// and forward only. Every compute releases the GIL.
#include "bind_params.hpp"
#include "hapf/dwa.hpp"
#include "hapf/footprint.hpp"
#include "hapf/local_costmap.hpp"
#include "hapf/local_plan.hpp"
#include "hapf/mppi.hpp"
#include "hapf/rpp.hpp"
#include "shape_arrays.hpp"

namespace hapf::py_bind {
namespace {

// The problem's parts from Python: the belief's distance (borrowed), the path and goal.
struct ProblemArgs {
  BorrowedField distance;
  LocalProblem problem;
};

ProblemArgs problem_args(const py::handle& distance, const py::handle& state, const py::handle& path,
                         const py::handle& goal, double dt, const DiffDriveLimits& limits) {
  ProblemArgs a{borrow_field(distance, "distance"), {}};
  a.problem.state = to_state(state);
  a.problem.path = to_points(path, "path");
  const auto g = to_floats(goal, "goal", 2, "(x, y), metres");
  a.problem.goal = {g[0], g[1]};
  a.problem.dt = dt;
  a.problem.limits = limits;
  return a;
}

py::array_t<double> poses_array(const std::vector<Pose2>& poses) {
  return rows_array(poses, 3, [](const Pose2& p, double* row) {
    row[0] = p.x, row[1] = p.y, row[2] = p.yaw;
  });
}

// Runs `solve(costmap, problem)` without the GIL on a costmap view of the borrowed distance.
template <typename Solve>
LocalPlan run(const GridMap& grid, const Footprint& footprint, const LocalCostmapParams& costmap,
              const py::handle& distance, const py::handle& state, const py::handle& path,
              const py::handle& goal, double dt, const DiffDriveLimits& limits, Solve&& solve) {
  ProblemArgs a = problem_args(distance, state, path, goal, dt, limits);
  const LocalCostmap view(a.distance.view(), grid.frame(), footprint, costmap);
  py::gil_scoped_release release;
  return solve(view, a.problem);
}

const char* const kComputeDoc =
    "One control step on the belief's `distance` (cells, placed by `grid`) for the robot's "
    "`footprint`: `state` (x, y, yaw, v, w), the global `path` ((N, 2) world points, metres), "
    "the `goal` (x, y), the control period `dt` and the robot's `limits`; `costmap` says how "
    "the distance is read. Returns a LocalPlan. ValueError on a bad argument.";

// A stateful planner class (Dwa, Mppi): its params, compute and reset, bound once.
template <typename Planner, typename Params>
py::class_<Planner> bind_planner(py::module_& m, const char* name, const char* doc,
                                 const char* reset_doc) {
  py::class_<Planner> cls(m, name, doc);
  cls.def(py::init<const Params&>(), py::arg("params") = Params{})
      .def_property_readonly("params", &Planner::params, "The parameters.")
      .def(
          "compute",
          [](Planner& planner, const GridMap& grid, const py::handle& distance,
             const Footprint& footprint, const py::handle& state, const py::handle& path,
             const py::handle& goal, double dt, const DiffDriveLimits& limits,
             const LocalCostmapParams& costmap) {
            return run(grid, footprint, costmap, distance, state, path, goal, dt, limits,
                       [&](const LocalCostmap& c, const LocalProblem& p) { return planner.compute(c, p); });
          },
          py::arg("grid"), py::arg("distance"), py::arg("footprint"), py::arg("state"), py::arg("path"),
          py::arg("goal"), py::arg("dt"), py::arg("limits"), py::kw_only(),
          py::arg("costmap") = LocalCostmapParams{}, kComputeDoc)
      .def("reset", &Planner::reset, reset_doc);
  return cls;
}

}  // namespace

void bind_local_planners(py::module_& m) {
  bind_params<LocalCostmapParams>(m, "LocalCostmapParams",
                                  "How the local planners read the belief's distance field: Nav2's "
                                  "inflation and the footprint's collision margin.");
  bind_params<DwaParams>(m, "DwaParams", "DWA's parameters (Nav2 DWB's names and defaults).");
  bind_params<MppiParams>(m, "MppiParams", "MPPI's parameters (Nav2 MPPI's names and defaults).");
  bind_params<RppParams>(m, "RppParams",
                         "Regulated Pure Pursuit's parameters (Nav2's names and defaults).");

  py::class_<LocalPlan>(m, "LocalPlan",
                        "A local planner's answer: a status, the command within the dynamic window, "
                        "the chosen trajectory and its score.")
      .def_readonly("status", &LocalPlan::status,
                    "REACHED: a command was found; COLLISION: every candidate met an obstacle "
                    "and the command brakes; NO_PATH: the path was empty.")
      .def_property_readonly(
          "command", [](const LocalPlan& p) { return py::make_tuple(p.command.v, p.command.w); },
          "(v, w): m/s, rad/s.")
      .def_property_readonly(
          "trajectory", [](const LocalPlan& p) { return poses_array(p.trajectory); },
          "(N, 3) poses (x, y, yaw) of the chosen rollout, from the robot's pose.")
      .def_readonly("score", &LocalPlan::score, "The chosen rollout's cost (lower is better).")
      .def_readonly("candidates", &LocalPlan::candidates,
                    "Rollouts scored (DWA: those that stayed free of obstacles).")
      .def("__repr__", [](const LocalPlan& p) {
        return "LocalPlan(status=" + std::string(to_string(p.status)) + ", command=(" +
               std::to_string(p.command.v) + ", " + std::to_string(p.command.w) + "))";
      });

  m.def(
      "local_collision",
      [](const GridMap& grid, const py::handle& distance, const Footprint& footprint,
         const py::handle& pose, const LocalCostmapParams& costmap) {
        const BorrowedField d = borrow_field(distance, "distance");
        return LocalCostmap(d.view(), grid.frame(), footprint, costmap).in_collision(to_pose(pose));
      },
      py::arg("grid"), py::arg("distance"), py::arg("footprint"), py::arg("pose"), py::kw_only(),
      py::arg("costmap") = LocalCostmapParams{},
      "True when the footprint at pose (x, y, yaw) meets an obstacle of the belief's distance "
      "(cells) as the local planners read it: within the footprint plus collision_margin cells "
      "of an occupied cell's centre, or off the map.");
  m.def(
      "dynamic_window",
      [](const py::handle& state, double dt, const DiffDriveLimits& limits) {
        const VelocityWindow w = dynamic_window(to_state(state), dt, limits);
        return py::make_tuple(w.v_lo, w.v_hi, w.w_lo, w.w_hi);
      },
      py::arg("state"), py::arg("dt"), py::arg("limits"),
      "The dynamic window (v_lo, v_hi, w_lo, w_hi) of state (x, y, yaw, v, w) for a control "
      "period of dt seconds: the speeds reachable at the accelerations, within the limits.");

  bind_planner<Dwa, DwaParams>(
      m, "Dwa",
      "The Dynamic Window Approach as Nav2's DWB runs it (Fox, Burgard & Thrun 1997): samples of "
      "the window rolled out, colliding ones discarded, the rest scored by DWB's critics.",
      "Forget the oscillation memory (a new episode).");
  bind_planner<Mppi, MppiParams>(
      m, "Mppi",
      "Model Predictive Path Integral control as Nav2's MPPI runs it (Williams et al. 2017): noisy "
      "control sequences rolled out, scored by Nav2's critics and averaged by their softmax; seeded "
      "and deterministic on any number of threads.",
      "A zero sequence and a fresh noise stream (a new episode).")
      .def_property_readonly(
          "control_sequence",
          [](const Mppi& mppi) {
            std::vector<Vec2> rows;
            for (const Twist2& u : mppi.control_sequence()) rows.push_back({u.v, u.w});
            return points_array(rows);
          },
          "(time_steps, 2) controls (v, w) of the current sequence.");

  m.def(
      "rpp_compute",
      [](const RppParams& params, const GridMap& grid, const py::handle& distance, const Footprint& footprint,
         const py::handle& state, const py::handle& path, const py::handle& goal, double dt,
         const DiffDriveLimits& limits, const LocalCostmapParams& costmap) {
        return run(grid, footprint, costmap, distance, state, path, goal, dt, limits,
                   [&](const LocalCostmap& c, const LocalProblem& p) { return rpp_compute(params, c, p); });
      },
      py::arg("params"), py::arg("grid"), py::arg("distance"), py::arg("footprint"), py::arg("state"),
      py::arg("path"), py::arg("goal"), py::arg("dt"), py::arg("limits"), py::kw_only(),
      py::arg("costmap") = LocalCostmapParams{},
      "One control step of Regulated Pure Pursuit (Macenski et al. 2023) with `params`; the rest "
      "as Dwa.compute.");
  m.def("regulated_linear_velocity", &regulated_linear_velocity, py::arg("params"), py::arg("curvature"),
        py::arg("obstacle_distance"), py::arg("remaining"),
        "RPP's regulated speed (m/s) for a path of `curvature` (1/m), the nearest obstacle "
        "`obstacle_distance` metres away and `remaining` metres of plan left: by curvature and by "
        "proximity, at least the minimum speed, slowed on the approach; before the limits.");
}

}  // namespace hapf::py_bind
