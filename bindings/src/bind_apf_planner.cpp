#include "arrays.hpp"
#include "hapf/apf_planner.hpp"

namespace hapf::py_bind {

namespace {

GradientSampling sampling_from(const std::string& name) {
  if (name == "nearest") return GradientSampling::NEAREST;
  if (name == "bilinear") return GradientSampling::BILINEAR;
  throw py::value_error("sampling must be 'nearest' or 'bilinear', got '" + name + "'");
}

std::string sampling_name(GradientSampling s) {
  return s == GradientSampling::NEAREST ? "nearest" : "bilinear";
}

std::string repr(const ApfParams& p) {
  return "ApfParams(step=" + float_repr(p.step) + ", max_iterations=" +
         std::to_string(p.max_iterations) + ", goal_tolerance=" + float_repr(p.goal_tolerance) +
         ", sampling='" + sampling_name(p.sampling) + "', gradient_tolerance=" +
         float_repr(p.gradient_tolerance) + ", oscillation_window=" +
         std::to_string(p.oscillation_window) + ", oscillation_radius=" +
         float_repr(p.oscillation_radius) + ", time_limit=" + float_repr(p.time_limit) + ")";
}


}  // namespace

void bind_apf_planner(py::module_& m) {
  py::enum_<ApfStatus>(m, "ApfStatus", "How an APF run ended.")
      .value("REACHED", ApfStatus::REACHED, "Within goal_tolerance of the goal.")
      .value("LOCAL_MINIMUM", ApfStatus::LOCAL_MINIMUM, "The gradient vanished away from the goal.")
      .value("OSCILLATION", ApfStatus::OSCILLATION,
             "No net progress over oscillation_window steps.")
      .value("COLLISION", ApfStatus::COLLISION,
             "The next step would enter an obstacle or leave the grid.")
      .value("MAX_ITERATIONS", ApfStatus::MAX_ITERATIONS, "max_iterations steps were taken.")
      .value("START_BLOCKED", ApfStatus::START_BLOCKED, "The start cell is an obstacle.")
      .value("TIME_LIMIT", ApfStatus::TIME_LIMIT, "time_limit seconds passed first.");

  py::class_<ApfParams>(m, "ApfParams", "Parameters of the APF gradient planner (cells).")
      .def(py::init([](double step, int max_iterations, double goal_tolerance,
                       const std::string& sampling, double gradient_tolerance,
                       int oscillation_window, double oscillation_radius, double time_limit) {
             ApfParams p{step, max_iterations, goal_tolerance, sampling_from(sampling),
                         gradient_tolerance, oscillation_window, oscillation_radius, time_limit};
             p.validate();
             return p;
           }),
           py::kw_only(), py::arg("step") = ApfParams{}.step,
           py::arg("max_iterations") = ApfParams{}.max_iterations,
           py::arg("goal_tolerance") = ApfParams{}.goal_tolerance,
           py::arg("sampling") = "nearest",
           py::arg("gradient_tolerance") = ApfParams{}.gradient_tolerance,
           py::arg("oscillation_window") = ApfParams{}.oscillation_window,
           py::arg("oscillation_radius") = ApfParams{}.oscillation_radius,
           py::arg("time_limit") = ApfParams{}.time_limit,
           "APF parameters; ValueError names any parameter out of range.")
      .def_property("step", [](const ApfParams& p) { return p.step; },
                    &set_checked<ApfParams, double, &ApfParams::step>, "Step length in cells, > 0.")
      .def_property("max_iterations", [](const ApfParams& p) { return p.max_iterations; },
                    &set_checked<ApfParams, int, &ApfParams::max_iterations>, "At most this many steps.")
      .def_property("goal_tolerance", [](const ApfParams& p) { return p.goal_tolerance; },
                    &set_checked<ApfParams, double, &ApfParams::goal_tolerance>,
                    "Reached within this distance of the goal, in cells.")
      .def_property(
          "sampling", [](const ApfParams& p) { return sampling_name(p.sampling); },
          [](ApfParams& p, const std::string& s) { p.sampling = sampling_from(s); },
          "'nearest' (the paper's) or 'bilinear' gradient read-out.")
      .def_property("gradient_tolerance", [](const ApfParams& p) { return p.gradient_tolerance; },
                    &set_checked<ApfParams, double, &ApfParams::gradient_tolerance>,
                    "A gradient norm at or below this is a local minimum.")
      .def_property("oscillation_window", [](const ApfParams& p) { return p.oscillation_window; },
                    &set_checked<ApfParams, int, &ApfParams::oscillation_window>,
                    "Steps over which net progress is required.")
      .def_property("oscillation_radius", [](const ApfParams& p) { return p.oscillation_radius; },
                    &set_checked<ApfParams, double, &ApfParams::oscillation_radius>,
                    "Progress means leaving this radius (cells) within the window.")
      .def_property("time_limit", [](const ApfParams& p) { return p.time_limit; },
                    &set_checked<ApfParams, double, &ApfParams::time_limit>,
                    "Stop with TIME_LIMIT after this many seconds (0: no limit).")
      .def("validate", &ApfParams::validate, "Raises ValueError naming a parameter out of range.")
      .def("__repr__", [](const ApfParams& p) { return repr(p); });

  py::class_<ApfResult>(m, "ApfResult", "The outcome of one APF run.")
      .def_readonly("status", &ApfResult::status, "Why the run ended (ApfStatus).")
      .def_property_readonly(
          "path", [](py::object self) { return matrix_view(self.cast<const ApfResult&>().path, self); },
          "(N, 2) float64 (row, col) positions, start first (read-only).")
      .def_readonly("iterations", &ApfResult::iterations, "Steps taken.")
      .def_property_readonly(
          "stop_point",
          [](const ApfResult& r) { return py::make_tuple(r.stop_point(0), r.stop_point(1)); },
          "(row, col) where the run stopped.")
      .def_readonly("metrics", &ApfResult::metrics, "PathMetrics of the path.")
      .def("__repr__", [](const ApfResult& r) {
        return std::string("ApfResult(status=") + to_string(r.status) +
               ", iterations=" + std::to_string(r.iterations) + ", stop_point=(" +
               float_repr(r.stop_point(0)) + ", " + float_repr(r.stop_point(1)) +
               "), metrics=" + repr(r.metrics) + ")";
      });

  m.def(
      "plan_apf",
      [](const Fields& fields, const py::handle& start, const py::handle& goal,
         const ApfParams* params) {
        const Cell s = to_cell(start, "start");
        const Cell g = to_cell(goal, "goal");
        const ApfParams p = params ? *params : ApfParams{};
        py::gil_scoped_release release;
        return plan_apf(fields, s, g, p);
      },
      py::arg("fields"), py::arg("start"), py::arg("goal"), py::arg("params") = py::none(),
      "The paper's Algorithm 1: from the (row, col) start, steps of fixed length down -grad U of "
      "`fields` until within goal_tolerance of `goal`, or trapped (LOCAL_MINIMUM, OSCILLATION), "
      "blocked (COLLISION) or out of iterations. IndexError for a start or goal off the grid.");
}

}  // namespace hapf::py_bind
