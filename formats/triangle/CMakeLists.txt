# Triangle's planar files: readers.poly and writers.poly (.poly/.node/.ele).
# Plain files only: Triangle runs as a separate process, never linked (its
# licence is not a free one: Debian ships it in non-free). The node and element
# lists, and the `# basinmesh` names, are TetGen's in 2D: basinmesh_tetgen_core's.
add_library(basinmesh_triangle_core STATIC triangle_reader.cpp triangle_writer.cpp)
target_include_directories(basinmesh_triangle_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(basinmesh_triangle_core PUBLIC basinmesh::kernel basinmesh_tetgen_core basinmesh_mesh_text
                                              basinmesh_format_common PRIVATE basinmesh_warnings)

basinmesh_add_plugin(triangle SOURCES triangle_stages.cpp LIBRARIES basinmesh_triangle_core)
