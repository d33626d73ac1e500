add_library(hapf_core STATIC
  src/grid.cpp
  src/distance_transform.cpp
  src/fields.cpp
  src/paper_maps.cpp
  src/path_metrics.cpp
  src/apf_planner.cpp
  src/astar.cpp
  src/hybrid.cpp
)
add_library(hapf::core ALIAS hapf_core)
target_include_directories(hapf_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(hapf_core PUBLIC cxx_std_17)
target_link_libraries(hapf_core PUBLIC Eigen3::Eigen)
# Linked into the Python extension module, so it must be position independent.
set_target_properties(hapf_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(hapf_core PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)
