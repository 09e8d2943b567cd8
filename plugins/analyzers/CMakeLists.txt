add_subdirectory(quality)
add_subdirectory(compare)
