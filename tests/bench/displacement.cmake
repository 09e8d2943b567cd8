# smoothers.displacement's solve against FreeFEM solving the same system on its own mesh of the same size.
target_sources(basinmesh_bench PRIVATE ${CMAKE_CURRENT_LIST_DIR}/displacement_bench.cpp)
target_link_libraries(basinmesh_bench PRIVATE basinmesh_displacement_core)
