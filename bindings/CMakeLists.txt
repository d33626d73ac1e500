find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.12 CONFIG REQUIRED)

pybind11_add_module(hapf_cpp
  src/module.cpp
  src/bind_plan_status.cpp
  src/bind_grid.cpp
  src/bind_distance_transform.cpp
  src/bind_fields.cpp
  src/bind_paper_maps.cpp
  src/bind_path_metrics.cpp
  src/bind_apf_planner.cpp
  src/bind_astar.cpp
  src/bind_hybrid.cpp
  src/bind_parallel.cpp
  src/bind_nav2_costs.cpp
  src/bind_reachability.cpp
  src/bind_navfn.cpp
  src/bind_path_smoothing.cpp
  src/bind_dynamic_map.cpp
  src/bind_replanner.cpp
  src/bind_robot_model.cpp
  src/bind_footprint.cpp
  src/bind_lidar.cpp
  src/bind_obstacle_layer.cpp
  src/bind_scene.cpp
  src/bind_obstacle_motion.cpp
  src/bind_configuration_space.cpp
  src/bind_local_control.cpp
  src/bind_local_planners.cpp
  src/bind_rasterise.cpp
  src/bind_people.cpp
)
target_include_directories(hapf_cpp PRIVATE src)
target_link_libraries(hapf_cpp PRIVATE hapf::core)
target_compile_definitions(hapf_cpp PRIVATE HAPF_VERSION="${PROJECT_VERSION}")

# Installed top-level, beside its type stub, so that `import hapf_cpp` works.
install(TARGETS hapf_cpp LIBRARY DESTINATION .)
install(FILES hapf_cpp.pyi DESTINATION .)
# The shipped simulator scenarios (and the map files beside them), inside the package,
# so that `hapf study --dynamic` and hapf.sim find them wherever hapf is installed.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/maps/scenarios/ DESTINATION hapf/scenarios)
# The map files (ROS map_server YAML + PGM, their MovingAI .scen and the trap suite), so
# that an installed hapf plans on them with no checkout (hapf.maps.catalogue.SHIPPED_MAPS).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/maps/ DESTINATION hapf/map_files
        FILES_MATCHING PATTERN "*.yaml" PATTERN "*.pgm" PATTERN "*.scen" PATTERN "*.md"
        PATTERN "scenarios" EXCLUDE)
