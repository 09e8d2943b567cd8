# TetGen files: round trips, the bad-input corpus and the tetgen executable on
# our .poly/.smesh in GoogleTest; check_tetgen.py runs `tetgen -r` on our
# .node/.ele/.face and checks volumes with its own parser.
basinmesh_add_gtest(tetgen SOURCES tetgen_test.cpp LIBRARIES basinmesh_tetgen_core basinmesh_mesh_samples)
add_dependencies(test_tetgen test_plugins basinmesh_plugin_tetgen)

basinmesh_add_sample_check(tetgen PROGRAM tetgen_write_sample SCRIPT formats/tetgen/check_tetgen.py
                           VARIABLE BASINMESH_TETGEN_SAMPLE LIBRARIES basinmesh_tetgen_core basinmesh_mesh_samples)
