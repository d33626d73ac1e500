#include "arrays.hpp"
#include "bind_astar.hpp"
#include "hapf/astar.hpp"

#include <memory>
#include <mutex>

namespace hapf::py_bind {
namespace {

std::string repr(const AStarParams& p) {
  return std::string("AStarParams(cost_model='") + to_string(p.cost_model) +
         "', potential_weight=" + float_repr(p.potential_weight) +
         ", connectivity=" + std::to_string(p.connectivity) +
         ", corner_cutting=" + (p.corner_cutting ? "True" : "False") +
         ", heuristic_weight=" + float_repr(p.heuristic_weight) +
         ", record_expanded=" + (p.record_expanded ? "True" : "False") +
         ", compute_metrics=" + (p.compute_metrics ? "True" : "False") +
         ", max_expansions=" + std::to_string(p.max_expansions) +
         ", time_limit=" + float_repr(p.time_limit) + ")";
}


// The planner with the arrays it reads kept alive, and a lock: a query mutates the
// planner's buffers, so concurrent calls on one planner are serialised.
struct PyAStarPlanner {
  BorrowedOccupancy occupancy;
  BorrowedField potential;
  std::unique_ptr<AStarPlanner> planner;
  std::mutex lock;
};

}  // namespace

void bind_astar(py::module_& m) {
  py::enum_<AStarStatus>(m, "AStarStatus", "How an A* query ended.")
      .value("REACHED", AStarStatus::REACHED, "An optimal path for the cost model was found.")
      .value("NO_PATH", AStarStatus::NO_PATH, "The goal cannot be reached from the start.")
      .value("START_BLOCKED", AStarStatus::START_BLOCKED, "The start cell is an obstacle.")
      .value("GOAL_BLOCKED", AStarStatus::GOAL_BLOCKED, "The goal cell is an obstacle.")
      .value("EXPANSION_LIMIT", AStarStatus::EXPANSION_LIMIT,
             "max_expansions cells were expanded without reaching the goal.")
      .value("TIME_LIMIT", AStarStatus::TIME_LIMIT,
             "time_limit seconds passed without reaching the goal.");

  py::class_<AStarParams>(m, "AStarParams",
                          "A* parameters. Edge cost a -> b with step length L and lambda = "
                          "potential_weight: 'additive' L + lambda U(b) (the paper's); "
                          "'length_weighted' L (1 + lambda U(b)) (Nav2 Smac 2D); 'trapezoid' "
                          "L (1 + lambda (U(a) + U(b)) / 2) (scikit-image MCP_Geometric).")
      .def(py::init([](const std::string& cost_model, double potential_weight, int connectivity,
                       bool corner_cutting, double heuristic_weight, bool record_expanded,
                       bool compute_metrics, std::int64_t max_expansions, double time_limit) {
             AStarParams p{cost_model_from_string(cost_model), potential_weight, connectivity,
                           corner_cutting, heuristic_weight, record_expanded, compute_metrics,
                           max_expansions, time_limit};
             p.validate();
             return p;
           }),
           py::kw_only(), py::arg("cost_model") = "length_weighted",
           py::arg("potential_weight") = AStarParams{}.potential_weight,
           py::arg("connectivity") = AStarParams{}.connectivity,
           py::arg("corner_cutting") = AStarParams{}.corner_cutting,
           py::arg("heuristic_weight") = AStarParams{}.heuristic_weight,
           py::arg("record_expanded") = AStarParams{}.record_expanded,
           py::arg("compute_metrics") = AStarParams{}.compute_metrics,
           py::arg("max_expansions") = AStarParams{}.max_expansions,
           py::arg("time_limit") = AStarParams{}.time_limit,
           "A* parameters; ValueError names any parameter out of range.")
      .def_property(
          "cost_model", [](const AStarParams& p) { return std::string(to_string(p.cost_model)); },
          [](AStarParams& p, const std::string& name) { p.cost_model = cost_model_from_string(name); },
          "'additive', 'length_weighted' or 'trapezoid'.")
      .def_property("potential_weight", [](const AStarParams& p) { return p.potential_weight; },
                    &set_checked<AStarParams, double, &AStarParams::potential_weight>,
                    "lambda, finite and >= 0 (0: plain shortest paths).")
      .def_property("connectivity", [](const AStarParams& p) { return p.connectivity; },
                    &set_checked<AStarParams, int, &AStarParams::connectivity>, "4 or 8 neighbours.")
      .def_property("corner_cutting", [](const AStarParams& p) { return p.corner_cutting; },
                    &set_checked<AStarParams, bool, &AStarParams::corner_cutting>,
                    "Allow a diagonal step past blocked orthogonal neighbours (default False, the "
                    "MovingAI rule).")
      .def_property("heuristic_weight", [](const AStarParams& p) { return p.heuristic_weight; },
                    &set_checked<AStarParams, double, &AStarParams::heuristic_weight>,
                    ">= 1; above 1, weighted A*: cost at most this times the optimum.")
      .def_property("record_expanded", [](const AStarParams& p) { return p.record_expanded; },
                    &set_checked<AStarParams, bool, &AStarParams::record_expanded>,
                    "Return the mask of expanded cells.")
      .def_property("compute_metrics", [](const AStarParams& p) { return p.compute_metrics; },
                    &set_checked<AStarParams, bool, &AStarParams::compute_metrics>,
                    "Fill result.metrics (needs the distance transform).")
      .def_property("max_expansions", [](const AStarParams& p) { return p.max_expansions; },
                    &set_checked<AStarParams, std::int64_t, &AStarParams::max_expansions>,
                    "Stop with EXPANSION_LIMIT after this many expansions (0: no limit).")
      .def_property("time_limit", [](const AStarParams& p) { return p.time_limit; },
                    &set_checked<AStarParams, double, &AStarParams::time_limit>,
                    "Stop with TIME_LIMIT after this many seconds (0: no limit).")
      .def("validate", &AStarParams::validate, "Raises ValueError naming a parameter out of range.")
      .def("__repr__", [](const AStarParams& p) { return repr(p); });

  py::class_<AStarResult> result(m, "AStarResult", "The outcome of one A* query.");
  bind_search_properties<AStarResult>(result, [](const AStarResult& r) -> const AStarResult& { return r; });
  result.def("__repr__", [](const AStarResult& r) { return "AStarResult(" + search_repr(r) + ")"; });

  py::class_<PyAStarPlanner>(m, "AStarPlanner",
                             "A* on one map and potential, keeping its buffers between queries. "
                             "Calls on one planner are serialised; use one planner per thread for "
                             "parallel queries.")
      .def(py::init([](const py::handle& occupancy, const py::handle& potential,
                       const AStarParams* params) {
             auto self = std::make_unique<PyAStarPlanner>();
             self->occupancy = borrow_occupancy(occupancy);
             self->potential = borrow_field(potential, "potential");
             require_same_shape(self->occupancy.array, "occupancy", self->potential.array, "potential");
             const AStarParams p = params ? *params : AStarParams{};
             py::gil_scoped_release release;
             self->planner = std::make_unique<AStarPlanner>(self->occupancy.view(),
                                                            self->potential.view(), p);
             return self;
           }),
           py::arg("occupancy"), py::arg("potential"), py::arg("params") = py::none(),
           "Planner on a 2-D bool/uint8 occupancy and a potential of the same shape (finite and "
           ">= 0 on free cells, else ValueError). Both arrays are read in place when "
           "C-contiguous (float64 for the potential) and kept alive by the planner.")
      .def(
          "plan",
          [](PyAStarPlanner& self, const py::handle& start, const py::handle& goal,
             double attractive_gain) {
            const Cell s = to_cell(start, "start");
            const Cell g = to_cell(goal, "goal");
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> guard(self.lock);
            return self.planner->plan(s, g, attractive_gain);
          },
          py::arg("start"), py::arg("goal"), py::kw_only(), py::arg("attractive_gain") = 0.0,
          "The optimal path between two (row, col) cells; IndexError when one is off the grid. "
          "attractive_gain > 0 promises potential >= 1/2 attractive_gain |x - goal|^2 on free "
          "cells (a total field built for this goal) and tightens the heuristic; the path stays "
          "optimal when the promise holds.")
      .def_property(
          "params", [](const PyAStarPlanner& self) { return self.planner->params(); },
          [](PyAStarPlanner& self, const AStarParams& p) {
            std::lock_guard<std::mutex> guard(self.lock);
            self.planner->set_params(p);
          },
          "The AStarParams of later queries (a copy; assign to change).")
      .def_property_readonly(
          "shape", [](const PyAStarPlanner& self) { return py::make_tuple(self.planner->rows(), self.planner->cols()); },
          "(rows, cols) of the map.")
      .def("__repr__", [](const PyAStarPlanner& self) {
        return "AStarPlanner(shape=(" + std::to_string(self.planner->rows()) + ", " +
               std::to_string(self.planner->cols()) + "), params=" + repr(self.planner->params()) + ")";
      });

  m.def(
      "plan_astar",
      [](const py::handle& occupancy, const py::handle& potential, const py::handle& start,
         const py::handle& goal, const AStarParams* params, double attractive_gain) {
        const BorrowedOccupancy occ = borrow_occupancy(occupancy);
        const BorrowedField pot = borrow_field(potential, "potential");
        require_same_shape(occ.array, "occupancy", pot.array, "potential");
        const Cell s = to_cell(start, "start");
        const Cell g = to_cell(goal, "goal");
        const AStarParams p = params ? *params : AStarParams{};
        py::gil_scoped_release release;
        return plan_astar(occ.view(), pot.view(), s, g, p, attractive_gain);
      },
      py::arg("occupancy"), py::arg("potential"), py::arg("start"), py::arg("goal"),
      py::arg("params") = py::none(), py::kw_only(), py::arg("attractive_gain") = 0.0,
      "A* from start to goal, (row, col) cells, on a 2-D bool/uint8 occupancy and a potential of "
      "the same shape (finite and >= 0 on free cells). The path is optimal for the cost model "
      "(heuristic_weight 1). attractive_gain as in AStarPlanner.plan. IndexError for a start or "
      "goal off the grid; ValueError for bad shapes, potentials or parameters.");
}

}  // namespace hapf::py_bind
