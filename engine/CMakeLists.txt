# One library per folder; the link lines are the dependency graph of
# docs/architecture.md, and they only point downwards.
isac_library(isac_model model Eigen3::Eigen)
isac_library(isac_catalog catalog isac_model)
isac_library(isac_scenario scenario isac_model)
isac_library(isac_trajectory trajectory isac_model isac_rl)
isac_library(isac_beamforming beamforming isac_model isac_conic)
isac_library(isac_algorithms algorithms isac_catalog isac_scenario isac_trajectory isac_beamforming)
isac_library(isac_params params isac_catalog nlohmann_json::nlohmann_json)
isac_library(isac_sweep sweep isac_params isac_algorithms isac_toml ${isac_openmp})

# engine/io is two libraries. isac_io_base: what needs no HDF5 (the bounded
# inputs of eval and sdp, eval's JSON, output files, the results layout and
# the size a results file will take), which the statically linked `isac`
# links; isac_io: the results files themselves (HDF5), on top of it. A new
# file joins isac_io unless it is listed here.
set(io_base_names bounded_input eval_json output_file results_layout results_size row_chunks
                  results_statistics)
set(io_base_srcs)
foreach(name ${io_base_names})
  list(APPEND io_base_srcs ${CMAKE_CURRENT_SOURCE_DIR}/io/${name}.cpp)
endforeach()
file(GLOB io_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
list(REMOVE_ITEM io_srcs ${io_base_srcs})
add_library(isac_io_base STATIC ${io_base_srcs})
target_include_directories(isac_io_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(isac_io_base PUBLIC isac_params nlohmann_json::nlohmann_json)
add_library(isac_io STATIC ${io_srcs})
target_include_directories(isac_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(isac_io PUBLIC isac_io_base hdf5::hdf5)
# The body of `isac run`, shared by the command line and the Python module.
isac_library(isac_run run isac_sweep isac_io)
target_compile_definitions(isac_run PRIVATE ISAC_VERSION="${PROJECT_VERSION}")

# The command line is two programs. `isac` runs the commands that open no
# results file (eval, sdp, bf, validate) itself, statically linked so that it
# maps no shared library; for any other command line (run, summary, export,
# merge, rl, the full --help) it executes `isac-results` from its own
# directory, the whole command set linked as before, with HDF5
# (cli/results_program.hpp). isac_cli_core: what both programs share.
set(cli ${CMAKE_CURRENT_SOURCE_DIR}/cli)
set(cli_core_srcs ${cli}/cli_app.cpp ${cli}/stop_signals.cpp ${cli}/eval_command.cpp
                  ${cli}/sdp_command.cpp ${cli}/bf_command.cpp ${cli}/validate_command.cpp)
set(cli_main_srcs ${cli}/main.cpp ${cli}/results_program.cpp)
file(GLOB cli_results_srcs CONFIGURE_DEPENDS ${cli}/*.cpp)
list(REMOVE_ITEM cli_results_srcs ${cli_core_srcs} ${cli_main_srcs})
add_library(isac_cli_core STATIC ${cli_core_srcs})
target_link_libraries(isac_cli_core PUBLIC isac_io_base isac_sweep isac_params isac_conic
                                           CLI11::CLI11)
target_compile_definitions(isac_cli_core PUBLIC ISAC_VERSION="${PROJECT_VERSION}")

add_executable(isac_results ${cli_results_srcs})
target_link_libraries(isac_results PRIVATE isac_cli_core isac_run isac_io isac_sweep isac_rl)
set_target_properties(isac_results PROPERTIES OUTPUT_NAME isac-results
                                              RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(isac ${cli_main_srcs})
target_link_libraries(isac PRIVATE isac_cli_core)
set_target_properties(isac PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
if(ISAC_STATIC_CLI)
  set_target_properties(isac PROPERTIES ISAC_STATIC_LINK ON)
  target_link_options(isac PRIVATE ${ISAC_STATIC_LINK_OPTIONS})
endif()
# `isac` is nothing without the other program: building it builds both.
add_dependencies(isac isac_results)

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
