# The `isac` executable is linked with -static (engine/CMakeLists.txt): a
# process that maps no shared library starts in about the time of /bin/true,
# where the dynamic loader alone (libstdc++, LAPACK, libgfortran, libgomp)
# costs more than a small SDP takes to solve (docs/performance.md, "Start-up").
# Everything else links as before. A target marks itself with the property
# ISAC_STATIC_LINK, and the link lines of the libraries below it choose, for
# the target being linked, the static archives or the shared libraries through
#   ${isac_if_shared} / ${isac_if_static}   (generator-expression conditions)
# Sanitizer and fuzzing builds need the shared sanitizer runtimes: never static.
if(ISAC_SANITIZE OR ISAC_FUZZ)
  set(ISAC_STATIC_CLI OFF)
endif()

# isac_static_archive(VAR name...): the full path of lib<name>.a, first found.
function(isac_static_archive var)
  find_library(${var} NAMES ${ARGN} NAMES_PER_DIR
               HINTS ${CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES})
endfunction()

if(ISAC_STATIC_CLI)
  # LAPACK's Fortran runtime: found in the compiler's own directory.
  isac_static_archive(ISAC_GFORTRAN_ARCHIVE libgfortran.a)
  isac_static_archive(ISAC_QUADMATH_ARCHIVE libquadmath.a)
  isac_static_archive(ISAC_LAPACK_ARCHIVE liblapack.a)
  isac_static_archive(ISAC_BLAS_ARCHIVE libblas.a)
  foreach(archive GFORTRAN QUADMATH LAPACK BLAS)
    if(NOT ISAC_${archive}_ARCHIVE)
      message(WARNING "ISAC_STATIC_CLI: no static ${archive} library (Debian: gfortran, "
                      "liblapack-dev); isac is linked against shared libraries")
      set(ISAC_STATIC_CLI OFF)
    endif()
  endforeach()
endif()

# The link options of such a target. libstdc++ and libgfortran call POSIX
# thread functions through weak references (gthr-posix.h), which a static
# link leaves null unless something else pulls their definitions out of
# libc.a: libgfortran's exit handler then calls pthread_mutex_destroy at
# address 0. Each is asked for by name, so all are linked.
set(ISAC_STATIC_LINK_OPTIONS -static)
foreach(f pthread_once pthread_getspecific pthread_setspecific pthread_create pthread_join
          pthread_equal pthread_self pthread_detach pthread_cancel sched_yield
          pthread_mutex_lock pthread_mutex_trylock pthread_mutex_timedlock pthread_mutex_unlock
          pthread_mutex_init pthread_mutex_destroy pthread_cond_init pthread_cond_broadcast
          pthread_cond_signal pthread_cond_wait pthread_cond_timedwait pthread_cond_destroy
          pthread_key_create pthread_key_delete pthread_mutexattr_init pthread_mutexattr_settype
          pthread_mutexattr_destroy)
  list(APPEND ISAC_STATIC_LINK_OPTIONS "LINKER:-u,${f}")
endforeach()

set(isac_if_static "$<BOOL:$<TARGET_PROPERTY:ISAC_STATIC_LINK>>")
set(isac_if_shared "$<NOT:${isac_if_static}>")
# OpenMP for a library that uses it: FindOpenMP's target names the shared
# libgomp; a static link takes the driver's -fopenmp, which links libgomp.a
# (and only its members the code references).
set(isac_openmp "$<${isac_if_shared}:OpenMP::OpenMP_CXX>" "$<${isac_if_static}:-fopenmp>")
