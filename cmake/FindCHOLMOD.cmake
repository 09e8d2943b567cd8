# FindCHOLMOD: SuiteSparse's CHOLMOD (Debian: libsuitesparse-dev) and the libraries it needs,
# as the imported target CHOLMOD::CHOLMOD. Its headers live in include/suitesparse, which is
# where Eigen's CholmodSupport expects <cholmod.h> to be found.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
set(_cholmod_parts cholmod amd colamd camd ccolamd suitesparseconfig)
set(CHOLMOD_LIBRARIES "")
set(_cholmod_found_vars "")
foreach(_part ${_cholmod_parts})
  string(TOUPPER ${_part} _upper)
  find_library(CHOLMOD_${_upper}_LIBRARY ${_part})
  list(APPEND CHOLMOD_LIBRARIES ${CHOLMOD_${_upper}_LIBRARY})
  list(APPEND _cholmod_found_vars CHOLMOD_${_upper}_LIBRARY)
  mark_as_advanced(CHOLMOD_${_upper}_LIBRARY)
endforeach()
mark_as_advanced(CHOLMOD_INCLUDE_DIR)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CHOLMOD REQUIRED_VARS CHOLMOD_INCLUDE_DIR ${_cholmod_found_vars})

if(CHOLMOD_FOUND AND NOT TARGET CHOLMOD::CHOLMOD)
  add_library(CHOLMOD::CHOLMOD INTERFACE IMPORTED)
  set_target_properties(CHOLMOD::CHOLMOD PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
                                                    INTERFACE_LINK_LIBRARIES "${CHOLMOD_LIBRARIES}")
endif()
unset(_cholmod_parts)
unset(_cholmod_found_vars)
