# adapters.metric on seed 001's analytic function against FreeFEM's adaptmesh, same start, same passes,
# same error measure: the error-vertices curve of each (counters vertices and l2).
target_sources(basinmesh_bench PRIVATE ${CMAKE_CURRENT_LIST_DIR}/adapt_bench.cpp)
target_link_libraries(basinmesh_bench PRIVATE basinmesh_adapt_core)
