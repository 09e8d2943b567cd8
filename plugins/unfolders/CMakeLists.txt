add_subdirectory(harmonic)
add_subdirectory(projection)
