# assemblers.columns' geometry: the apex of a column cell cut from one point (the deepest point of its
# kernel), what the bands' pyramids must not cross, the steps that rebuild a fault from its lips, close the bands and cut cells to meet the other side.
basinmesh_add_gtest(assemblers SOURCES cell_kernel_test.cpp fault_bands_test.cpp fault_conformity_test.cpp fault_surface_test.cpp triangle_obstacles_test.cpp LIBRARIES basinmesh_assembly_core)
