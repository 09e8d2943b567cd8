add_subdirectory(nearest)
