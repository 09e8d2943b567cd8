add_subdirectory(laplacian)
