find_package(CHOLMOD REQUIRED)  # cmake/FindCHOLMOD.cmake: the direct solver

# The structured-grid multigrid, also the grid-follow solver of matchers.nearest.
add_library(basinmesh_multigrid STATIC grid_stencil.cpp structured_multigrid.cpp stencil_matrix.cpp)
target_include_directories(basinmesh_multigrid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(basinmesh_multigrid PUBLIC Eigen3::Eigen PRIVATE basinmesh_warnings)

add_library(basinmesh_smooth_core STATIC laplacian_smoothing.cpp horizon_plan.cpp horizon_system.cpp system_solvers.cpp)
target_include_directories(basinmesh_smooth_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(basinmesh_smooth_core PUBLIC basinmesh::kernel basinmesh_map_core basinmesh_multigrid
                                            PRIVATE Eigen3::Eigen CHOLMOD::CHOLMOD Threads::Threads basinmesh_warnings)

basinmesh_add_plugin(smoothers_laplacian SOURCES laplacian_stage.cpp LIBRARIES basinmesh_smooth_core)
# The solvers' inner loops at -O3 (the build is -O2): in interleaved runs of basinmesh_bench the
# multigrid's set-up took 54-62 ms against 80-96 ms, a sweep 7.3-8.3 ms against 9.0-10.6 ms, with
# the same bytes (no fast-math: nothing is reassociated).
set_source_files_properties(grid_stencil.cpp structured_multigrid.cpp PROPERTIES COMPILE_OPTIONS "-O3")
