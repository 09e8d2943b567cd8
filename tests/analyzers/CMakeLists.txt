# analyzers.compare: the comparison core on hand-made reports, and the stage end to end in a workflow;
# analyzers.quality: its mesh measures on boxes with closed-form answers.
basinmesh_add_gtest(analyzers SOURCES variant_comparison_test.cpp LIBRARIES basinmesh_compare_core)
basinmesh_add_gtest(mesh_quality SOURCES mesh_quality_test.cpp LIBRARIES basinmesh_quality_core)
basinmesh_add_python_test(compare_workflow analyzers/compare_workflow_test.py)
# Release only: four minutes under the sanitizers; the comparison itself runs there in its unit tests.
set_tests_properties(py_compare_workflow PROPERTIES LABELS no_sanitizer)
