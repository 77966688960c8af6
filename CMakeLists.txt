cmake_minimum_required(VERSION 3.22)
project(isac VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ISAC_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(ISAC_BUILD_TESTS "Build the Catch2 test suite" ON)
option(ISAC_BUILD_BENCH "Build the benchmark programs" ON)
option(ISAC_FUZZ "Build the libFuzzer targets of fuzz/ (clang)" OFF)
# The Python package links the engine's static libraries into a shared
# module; a sanitized or fuzzing build could not be loaded by a plain python.
include(CMakeDependentOption)
cmake_dependent_option(ISAC_BUILD_PYTHON "Build the isac Python package (pybind11)" ON
                       "NOT ISAC_SANITIZE;NOT ISAC_FUZZ" OFF)
option(ISAC_STATIC_CLI "Link the isac executable statically (no shared library to load at start)"
       ON)

add_compile_options(-Wall -Wextra)
if(ISAC_SANITIZE)
  # UBSan only prints by default, and ctest hides a passing test's output:
  # make undefined behaviour abort so that it fails the test.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(ISAC_FUZZ)
  # Everything instrumented for coverage and the sanitizers; only the fuzz
  # targets link libFuzzer's main (fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/fuzz/ubsan_ignorelist.txt
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(OpenMP REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED CONFIG)
find_package(tomlplusplus REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
# toml++ as headers only: Debian's compiled libtomlplusplus.so is a C++ shared
# library, which the statically linked `isac` (validate) cannot use.
add_library(isac_toml INTERFACE)
target_include_directories(isac_toml SYSTEM INTERFACE
  $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(isac_toml INTERFACE TOML_HEADER_ONLY=1)
target_compile_features(isac_toml INTERFACE cxx_std_17)
include(cmake/static_link.cmake)
include(cmake/SuiteSparse.cmake)
if(ISAC_BUILD_PYTHON)
  # The static libraries end up inside the extension module too. Without
  # -fno-semantic-interposition, -fPIC would stop GCC inlining and cloning
  # the libraries' own exported functions, slowing the executable.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-fno-semantic-interposition)
  endif()
endif()

# Every library below takes its sources by glob so that adding a file needs no
# CMake edit; CONFIGURE_DEPENDS re-globs at build time.
function(isac_library name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(srcs)
    add_library(${name} STATIC ${srcs})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${ARGN})
  else()  # a folder whose sources are not written yet: headers only
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

add_subdirectory(solvers)
add_subdirectory(rl)
add_subdirectory(engine)
if(ISAC_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(ISAC_BUILD_BENCH)
  add_subdirectory(experiments/bench)
endif()
if(ISAC_FUZZ)
  add_subdirectory(fuzz)
endif()
if(ISAC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
