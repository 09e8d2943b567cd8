# basinmesh_bench: one Google Benchmark executable for every hot path, with the
# peers a user would pick instead measured in the same run.
find_package(benchmark REQUIRED)
add_executable(basinmesh_bench kernel_bench.cpp)
target_link_libraries(basinmesh_bench PRIVATE basinmesh::kernel benchmark::benchmark_main basinmesh_warnings)
target_include_directories(basinmesh_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # temp_dir.hpp
target_compile_definitions(basinmesh_bench PRIVATE BASINMESH_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/plugins")
add_dependencies(basinmesh_bench test_plugins)

# Each component adds its benchmarks in a <component>.cmake beside this file
# (target_sources / target_link_libraries on basinmesh_bench).
file(GLOB bench_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT bench_lists)
foreach(list ${bench_lists})
  include(${list})
endforeach()
