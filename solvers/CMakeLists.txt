# LAPACK (Debian's liblapack, which SuiteSparse already depends on) supplies
# the partial eigen solver of the large PSD projections.
find_package(LAPACK REQUIRED)
isac_library(isac_conic conic Eigen3::Eigen SuiteSparse::ldl OpenMP::OpenMP_CXX LAPACK::LAPACK)
