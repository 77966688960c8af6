# Each bench_*.cpp is one benchmark program, built as build/bench_<name>;
# job_range.* reads the job file and realizations a program runs.
add_library(isac_bench_support STATIC job_range.cpp)
target_link_libraries(isac_bench_support PUBLIC isac_sweep)
target_include_directories(isac_bench_support PUBLIC ${PROJECT_SOURCE_DIR})
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE isac_bench_support isac_io isac_sweep isac_conic isac_rl)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()
