add_subdirectory(metric)
