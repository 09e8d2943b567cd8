# TetGen files: readers.tetgen, writers.tetgen (.node/.ele/.face) and
# writers.tetgen_plc (.poly/.smesh). Plain files only: TetGen (AGPL) runs as a
# separate process, never linked. Shares basinmesh_mesh_text with formats/gmsh;
# formats/triangle reads and writes its 2D node and element lists with
# tetgen_lists and tetgen_files.
add_library(basinmesh_tetgen_core STATIC tetgen_files.cpp tetgen_lists.cpp tetgen_writer.cpp tetgen_plc.cpp
                                         tetgen_reader.cpp)
target_include_directories(basinmesh_tetgen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(basinmesh_tetgen_core PUBLIC basinmesh::kernel basinmesh_mesh_text basinmesh_format_common
                                            PRIVATE basinmesh_warnings)

basinmesh_add_plugin(tetgen SOURCES tetgen_stages.cpp LIBRARIES basinmesh_tetgen_core)
