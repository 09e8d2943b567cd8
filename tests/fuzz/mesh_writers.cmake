# Fuzz targets of the mesh-file text readers: Gmsh MSH 4.1, TetGen .node/.ele/.face and Triangle
# .node/.poly/.ele.
basinmesh_add_fuzzer(msh SOURCES ${CMAKE_CURRENT_LIST_DIR}/fuzz_msh.cpp LIBRARIES basinmesh_gmsh_core)
basinmesh_add_fuzzer(tetgen SOURCES ${CMAKE_CURRENT_LIST_DIR}/fuzz_tetgen.cpp LIBRARIES basinmesh_tetgen_core)
basinmesh_add_fuzzer(triangle SOURCES ${CMAKE_CURRENT_LIST_DIR}/fuzz_triangle.cpp LIBRARIES basinmesh_triangle_core)
