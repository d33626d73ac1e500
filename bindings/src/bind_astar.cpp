#include "arrays.hpp"
#include "bind_params.hpp"
#include "bind_search_result.hpp"
#include "hapf/astar.hpp"

#include <memory>
#include <mutex>

namespace hapf::py_bind {
namespace {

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
  bind_params<AStarParams>(m, "AStarParams",
                           "A* parameters. Edge cost a -> b with step length L and lambda = "
                           "potential_weight: 'additive' L + lambda U(b) (the paper's); "
                           "'length_weighted' L (1 + lambda U(b)) (Nav2 Smac 2D); 'trapezoid' "
                           "L (1 + lambda (U(a) + U(b)) / 2) (scikit-image MCP_Geometric).");

  py::class_<AStarResult> result(m, "AStarResult", "The outcome of one A* query.");
  bind_search_result(result);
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
           ">= 0 on free cells: each value the search reads is checked, else ValueError). Both arrays are read in place when "
           "C-contiguous (float64 for the potential) and kept alive by the planner.")
      .def(
          "plan",
          [](PyAStarPlanner& self, const py::handle& start, const py::handle& goal,
             double attractive_gain) {
            const Cell s = to_cell(start, "start");
            const Cell g = to_cell(goal, "goal");
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> guard(self.lock);
            // The metrics on first read (the planner's distance transform, once per planner):
            // a fresh planner that is asked only for the path does not compute it.
            const AStarParams kept = self.planner->params();
            AStarParams p = kept;
            p.compute_metrics = false;
            self.planner->set_params(p);
            AStarResult r;
            try {
              r = self.planner->plan(s, g, Heuristic::attractive_bound(attractive_gain));
            } catch (...) {
              self.planner->set_params(kept);  // a failed query leaves the parameters as they were
              throw;
            }
            self.planner->set_params(kept);
            const bool metrics = kept.compute_metrics;
            if (metrics && r.status == PlanStatus::REACHED) {
              PyAStarPlanner* owner = &self;  // kept alive by the result (keep_alive below)
              const CellPath path = r.path;
              r.deferred_metrics = std::make_shared<DeferredMetrics>([owner, path] {
                std::lock_guard<std::mutex> again(owner->lock);
                return owner->planner->metrics_of(path);
              });
            }
            return r;
          },
          py::arg("start"), py::arg("goal"), py::kw_only(), py::arg("attractive_gain") = 0.0,
          py::keep_alive<0, 1>(),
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
               std::to_string(self.planner->cols()) + "), params=" + std::string(py::repr(py::cast(self.planner->params()))) + ")";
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
        // The metrics on first read: a call that never reads them skips their distance
        // transform (deferred_metrics.hpp); the values are the same.
        return plan_astar_metrics_on_read(occ.view(), pot.view(), s, g, p,
                                          Heuristic::attractive_bound(attractive_gain));
      },
      py::arg("occupancy"), py::arg("potential"), py::arg("start"), py::arg("goal"),
      py::arg("params") = py::none(), py::kw_only(), py::arg("attractive_gain") = 0.0,
      "A* from start to goal, (row, col) cells, on a 2-D bool/uint8 occupancy and a potential of "
      "the same shape (finite and >= 0 on free cells; each value the search reads is checked). "
      "Metrics are computed on first read of result.metrics. The path is optimal for the cost model "
      "(heuristic_weight 1). attractive_gain as in AStarPlanner.plan. IndexError for a start or "
      "goal off the grid; ValueError for bad shapes, potentials or parameters.");
}

}  // namespace hapf::py_bind
