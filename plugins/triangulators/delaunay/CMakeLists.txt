# The triangulation as a plain library (tests and the benchmark use it without the plugin).
# -ffp-contract=off: the exact predicates need every product and sum rounded on its own (an FMA
# would break Dekker's product and the filters' error bounds).
add_library(basinmesh_delaunay_core STATIC
  exact_predicates.cpp spatial_sort.cpp triangulation.cpp segment_insertion.cpp steiner_points.cpp planar_locator.cpp
  triangulate.cpp boundary_mesh.cpp horizon_triangulation.cpp)
target_include_directories(basinmesh_delaunay_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# GMP: the rational fallback of the predicates for inputs whose differences would underflow.
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
target_link_libraries(basinmesh_delaunay_core PUBLIC basinmesh::kernel PRIVATE ${GMPXX_LIBRARY} ${GMP_LIBRARY}
                                              basinmesh_warnings)
target_compile_options(basinmesh_delaunay_core PUBLIC -ffp-contract=off)
set_source_files_properties(triangulation.cpp spatial_sort.cpp PROPERTIES COMPILE_OPTIONS "-O3")

basinmesh_add_plugin(triangulators_delaunay SOURCES triangulator_stages.cpp LIBRARIES basinmesh_delaunay_core)
