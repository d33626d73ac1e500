#include "arrays.hpp"
#include "hapf/nav2_costs.hpp"

namespace hapf::py_bind {

void bind_nav2_costs(py::module_& m) {
  m.attr("NAV2_LETHAL_COST") = kLethalCost;        // an obstacle cell
  m.attr("NAV2_INSCRIBED_COST") = kInscribedCost;  // within the inscribed radius: untraversable
  m.def(
      "nav2_inflation",
      [](const py::handle& distance, double resolution, double inscribed_radius,
         double inflation_radius, double cost_scaling_factor) {
        const BorrowedField d = borrow_field(distance, "distance");
        CostArray cost;
        {
          py::gil_scoped_release release;
          cost = nav2_inflation(d.view(), resolution, inscribed_radius, inflation_radius,
                                cost_scaling_factor);
        }
        return to_numpy_owned(std::move(cost));
      },
      py::arg("distance"), py::arg("resolution"), py::arg("inscribed_radius"),
      py::arg("inflation_radius") = 0.55, py::arg("cost_scaling_factor") = 10.0,
      "The uint8 costs of Nav2's InflationLayer for a distance transform in cells (radii in "
      "metres, resolution in metres per cell): 254 on obstacles, 253 where distance * resolution "
      "<= inscribed_radius, int(252 exp(-cost_scaling_factor (d res - inscribed_radius))) out to "
      "inflation_radius, 0 beyond.");
}

}  // namespace hapf::py_bind
