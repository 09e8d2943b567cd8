basinmesh_add_gtest(kernel SOURCES descriptor_test.cpp validation_test.cpp executor_test.cpp plugin_loader_test.cpp grid_topology_test.cpp
                                 workflow_edits_test.cpp atomic_file_test.cpp optim_test.cpp parallel_test.cpp
                    LIBRARIES Eigen3::Eigen)
add_dependencies(test_kernel test_plugins)
