add_subdirectory(columns)
