# Faults that meet: a horizon built by hand and modelA5's, where f3 ends on f1, sewn and flattened
# one-to-one, and f3's grid chains ending on f1's.
basinmesh_add_gtest(fault_junction SOURCES horizon_sewing_test.cpp fault_junction_test.cpp LIBRARIES basinmesh_unfold_core
                    basinmesh_gocad_core basinmesh_coons_core basinmesh_match_core basinmesh_map_core)
# unfolders.projection: the plan view of each horizon, its fault gaps closed.
basinmesh_add_gtest(projection_unfolding SOURCES projection_unfolding_test.cpp LIBRARIES basinmesh_unfold_core
                    basinmesh_gocad_core)
