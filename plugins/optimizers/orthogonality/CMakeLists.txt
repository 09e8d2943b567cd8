add_library(basinmesh_orthogonality_core STATIC orthogonality_objective.cpp orthogonality_optimizer.cpp worst_quads.cpp)
target_include_directories(basinmesh_orthogonality_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(basinmesh_orthogonality_core PUBLIC basinmesh::kernel basinmesh_smooth_core
                                                   PRIVATE Threads::Threads basinmesh_warnings)

basinmesh_add_plugin(optimizers_orthogonality SOURCES orthogonality_stage.cpp LIBRARIES basinmesh_orthogonality_core)
