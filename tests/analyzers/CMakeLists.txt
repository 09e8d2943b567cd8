# analyzers.compare: the comparison core on hand-made reports, and the stage end to end in a workflow.
basinmesh_add_gtest(analyzers SOURCES variant_comparison_test.cpp LIBRARIES basinmesh_compare_core)
basinmesh_add_python_test(compare_workflow analyzers/compare_workflow_test.py)
