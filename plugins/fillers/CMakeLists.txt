add_subdirectory(tetgen)
