# Forward-mode AD (kernel/include/basinmesh/optim/dual.hpp) against Eigen's AutoDiffScalar on one gradient.
target_sources(basinmesh_bench PRIVATE ${CMAKE_CURRENT_LIST_DIR}/gradient_bench.cpp)
target_link_libraries(basinmesh_bench PRIVATE Eigen3::Eigen)
