# Debian's SuiteSparse 5.x ships no CMake packages: find the libraries by hand.
find_path(SUITESPARSE_INCLUDE_DIR ldl.h PATH_SUFFIXES suitesparse REQUIRED)

# suitesparse_target(NAME lib...): the imported target SuiteSparse::NAME
# linking the named libraries (in link order) and SuiteSparse_config: their
# static archives into a target marked ISAC_STATIC_LINK (cmake/static_link.cmake).
function(suitesparse_target name)
  set(paths)
  set(archives)
  foreach(lib ${ARGN} suitesparseconfig)
    string(TOUPPER ${lib} upper)
    find_library(SUITESPARSE_${upper}_LIBRARY ${lib} REQUIRED)
    list(APPEND paths ${SUITESPARSE_${upper}_LIBRARY})
    if(ISAC_STATIC_CLI)
      find_library(SUITESPARSE_${upper}_ARCHIVE lib${lib}.a REQUIRED)
      list(APPEND archives ${SUITESPARSE_${upper}_ARCHIVE})
    endif()
  endforeach()
  add_library(SuiteSparse::${name} INTERFACE IMPORTED)
  target_include_directories(SuiteSparse::${name} INTERFACE ${SUITESPARSE_INCLUDE_DIR})
  foreach(path ${paths})
    target_link_libraries(SuiteSparse::${name} INTERFACE "$<${isac_if_shared}:${path}>")
  endforeach()
  foreach(archive ${archives})
    target_link_libraries(SuiteSparse::${name} INTERFACE "$<${isac_if_static}:${archive}>")
  endforeach()
endfunction()

suitesparse_target(ldl ldl amd)
