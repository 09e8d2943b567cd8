# adapters.metric: the pieces (expressions, metrics, Hessian recovery, remeshing) and the shipped workflow
# against FreeFEM's numbers with an independent error measure.
basinmesh_add_gtest(adapt SOURCES adaptation_test.cpp LIBRARIES basinmesh_adapt_core)
basinmesh_add_python_test(adapt_analytic adapters/adapt_analytic_test.py)
basinmesh_add_python_test(horizon_adapt adapters/horizon_adapt_test.py)
# Release only: test_adapt runs its code under the sanitizers; on Reek's grid it takes 42 s there.
set_tests_properties(py_horizon_adapt PROPERTIES LABELS no_sanitizer)
