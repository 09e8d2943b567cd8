# fillers.tetgen: the cavities an assembler leaves (the fault bands) filled by TetGen, run as a
# separate process. The algorithm is a plain library so tests and benchmarks run it directly.
add_library(basinmesh_fill_core STATIC cavity_fill.cpp cell_overlap.cpp planar_polygon.cpp tetgen_fill.cpp)
target_include_directories(basinmesh_fill_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(basinmesh_fill_core PUBLIC basinmesh::kernel PRIVATE basinmesh_tetgen_core basinmesh_warnings)

basinmesh_add_plugin(fillers_tetgen SOURCES tetgen_stage.cpp LIBRARIES basinmesh_fill_core)
