# aligners.relaxation on hand-made grids: border columns brought vertical, corners and fault nodes kept.
basinmesh_add_gtest(aligners SOURCES border_relaxation_test.cpp LIBRARIES basinmesh_align_core)
