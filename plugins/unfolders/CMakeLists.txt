add_subdirectory(harmonic)
