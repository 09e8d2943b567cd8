# What every file-format adapter shares: the text scanner and its errors, and the
# number lines of TetGen's and Triangle's files.
add_library(basinmesh_format_common STATIC text_scanner.cpp data_lines.cpp)
target_include_directories(basinmesh_format_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(basinmesh_format_common PUBLIC basinmesh::kernel PRIVATE basinmesh_warnings)
