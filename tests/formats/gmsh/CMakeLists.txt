# Gmsh MSH: round trips and the bad-input corpus in GoogleTest; Gmsh itself
# (gmsh -check, a re-save as MSH 2.2) and meshio read what writers.msh writes
# in check_msh.py. mesh_samples is shared with the TetGen and VTK-reader tests.
add_library(basinmesh_mesh_samples STATIC mesh_samples.cpp)
target_include_directories(basinmesh_mesh_samples PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(basinmesh_mesh_samples PUBLIC basinmesh::kernel PRIVATE basinmesh_warnings)

basinmesh_add_gtest(msh SOURCES msh_test.cpp LIBRARIES basinmesh_gmsh_core basinmesh_mesh_samples)
add_dependencies(test_msh test_plugins basinmesh_plugin_gmsh)

basinmesh_add_sample_check(msh PROGRAM msh_write_sample SCRIPT formats/gmsh/check_msh.py
                           VARIABLE BASINMESH_MSH_SAMPLE LIBRARIES basinmesh_gmsh_core basinmesh_mesh_samples)
