// hapf_cpp: the compiled core of hapf. Converts and forwards only.
#include "hapf/memory.hpp"

#include <pybind11/pybind11.h>

namespace py = pybind11;

namespace hapf::py_bind {
void bind_plan_status(py::module_& m);
void bind_grid(py::module_& m);
void bind_distance_transform(py::module_& m);
void bind_fields(py::module_& m);
void bind_paper_maps(py::module_& m);
void bind_path_metrics(py::module_& m);
void bind_apf_planner(py::module_& m);
void bind_astar(py::module_& m);
void bind_hybrid(py::module_& m);
void bind_parallel(py::module_& m);
void bind_nav2_costs(py::module_& m);
void bind_reachability(py::module_& m);
void bind_navfn(py::module_& m);
void bind_path_smoothing(py::module_& m);
void bind_dynamic_map(py::module_& m);
void bind_replanner(py::module_& m);
void bind_robot_model(py::module_& m);
void bind_footprint(py::module_& m);
void bind_lidar(py::module_& m);
void bind_obstacle_layer(py::module_& m);
void bind_scene(py::module_& m);
void bind_rasterise(py::module_& m);
void bind_local_control(py::module_& m);
void bind_local_planners(py::module_& m);
void bind_configuration_space(py::module_& m);
void bind_obstacle_motion(py::module_& m);
void bind_people(py::module_& m);
}  // namespace hapf::py_bind

PYBIND11_MODULE(hapf_cpp, m) {
  m.doc() =
      "Compiled core of hapf: grid maps, the exact Euclidean distance transform and the "
      "artificial potential fields, the APF planner and A* on potential costs. Cells are (row, col), arrays row-major, distances in cells.";
  m.attr("__version__") = HAPF_VERSION;
  // A refusal for lack of memory is MemoryError, with the sizes in its message.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const hapf::MemoryLimitExceeded& e) {
      PyErr_SetString(PyExc_MemoryError, e.what());
    }
  });
  hapf::py_bind::bind_plan_status(m);
  hapf::py_bind::bind_grid(m);
  hapf::py_bind::bind_distance_transform(m);
  hapf::py_bind::bind_fields(m);
  hapf::py_bind::bind_paper_maps(m);
  hapf::py_bind::bind_path_metrics(m);
  hapf::py_bind::bind_apf_planner(m);
  hapf::py_bind::bind_astar(m);
  hapf::py_bind::bind_hybrid(m);
  hapf::py_bind::bind_parallel(m);
  hapf::py_bind::bind_nav2_costs(m);
  hapf::py_bind::bind_reachability(m);
  hapf::py_bind::bind_navfn(m);
  hapf::py_bind::bind_path_smoothing(m);
  hapf::py_bind::bind_dynamic_map(m);
  hapf::py_bind::bind_replanner(m);
  hapf::py_bind::bind_robot_model(m);
  hapf::py_bind::bind_footprint(m);
  hapf::py_bind::bind_lidar(m);
  hapf::py_bind::bind_obstacle_layer(m);
  hapf::py_bind::bind_obstacle_motion(m);
  hapf::py_bind::bind_scene(m);
  hapf::py_bind::bind_rasterise(m);
  hapf::py_bind::bind_local_control(m);
  hapf::py_bind::bind_people(m);
  hapf::py_bind::bind_local_planners(m);
  hapf::py_bind::bind_configuration_space(m);
}
