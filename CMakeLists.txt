cmake_minimum_required(VERSION 3.25)
project(hapf VERSION 0.1.0 DESCRIPTION "Hybrid A* / artificial potential field path planning" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# A wheel build (scikit-build-core sets SKBUILD) wants the module only; a developer
# build wants the C++ tests.
if(DEFINED SKBUILD)
  set(_hapf_default_python ON)
  set(_hapf_default_tests OFF)
else()
  set(_hapf_default_python OFF)
  set(_hapf_default_tests ${PROJECT_IS_TOP_LEVEL})
endif()
option(HAPF_BUILD_PYTHON "Build the hapf_cpp Python module" ${_hapf_default_python})
option(HAPF_BUILD_TESTS "Build the GoogleTest suite" ${_hapf_default_tests})
option(HAPF_BUILD_BENCH "Build hapf_bench (Google Benchmark)" ${_hapf_default_tests})
option(HAPF_BUILD_FUZZ "Build the libFuzzer targets (clang)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(cpp)

if(HAPF_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()

if(HAPF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()

if(HAPF_BUILD_BENCH)
  add_subdirectory(benchmarks/cpp)
endif()

if(HAPF_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
