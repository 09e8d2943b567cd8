# optimizers.orthogonality's objective: its closed-form gradient against forward-mode AD and
# finite differences, what the descent does to a grid, and the lift of the worst quads.
basinmesh_add_gtest(orthogonality SOURCES orthogonality_objective_test.cpp worst_quads_test.cpp LIBRARIES basinmesh_orthogonality_core)
target_include_directories(test_orthogonality PRIVATE ${PROJECT_SOURCE_DIR}/tests/smoothers)
