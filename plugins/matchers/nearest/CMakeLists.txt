add_library(basinmesh_match_core STATIC matched_nodes.cpp match_order.cpp grid_refinement.cpp edge_bins.cpp)
target_include_directories(basinmesh_match_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(basinmesh_match_core PUBLIC basinmesh::kernel PRIVATE Eigen3::Eigen basinmesh_warnings)

basinmesh_add_plugin(matchers_nearest SOURCES nearest_stage.cpp LIBRARIES basinmesh_match_core)
