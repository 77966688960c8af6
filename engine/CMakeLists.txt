# One library per folder; the link lines are the dependency graph of
# docs/architecture.md, and they only point downwards.
isac_library(isac_model model Eigen3::Eigen)
isac_library(isac_scenario scenario isac_model)
isac_library(isac_trajectory trajectory isac_model isac_rl)
isac_library(isac_beamforming beamforming isac_model isac_conic)
isac_library(isac_algorithms algorithms isac_model isac_scenario isac_trajectory isac_beamforming)
isac_library(isac_params params isac_algorithms nlohmann_json::nlohmann_json)
isac_library(isac_sweep sweep isac_params tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX)
isac_library(isac_io io isac_params hdf5::hdf5 nlohmann_json::nlohmann_json)

file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(isac ${cli_srcs})
target_link_libraries(isac PRIVATE isac_io isac_sweep isac_params isac_conic isac_rl CLI11::CLI11)
target_compile_definitions(isac PRIVATE ISAC_VERSION="${PROJECT_VERSION}")
set_target_properties(isac PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
