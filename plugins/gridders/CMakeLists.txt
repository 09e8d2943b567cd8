add_subdirectory(coons)
