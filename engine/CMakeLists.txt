# One library per folder; the link lines are the dependency graph of
# docs/architecture.md, and they only point downwards.
isac_library(isac_model model Eigen3::Eigen)
isac_library(isac_catalog catalog isac_model)
isac_library(isac_scenario scenario isac_model)
isac_library(isac_trajectory trajectory isac_model isac_rl)
isac_library(isac_beamforming beamforming isac_model isac_conic)
isac_library(isac_algorithms algorithms isac_catalog isac_scenario isac_trajectory isac_beamforming)
isac_library(isac_params params isac_catalog nlohmann_json::nlohmann_json)
isac_library(isac_sweep sweep isac_params isac_algorithms tomlplusplus::tomlplusplus
             OpenMP::OpenMP_CXX)
isac_library(isac_io io isac_params hdf5::hdf5 nlohmann_json::nlohmann_json)
isac_library(isac_run run isac_sweep isac_io)
target_compile_definitions(isac_run PRIVATE ISAC_VERSION="${PROJECT_VERSION}")

file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(isac ${cli_srcs})
target_link_libraries(isac PRIVATE isac_run isac_io isac_sweep isac_params isac_conic isac_rl
                      CLI11::CLI11)
target_compile_definitions(isac PRIVATE ISAC_VERSION="${PROJECT_VERSION}")
set_target_properties(isac PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The identity of this build (git describe and dirty flag at build time,
# compiler, flags), recorded in every results file: regenerated at every
# build, rewritten only when it changes.
string(TOUPPER "${CMAKE_BUILD_TYPE}" isac_build_type)
get_directory_property(isac_compile_options COMPILE_OPTIONS)
string(REPLACE ";" " " isac_compile_options "${isac_compile_options}")
set(isac_build_flags
    "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${isac_build_type}} ${isac_compile_options} ${OpenMP_CXX_FLAGS}")
set(isac_build_identity_cpp ${PROJECT_BINARY_DIR}/generated/this_build.cpp)
add_custom_target(isac_build_identity
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${isac_build_identity_cpp}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          "-DFLAGS=${isac_build_flags}" -P ${PROJECT_SOURCE_DIR}/cmake/build_identity.cmake
  BYPRODUCTS ${isac_build_identity_cpp}
  COMMENT "isac build identity"
  VERBATIM)
target_sources(isac_io PRIVATE ${isac_build_identity_cpp})
add_dependencies(isac_io isac_build_identity)
