# The smoother's linear solvers: the structured multigrid against the sparse direct solution.
basinmesh_add_gtest(smoother_solvers SOURCES multigrid_test.cpp LIBRARIES basinmesh_smooth_core)
# smoothers.displacement's elastic extension against exact solutions.
basinmesh_add_gtest(displacement SOURCES displacement_test.cpp LIBRARIES basinmesh_displacement_core basinmesh_delaunay_core)
