# libFuzzer targets (preset "fuzz", clang): each reads one kind of untrusted
# input and must either accept it or report bad input (fuzz_support.hpp).
# scripts/fuzz.sh runs them on the seed corpora in corpus/<target>/ and the
# crash regressions in crashes/<target>/.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ISAC_FUZZ needs clang (libFuzzer): use the \"fuzz\" preset")
endif()

function(isac_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

isac_fuzz_target(fuzz_job_file LIBS isac_sweep)
isac_fuzz_target(fuzz_eval_json LIBS isac_io)
isac_fuzz_target(fuzz_sdpa LIBS isac_conic)
isac_fuzz_target(fuzz_results_file
  SOURCES ${PROJECT_SOURCE_DIR}/tests/engine/io/results_damage.cpp
  LIBS isac_io isac_sweep)
isac_fuzz_target(fuzz_results_bytes SOURCES results_base.cpp results_readers.cpp
  LIBS isac_io isac_sweep)
isac_fuzz_target(fuzz_merge SOURCES results_base.cpp LIBS isac_io isac_sweep)
