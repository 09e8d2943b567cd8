# fillers.tetgen's pieces: cells that overlap, and the box sides' polygons cut into triangles.
basinmesh_add_gtest(fillers SOURCES cell_overlap_test.cpp planar_polygon_test.cpp LIBRARIES basinmesh_fill_core)
