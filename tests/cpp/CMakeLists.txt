find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(hapf_tests
  test_grid.cpp
  test_distance_transform.cpp
  test_fields.cpp
  test_paper_maps.cpp
  test_path_metrics.cpp
  test_deferred_metrics.cpp
  test_dynamic_map.cpp
  test_dynamic_fields.cpp
  test_replanner.cpp
  test_apf_descent.cpp
  test_apf_escape.cpp
  test_apf_planner.cpp
  test_astar.cpp
  test_open_list.cpp
  test_lpa_queue.cpp
  test_hybrid.cpp
  test_parallel.cpp
  test_memory.cpp
  test_field_pool.cpp
  test_plan_status.cpp
  test_budget.cpp
  test_grid_graph.cpp
  test_heuristics.cpp
  test_checked_potential.cpp
  test_params.cpp
  test_nav2_costs.cpp
  test_reachability.cpp
  test_navfn.cpp
  test_path_smoothing.cpp
  test_robot_model.cpp
  test_footprint.cpp
  test_lidar.cpp
  test_obstacle_layer.cpp
  test_scene.cpp
  test_rasterise.cpp
  test_local_costmap.cpp
  test_dwa.cpp
  test_mppi.cpp
  test_rpp.cpp
  test_people_tracker.cpp
  test_evasion.cpp
)
target_link_libraries(hapf_tests PRIVATE hapf::core GTest::gtest GTest::gtest_main)
gtest_discover_tests(hapf_tests DISCOVERY_TIMEOUT 60)
