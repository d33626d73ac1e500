find_package(benchmark REQUIRED)
add_executable(hapf_bench hapf_bench.cpp)
target_link_libraries(hapf_bench PRIVATE hapf::core benchmark::benchmark)
target_compile_definitions(hapf_bench PRIVATE HAPF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
