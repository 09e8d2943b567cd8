# matchers.nearest's pieces on hand-made grids and paths: edge bins, the order faults are matched in.
basinmesh_add_gtest(matchers SOURCES edge_bins_test.cpp match_order_test.cpp LIBRARIES basinmesh_match_core)
# matchers.nearest's local refinement: grid lines inserted through one cell of every horizon.
basinmesh_add_gtest(grid_refinement SOURCES grid_refinement_test.cpp LIBRARIES basinmesh_unfold_core basinmesh_gocad_core
                    basinmesh_coons_core basinmesh_match_core)
