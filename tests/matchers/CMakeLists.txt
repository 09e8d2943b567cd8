# matchers.nearest's pieces on hand-made grids.
basinmesh_add_gtest(matchers SOURCES edge_bins_test.cpp LIBRARIES basinmesh_match_core)
