// The properties of the result core that every planner's result has (hapf/plan_result.hpp),
// registered once per result class.
#pragma once

#include "arrays.hpp"
#include "hapf/plan_result.hpp"

#include <pybind11/stl.h>

#include <string>

namespace hapf::py_bind {

/// Binds status, path, metrics, iterations, expansions and expanded on `cls` (T derives from PlanResult<Path>).
template <typename T, typename Path>
void bind_plan_result(py::class_<T>& cls, const char* path_doc) {
  using Core = PlanResult<Path>;
  cls.def_property_readonly(
         "status", [](const T& t) { return static_cast<const Core&>(t).status; },
         "Why the run ended (PlanStatus).")
      .def_property_readonly(
          "path", [](py::object self) { return matrix_view(static_cast<const Core&>(self.cast<const T&>()).path, self); },
          path_doc)
      .def_property_readonly(
          "metrics",
          [](const T& t) {
            const Core& r = t;
            py::gil_scoped_release release;  // deferred metrics run a distance transform
            return r.path_metrics();
          },
          "PathMetrics of the path (zeros when not computed; a one-shot A* computes them on "
          "first read).")
      .def_property_readonly(
          "iterations", [](const T& t) { return static_cast<const Core&>(t).iterations; },
          "Steps taken, for planners that step (APF); None for searches.")
      .def_property_readonly(
          "expansions", [](const T& t) { return static_cast<const Core&>(t).expansions; },
          "Cells expanded, for searches; None for planners that step.")
      .def_property_readonly(
          "expanded",
          [](py::object self) -> py::object {
            const Core& r = self.cast<const T&>();
            if (r.expanded.size() == 0) return py::none();
            return occupancy_view(r.expanded, self);
          },
          "Bool mask of expanded cells when record_expanded was set, else None.");
}

}  // namespace hapf::py_bind
