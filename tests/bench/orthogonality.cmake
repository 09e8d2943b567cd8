# optimizers.orthogonality's objective on the jittered 1000 x 1000 horizon: one value (the Armijo
# trial) and one gradient by forward-mode automatic differentiation (the descent direction).
target_sources(basinmesh_bench PRIVATE ${CMAKE_CURRENT_LIST_DIR}/orthogonality_bench.cpp)
target_link_libraries(basinmesh_bench PRIVATE basinmesh_orthogonality_core)
