isac_library(isac_conic conic Eigen3::Eigen SuiteSparse::ldl OpenMP::OpenMP_CXX)
