# The kernel library: data types, descriptors, registry, plugin loader,
# workflow parsing, validation and execution. Plugins link to it.
add_library(basinmesh_kernel SHARED
  src/atomic_file.cpp
  src/cell_geometry.cpp
  src/data.cpp
  src/diagnostic.cpp
  src/executor.cpp
  src/file_stages.cpp
  src/grid_quality.cpp
  src/grid_stack.cpp
  src/json_writer.cpp
  src/parameter.cpp
  src/plugin_loader.cpp
  src/quality_report.cpp
  src/session.cpp
  src/stage.cpp
  src/stage_descriptor.cpp
  src/suggest.cpp
  src/validator.cpp
  src/workflow.cpp
  src/workflow_edits.cpp
)
add_library(basinmesh::kernel ALIAS basinmesh_kernel)
set_target_properties(basinmesh_kernel PROPERTIES OUTPUT_NAME basinmesh EXPORT_NAME kernel
                                                  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(basinmesh_kernel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(basinmesh_kernel
  PUBLIC BOOST_DLL_USE_STD_FS _USE_MATH_DEFINES
  PRIVATE BASINMESH_PLUGIN_SUBDIR="${BASINMESH_PLUGIN_SUBDIR}")
target_compile_features(basinmesh_kernel PUBLIC cxx_std_20)
target_link_libraries(basinmesh_kernel
  PUBLIC OpenMeshCore Boost::headers Threads::Threads ${CMAKE_DL_LIBS}
  PRIVATE yaml-cpp basinmesh_warnings)

add_executable(basinmesh app/main.cpp app/options.cpp app/console_progress.cpp app/info_commands.cpp
                         app/run_commands.cpp)
target_link_libraries(basinmesh PRIVATE basinmesh_kernel Boost::program_options basinmesh_warnings)
target_compile_definitions(basinmesh PRIVATE BASINMESH_SOURCE_WORKFLOWS_DIR="${PROJECT_SOURCE_DIR}/workflows")

install(TARGETS basinmesh_kernel EXPORT basinmeshTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS basinmesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
