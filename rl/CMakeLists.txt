isac_library(isac_rl . Eigen3::Eigen OpenMP::OpenMP_CXX)
