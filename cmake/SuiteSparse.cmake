# Debian's SuiteSparse 5.x ships no CMake package for LDL/AMD: find them by hand.
find_path(SUITESPARSE_INCLUDE_DIR ldl.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(SUITESPARSE_LDL_LIBRARY ldl REQUIRED)
find_library(SUITESPARSE_AMD_LIBRARY amd REQUIRED)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(SuiteSparse::ldl INTERFACE IMPORTED)
target_include_directories(SuiteSparse::ldl INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(SuiteSparse::ldl INTERFACE ${SUITESPARSE_LDL_LIBRARY}
  ${SUITESPARSE_AMD_LIBRARY} ${SUITESPARSE_CONFIG_LIBRARY})

# KLU (sparse LU) factors the refinement's unsymmetric Newton systems.
find_library(SUITESPARSE_KLU_LIBRARY klu REQUIRED)
find_library(SUITESPARSE_BTF_LIBRARY btf REQUIRED)
find_library(SUITESPARSE_COLAMD_LIBRARY colamd REQUIRED)
add_library(SuiteSparse::klu INTERFACE IMPORTED)
target_include_directories(SuiteSparse::klu INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(SuiteSparse::klu INTERFACE ${SUITESPARSE_KLU_LIBRARY}
  ${SUITESPARSE_BTF_LIBRARY} ${SUITESPARSE_COLAMD_LIBRARY} ${SUITESPARSE_AMD_LIBRARY}
  ${SUITESPARSE_CONFIG_LIBRARY})
