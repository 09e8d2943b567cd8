# Tests of the file-format adapters: one folder per adapter family, as in formats/.
file(GLOB families LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT families)
foreach(family ${families})
  if(IS_DIRECTORY ${family} AND EXISTS ${family}/CMakeLists.txt)
    add_subdirectory(${family})
  endif()
endforeach()

# The kernel's reader and writer stage bases, cell counts, join and enum choices.
basinmesh_add_gtest(file_stages SOURCES file_stages_test.cpp)
