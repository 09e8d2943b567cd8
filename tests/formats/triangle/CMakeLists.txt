# Triangle files: hand-written files read value by value, round trips, the
# bad-input corpus (tests/corpus/triangle), the triangle executable on our .poly
# when it is installed, and the stages, in GoogleTest.
basinmesh_add_gtest(triangle SOURCES triangle_test.cpp LIBRARIES basinmesh_triangle_core basinmesh_mesh_samples)
add_dependencies(test_triangle basinmesh_plugin_triangle)
