# Debian's SuiteSparse 5.x ships no CMake packages: find the libraries by hand.
find_path(SUITESPARSE_INCLUDE_DIR ldl.h PATH_SUFFIXES suitesparse REQUIRED)

# suitesparse_target(NAME lib...): the imported target SuiteSparse::NAME
# linking the named libraries (in link order) and SuiteSparse_config.
function(suitesparse_target name)
  set(paths)
  foreach(lib ${ARGN} suitesparseconfig)
    string(TOUPPER ${lib} upper)
    find_library(SUITESPARSE_${upper}_LIBRARY ${lib} REQUIRED)
    list(APPEND paths ${SUITESPARSE_${upper}_LIBRARY})
  endforeach()
  add_library(SuiteSparse::${name} INTERFACE IMPORTED)
  target_include_directories(SuiteSparse::${name} INTERFACE ${SUITESPARSE_INCLUDE_DIR})
  target_link_libraries(SuiteSparse::${name} INTERFACE ${paths})
endfunction()

suitesparse_target(ldl ldl amd)
