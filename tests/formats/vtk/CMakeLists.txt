# VTK writers: a GoogleTest suite against VTK's C++ XML readers (and the stages
# run through the kernel), and a Python check in which VTK's Python bindings and
# meshio read a VTU written by vtk_write_sample.
add_library(basinmesh_vtk_sample STATIC vtk_sample.cpp)
target_link_libraries(basinmesh_vtk_sample PUBLIC basinmesh::kernel basinmesh_mesh_samples PRIVATE basinmesh_warnings)

basinmesh_add_gtest(vtk_writers SOURCES vtk_writers_test.cpp LIBRARIES basinmesh_vtk_core basinmesh_vtk_sample)
add_dependencies(test_vtk_writers test_plugins basinmesh_plugin_vtk)

basinmesh_add_sample_check(vtk_writers PROGRAM vtk_write_sample SCRIPT formats/vtk/check_vtu.py
                           VARIABLE BASINMESH_VTK_SAMPLE LIBRARIES basinmesh_vtk_core basinmesh_vtk_sample)
