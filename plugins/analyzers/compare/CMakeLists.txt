# analyzers.compare: the comparison is a plain library, so tests drive it without loading the plugin.
add_library(basinmesh_compare_core STATIC variant_comparison.cpp comparison_html.cpp comparison_json.cpp)
target_include_directories(basinmesh_compare_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(basinmesh_compare_core PUBLIC basinmesh::kernel PRIVATE basinmesh_warnings)

basinmesh_add_plugin(analyzers_compare SOURCES compare_stage.cpp LIBRARIES basinmesh_compare_core)
