# triangulators.delaunay: the exact predicates against integer arithmetic, and every triangulation
# checked for orientation, empty circles, its segments, its area and its triangle count.
basinmesh_add_gtest(delaunay SOURCES boundary_mesh_test.cpp exact_predicates_test.cpp horizon_triangulation_test.cpp spatial_sort_test.cpp triangulation_test.cpp LIBRARIES basinmesh_delaunay_core gmpxx gmp)
basinmesh_add_python_test(triangulators triangulators/triangulators_test.py)
basinmesh_add_python_test(reek_horizon triangulators/reek_horizon_test.py)
# Release only: their code runs under the sanitizers in test_delaunay; on Reek's grid it takes 15 s there.
set_tests_properties(py_reek_horizon PROPERTIES LABELS no_sanitizer)
