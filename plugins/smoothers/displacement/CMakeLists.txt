# smoothers.displacement: the elastic extension of a boundary displacement (seed 001 section 3.1).
find_package(CHOLMOD REQUIRED)  # cmake/FindCHOLMOD.cmake: the direct solver
add_library(basinmesh_displacement_core STATIC displacement_extension.cpp)
target_include_directories(basinmesh_displacement_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(basinmesh_displacement_core PUBLIC basinmesh::kernel PRIVATE Eigen3::Eigen CHOLMOD::CHOLMOD
                                                  basinmesh_warnings)

basinmesh_add_plugin(smoothers_displacement SOURCES displacement_stage.cpp LIBRARIES basinmesh_displacement_core)
