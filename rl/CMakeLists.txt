# Training arithmetic (rl/nn/kernels.cc) is GEMM-bound and is built for the
# host's vector units: AVX-512/AVX2 roughly triple Eigen's float GEMM over the
# x86-64 baseline the rest of the project uses. Eigen objects built for two
# instruction sets must not meet (their heap alignment differs, and the linker
# would merge their inline functions), so the kernels are a separate shared
# object with hidden visibility and a raw-pointer interface. The .cc suffix
# keeps them out of isac_rl's *.cpp glob.
option(ISAC_RL_NATIVE "Build the rl/ kernels with -march=native" ON)
add_library(isac_rl_kernels SHARED ${CMAKE_CURRENT_SOURCE_DIR}/nn/kernels.cc)
target_include_directories(isac_rl_kernels PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(isac_rl_kernels PRIVATE Eigen3::Eigen)
set_target_properties(isac_rl_kernels PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                 VISIBILITY_INLINES_HIDDEN ON)
# EIGEN_STACK_ALLOCATION_LIMIT: GEMM packing buffers of the 256-wide layers
# (up to 256 KB) go on the stack instead of the heap, so an update performs no
# heap allocation. EIGEN_DONT_PARALLELIZE: threads are spent across agents, and
# one agent's result must not depend on the thread count.
target_compile_definitions(isac_rl_kernels PRIVATE EIGEN_STACK_ALLOCATION_LIMIT=1048576
                                                   EIGEN_DONT_PARALLELIZE)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native ISAC_HAVE_MARCH_NATIVE)
if(ISAC_RL_NATIVE AND ISAC_HAVE_MARCH_NATIVE)
  # GCC 12 reports false -Wmaybe-uninitialized inside its own AVX-512
  # intrinsics headers when Eigen uses them.
  target_compile_options(isac_rl_kernels PRIVATE -march=native -Wno-maybe-uninitialized)
  if(ISAC_SANITIZE)
    # With -fsanitize, the same intrinsics headers also trip -Wuninitialized.
    target_compile_options(isac_rl_kernels PRIVATE -Wno-uninitialized)
  endif()
endif()

# A statically linked target (cmake/static_link.cmake: `isac`, which trains
# nothing) cannot take the kernels' shared object; it must not need it either.
isac_library(isac_rl . Eigen3::Eigen ${isac_openmp} "$<${isac_if_shared}:isac_rl_kernels>")
