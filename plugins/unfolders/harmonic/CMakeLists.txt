# unfolders.harmonic: lips sewn, mean-value flattening. The algorithm is a
# plain library so tests run it without loading the plugin.
add_library(basinmesh_unfold_core STATIC horizon_sewing.cpp mean_value_embedding.cpp projected_embedding.cpp
                                         harmonic_unfolding.cpp)
target_include_directories(basinmesh_unfold_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(basinmesh_unfold_core PUBLIC basinmesh::kernel PRIVATE Eigen3::Eigen basinmesh_warnings)

basinmesh_add_plugin(unfolders_harmonic SOURCES harmonic_stage.cpp LIBRARIES basinmesh_unfold_core)
