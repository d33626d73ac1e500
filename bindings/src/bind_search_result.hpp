// The properties of a search's result (AStarResult and the results derived from it): the
// result core plus the path's cost and length.
#pragma once

#include "arrays.hpp"
#include "bind_plan_result.hpp"
#include "hapf/astar.hpp"

#include <string>

namespace hapf::py_bind {

/// Binds the result core, cost and length on an AStarResult class.
inline void bind_search_result(py::class_<AStarResult>& cls) {
  bind_plan_result<AStarResult, CellPath>(
      cls, "(N, 2) int64 (row, col) cells, start to goal (read-only); empty unless REACHED.");
  cls.def_readonly("cost", &AStarResult::cost, "Path cost under the cost model; inf unless REACHED.")
      .def_readonly("length", &AStarResult::length,
                    "Geometric length in cells (straight 1, diagonal sqrt 2); inf unless REACHED.");
}

/// The fields of a search outcome for a __repr__.
inline std::string search_repr(const AStarResult& r) {
  return std::string("status=") + to_string(r.status) + ", cost=" + float_repr(r.cost) +
         ", length=" + float_repr(r.length) + ", expansions=" + std::to_string(r.expansions.value_or(0)) +
         ", path_cells=" + std::to_string(r.path.rows());
}

}  // namespace hapf::py_bind
