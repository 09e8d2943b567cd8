# Tests of the file-format adapters: one folder per adapter family, as in formats/.

# basinmesh_add_sample_check(NAME PROGRAM prog SCRIPT script VARIABLE var LIBRARIES ...): the program
# prog.cpp that writes sample files (kept out of the build tree's bin/: a test helper, not a tool), and
# the Python check py_NAME (tests/<script>), which finds the program in the environment variable var.
function(basinmesh_add_sample_check name)
  cmake_parse_arguments(ARG "" "PROGRAM;SCRIPT;VARIABLE" "LIBRARIES" ${ARGN})
  add_executable(${ARG_PROGRAM} ${ARG_PROGRAM}.cpp)
  target_link_libraries(${ARG_PROGRAM} PRIVATE ${ARG_LIBRARIES} basinmesh_warnings)
  set_target_properties(${ARG_PROGRAM} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  basinmesh_add_python_test(${name} ${ARG_SCRIPT})
  set_property(TEST py_${name} APPEND PROPERTY ENVIRONMENT "${ARG_VARIABLE}=$<TARGET_FILE:${ARG_PROGRAM}>")
endfunction()

file(GLOB families LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT families)
foreach(family ${families})
  if(IS_DIRECTORY ${family} AND EXISTS ${family}/CMakeLists.txt)
    add_subdirectory(${family})
  endif()
endforeach()

# The kernel's reader and writer stage bases, cell counts, join and enum choices.
basinmesh_add_gtest(file_stages SOURCES file_stages_test.cpp)
