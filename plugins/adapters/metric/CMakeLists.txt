# adapters.metric: Hessian metrics and anisotropic remeshing on the constrained Delaunay triangulation.
add_library(basinmesh_adapt_core STATIC expression.cpp metric.cpp hessian_recovery.cpp metric_remesh.cpp p1_error.cpp
                                        adaptation.cpp horizon_adaptation.cpp)
target_include_directories(basinmesh_adapt_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(basinmesh_adapt_core PUBLIC basinmesh::kernel basinmesh_delaunay_core PRIVATE Eigen3::Eigen
                                           basinmesh_warnings)

basinmesh_add_plugin(adapters_metric SOURCES adapter_stages.cpp LIBRARIES basinmesh_adapt_core)
