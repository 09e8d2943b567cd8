# triangulators.delaunay against CGAL 5.5's Delaunay_triangulation_2 (range insertion, exact
# predicates), on the same uniform random points. CGAL is header-only here and used by this benchmark only.
find_package(CGAL REQUIRED)
target_sources(basinmesh_bench PRIVATE ${CMAKE_CURRENT_LIST_DIR}/delaunay_bench.cpp)
target_link_libraries(basinmesh_bench PRIVATE basinmesh_delaunay_core CGAL::CGAL)
# CGAL's headers, not ours, trip -Wold-style-cast and friends: its include path is marked SYSTEM.
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/delaunay_bench.cpp PROPERTIES COMPILE_OPTIONS "-O3")
