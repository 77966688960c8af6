# LAPACK (Debian's liblapack, which SuiteSparse already depends on) supplies
# the partial eigen solver of the large PSD projections; a statically linked
# target (cmake/static_link.cmake) takes its archives and Fortran runtime.
# The solver runs no OpenMP of its own: it is serial, and the callers that run
# many solves in parallel (the sweep scheduler) bring their threads.
find_package(LAPACK REQUIRED)
set(isac_lapack "$<${isac_if_shared}:LAPACK::LAPACK>")
if(ISAC_STATIC_CLI)
  foreach(archive ${ISAC_LAPACK_ARCHIVE} ${ISAC_BLAS_ARCHIVE} ${ISAC_GFORTRAN_ARCHIVE}
                  ${ISAC_QUADMATH_ARCHIVE} m)
    list(APPEND isac_lapack "$<${isac_if_static}:${archive}>")
  endforeach()
endif()
isac_library(isac_conic conic Eigen3::Eigen SuiteSparse::ldl ${isac_lapack})
