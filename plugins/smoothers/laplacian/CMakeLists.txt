add_library(basinmesh_smooth_core STATIC laplacian_smoothing.cpp)
target_include_directories(basinmesh_smooth_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(basinmesh_smooth_core PUBLIC basinmesh::kernel basinmesh_map_core
                                            PRIVATE Eigen3::Eigen Threads::Threads basinmesh_warnings)

basinmesh_add_plugin(smoothers_laplacian SOURCES laplacian_stage.cpp LIBRARIES basinmesh_smooth_core)
