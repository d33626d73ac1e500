// The properties shared by AStarResult and HybridResult: the outcome of a search.
#pragma once

#include "arrays.hpp"
#include "hapf/astar.hpp"

namespace hapf::py_bind {

/// Binds path, status, cost, length, expansions, expanded and metrics on `cls`, read through `search`.
template <typename T, typename Getter>
void bind_search_properties(py::class_<T>& cls, Getter search) {
  cls.def_property_readonly(
         "status", [search](const T& t) { return search(t).status; }, "Why the search ended (AStarStatus).")
      .def_property_readonly(
          "path",
          [search](py::object self) { return matrix_view(search(self.cast<const T&>()).path, self); },
          "(N, 2) int64 (row, col) cells, start to goal (read-only); empty unless REACHED.")
      .def_property_readonly(
          "cost", [search](const T& t) { return search(t).cost; },
          "Path cost under the cost model; inf unless REACHED.")
      .def_property_readonly(
          "length", [search](const T& t) { return search(t).length; },
          "Geometric length in cells (straight 1, diagonal sqrt 2); inf unless REACHED.")
      .def_property_readonly(
          "expansions", [search](const T& t) { return search(t).expansions; },
          "Cells expanded (taken off the open list).")
      .def_property_readonly(
          "expanded",
          [search](py::object self) -> py::object {
            const AStarResult& r = search(self.cast<const T&>());
            if (r.expanded.size() == 0) return py::none();
            return occupancy_view(r.expanded, self);
          },
          "Bool mask of expanded cells when record_expanded was set, else None.")
      .def_property_readonly(
          "metrics", [search](const T& t) { return search(t).metrics; },
          "PathMetrics of the path (zeros when not computed or not REACHED).");
}

/// The fields of a search outcome for a __repr__.
inline std::string search_repr(const AStarResult& r) {
  return std::string("status=") + to_string(r.status) + ", cost=" + float_repr(r.cost) +
         ", length=" + float_repr(r.length) + ", expansions=" + std::to_string(r.expansions) +
         ", path_cells=" + std::to_string(r.path.rows());
}

}  // namespace hapf::py_bind
