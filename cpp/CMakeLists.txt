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
  src/robot_model.cpp
  src/shapes.cpp
  src/footprint.cpp
  src/lidar.cpp
  src/obstacle_layer.cpp
  src/scene.cpp
  src/grid_ray.cpp
  src/obstacle_motion.cpp
  src/configuration_space.cpp
  src/motion_guard.cpp
  src/repulsion.cpp
  src/rasterise.cpp
  src/local_costmap.cpp
  src/local_plan.cpp
  src/dwa.cpp
  src/mppi.cpp
  src/rpp.cpp
  src/people_tracker.cpp
  src/evasion.cpp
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

# The x86-64 instruction set: x86-64-v3 (AVX2 and FMA, x86 processors since about 2015)
# when the machine that builds hapf runs it, else x86-64-v2 (SSE4.2, since about 2009).
# Why: a source build runs where it is built, and the wider vectors speed up the field
# assembly and the distance transform (benchmarks/results/ has the measurements). Plain
# x86-64 (SSE2) lacks even v2's packed integer min/max and blends.
# -DHAPF_ARCH=x86-64-v2 builds a module for other machines (a wheel to share does);
# HAPF_ARCH="" leaves the compiler's default.
# Why PUBLIC: Eigen aligns and lays out its fixed-size types by the instruction set, so
# every target that includes it beside hapf_core (tests, bindings, benchmarks) must be
# compiled with the same -march; the tests crashed when only hapf_core was.
# Why -ffp-contract=off: FMA would fuse a * b + c into one rounding where the code and
# numpy round twice, and results must not depend on the machine (the EDT equals scipy's,
# the fields numpy's, bit for bit).
include(CheckCXXCompilerFlag)
include(CheckCXXSourceRuns)
target_compile_options(hapf_core PUBLIC $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  if(NOT DEFINED HAPF_ARCH)
    # Every processor with AVX2, FMA and BMI1/2 also has v3's other parts (F16C, LZCNT,
    # MOVBE); older clang cannot ask __builtin_cpu_supports for those.
    check_cxx_source_runs([=[
      int main() {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
               __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") ? 0 : 1;
      }]=] HAPF_BUILD_HOST_HAS_V3)
    if(HAPF_BUILD_HOST_HAS_V3)
      set(_hapf_arch_default "x86-64-v3")
    else()
      set(_hapf_arch_default "x86-64-v2")
    endif()
  endif()
  set(HAPF_ARCH "${_hapf_arch_default}" CACHE STRING
      "-march for hapf and its consumers on x86-64 (empty: compiler default)")
  if(HAPF_ARCH)
    # One cached result per value, so that a changed HAPF_ARCH is checked afresh.
    string(MAKE_C_IDENTIFIER "HAPF_HAS_MARCH_${HAPF_ARCH}" _hapf_arch_check)
    check_cxx_compiler_flag("-march=${HAPF_ARCH}" ${_hapf_arch_check})
    if(${_hapf_arch_check})
      target_compile_options(hapf_core PUBLIC "-march=${HAPF_ARCH}")
    endif()
  endif()
  message(STATUS "hapf: -march=${HAPF_ARCH}")
endif()
