#include "arrays.hpp"
#include "hapf/plan_status.hpp"

namespace hapf::py_bind {

void bind_plan_status(py::module_& m) {
  py::enum_<PlanStatus> status(m, "PlanStatus",
                               "How a planner run ended: the one outcome type of every planner.");
  for (const auto& [value, name] : EnumNames<PlanStatus>::names) status.value(name, value);
}

}  // namespace hapf::py_bind
