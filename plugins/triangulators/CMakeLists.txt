add_subdirectory(delaunay)
