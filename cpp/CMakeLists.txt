add_library(hapf_core STATIC
  src/grid.cpp
  src/distance_transform.cpp
  src/fields.cpp
  src/paper_maps.cpp
  src/path_metrics.cpp
  src/deferred_metrics.cpp
  src/dynamic_map.cpp
  src/dynamic_fields.cpp
  src/replanner.cpp
  src/apf_descent.cpp
  src/apf_escape.cpp
  src/apf_planner.cpp
  src/astar.cpp
  src/hybrid.cpp
  src/heuristics.cpp
  src/checked_potential.cpp
  src/nav2_costs.cpp
  src/reachability.cpp
  src/navfn.cpp
  src/path_smoothing.cpp
  src/parallel.cpp
  src/memory.cpp
  src/field_pool.cpp
)
add_library(hapf::core ALIAS hapf_core)
target_include_directories(hapf_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(hapf_core PUBLIC cxx_std_17)
find_package(Threads REQUIRED)
target_link_libraries(hapf_core PUBLIC Eigen3::Eigen Threads::Threads)
# Linked into the Python extension module, so it must be position independent.
set_target_properties(hapf_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(hapf_core PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)

# x86-64-v2 (SSE4.2: every x86-64 processor since about 2009) gives the grid passes packed
# integer min/max and blends; plain x86-64 (SSE2) lacks them. HAPF_ARCH="" disables it.
include(CheckCXXCompilerFlag)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(HAPF_ARCH "x86-64-v2" CACHE STRING "-march for hapf_core on x86-64 (empty: compiler default)")
  if(HAPF_ARCH)
    check_cxx_compiler_flag("-march=${HAPF_ARCH}" HAPF_HAS_ARCH_FLAG)
    if(HAPF_HAS_ARCH_FLAG)
      target_compile_options(hapf_core PRIVATE "-march=${HAPF_ARCH}")
    endif()
  endif()
endif()
