# The smoother's linear solvers: the structured multigrid against the sparse direct solution.
basinmesh_add_gtest(smoother_solvers SOURCES multigrid_test.cpp LIBRARIES basinmesh_smooth_core)
