# smoothers.laplacian's solvers on a jittered 1000 x 1000 horizon (cotangent and uniform weights,
# fault-like fixed polylines): structured multigrid against CHOLMOD and Eigen's simplicial LDLT,
# one Gauss-Seidel sweep of the stencil against one OpenMesh Jacobi smoothing iteration.
target_sources(basinmesh_bench PRIVATE ${CMAKE_CURRENT_LIST_DIR}/smoother_bench.cpp)
target_link_libraries(basinmesh_bench PRIVATE basinmesh_smooth_core OpenMeshCore OpenMeshTools)
target_include_directories(basinmesh_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/smoothers)
