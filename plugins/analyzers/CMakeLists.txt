add_subdirectory(quality)
