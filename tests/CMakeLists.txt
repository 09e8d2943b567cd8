# Tests: GoogleTest executables per component, Python checks with independent
# readers (VTK, meshio), and the command-line cases with their expected text.
find_package(GTest REQUIRED)
include(GoogleTest)

# Third-party data lives beside the checkout; tests skip cleanly without it.
get_filename_component(BASINMESH_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)
set(BASINMESH_TEST_ENV
  "BASINMESH_BIN=$<TARGET_FILE:basinmesh>"
  "BASINMESH_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "BASINMESH_SHARED_DIR=${BASINMESH_SHARED_DIR}"
  "BASINMESH_TEST_PLUGIN_DIR=${PROJECT_BINARY_DIR}/tests/plugins")

# basinmesh_add_gtest(NAME SOURCES ... [LIBRARIES ...])
function(basinmesh_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(test_${name} ${ARG_SOURCES})
  target_link_libraries(test_${name} PRIVATE basinmesh::kernel GTest::gtest GTest::gtest_main basinmesh_warnings
                                             ${ARG_LIBRARIES})
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(test_${name} PRIVATE BASINMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BASINMESH_SHARED_DIR="${BASINMESH_SHARED_DIR}" BASINMESH_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/plugins")
  gtest_discover_tests(test_${name} PROPERTIES ENVIRONMENT "${BASINMESH_TEST_ENV}" DISCOVERY_TIMEOUT 60)
endfunction()

# basinmesh_add_python_test(NAME SCRIPT [ARGS...]): a check by an independent reader (Debian's python3 with
# VTK, meshio); ARGS go to the script (unittest's -k selects tests).
function(basinmesh_add_python_test name script)
  add_test(NAME py_${name} COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/${script} ${ARGN})
  set_tests_properties(py_${name} PROPERTIES ENVIRONMENT "${BASINMESH_TEST_ENV}" SKIP_RETURN_CODE 77)
endfunction()

if(BASINMESH_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

add_subdirectory(plugins)
add_subdirectory(kernel)
add_subdirectory(sources)
add_subdirectory(formats)
add_subdirectory(mesher)
add_subdirectory(unfolders)
add_subdirectory(aligners)
add_subdirectory(assemblers)
add_subdirectory(fillers)
add_subdirectory(smoothers)
add_subdirectory(optimizers)
add_subdirectory(matchers)
add_subdirectory(triangulators)
add_subdirectory(adapters)
add_subdirectory(cli)
add_subdirectory(docs)
add_subdirectory(sdk)
add_subdirectory(analyzers)
add_subdirectory(workflows)
if(BASINMESH_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Formatting is part of the suite: every C++ file as .clang-format says.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  file(GLOB_RECURSE formatted_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/kernel/*.cpp ${PROJECT_SOURCE_DIR}/kernel/*.hpp
    ${PROJECT_SOURCE_DIR}/plugins/*.cpp ${PROJECT_SOURCE_DIR}/plugins/*.hpp
    ${PROJECT_SOURCE_DIR}/formats/*.cpp ${PROJECT_SOURCE_DIR}/formats/*.hpp
    ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.hpp
    ${PROJECT_SOURCE_DIR}/share/*.cpp)
  add_test(NAME clang_format COMMAND ${CLANG_FORMAT} --dry-run -Werror ${formatted_sources})
  set_tests_properties(clang_format PROPERTIES LABELS no_sanitizer)
endif()
