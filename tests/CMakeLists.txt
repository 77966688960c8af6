find_package(Catch2 2 REQUIRED CONFIG)
include(Catch)

add_library(isac_catch_main OBJECT catch_main.cpp)
# Catch2's runner is not under test and its single header is one of the
# costliest translation units to optimize (most of all under the sanitizers).
set_source_files_properties(catch_main.cpp PROPERTIES COMPILE_OPTIONS -O0)
target_link_libraries(isac_catch_main PUBLIC Catch2::Catch2)

# One test program per source folder: tests/<dir>/*.cpp -> build/tests/test_<name>.
# Files named *_slow.cpp go into test_<name>_slow, labelled "slow", which the
# sanitizer preset skips. Tests find data through ISAC_DATA_DIR and the CLI
# through ISAC_BINARY.
function(isac_test_program target label)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE isac_catch_main ${ISAC_TEST_LIBS})
  target_compile_definitions(${target} PRIVATE
    ISAC_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    ISAC_BINARY="$<TARGET_FILE:isac>"
    ISAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(${target} TEST_PREFIX "${target}: "
    PROPERTIES LABELS "${label}")
endfunction()

function(isac_test name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  set(fast ${srcs})
  set(slow ${srcs})
  list(FILTER fast EXCLUDE REGEX "_slow\\.cpp$")
  list(FILTER slow INCLUDE REGEX "_slow\\.cpp$")
  set(ISAC_TEST_LIBS ${ARGN})
  if(fast)
    isac_test_program(test_${name} ${name} ${fast})
  endif()
  if(slow)
    isac_test_program(test_${name}_slow slow ${slow})
  endif()
endfunction()

isac_test(model engine/model isac_model)
isac_test(scenario engine/scenario isac_scenario)
isac_test(trajectory engine/trajectory isac_trajectory isac_algorithms)
isac_test(beamforming engine/beamforming isac_beamforming isac_algorithms isac_sweep)
isac_test(algorithms engine/algorithms isac_algorithms)
isac_test(params engine/params isac_params isac_trajectory isac_toml)
isac_test(sweep engine/sweep isac_sweep)
isac_test(io engine/io isac_io isac_sweep)
isac_test(cli engine/cli isac_io)
# The CLI tests damage results files with the io tests' editing helpers.
target_sources(test_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/engine/io/results_damage.cpp)
isac_test(conic solvers/conic isac_conic)
isac_test(rl rl isac_rl)

# `isac eval` against the independent Python reading of docs/model.md
# (tests/reference/model_reference.py), with Debian's interpreter.
find_program(ISAC_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(ISAC_SYSTEM_PYTHON)
  add_test(NAME "eval: agrees with the independent Python reference"
           COMMAND ${ISAC_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/check_eval.py
                   $<TARGET_FILE:isac> --cases 60 --seed 20261213)
  set_tests_properties("eval: agrees with the independent Python reference" PROPERTIES LABELS eval)
  # The figure scripts on a small sweep of every algorithm.
  add_test(NAME "scripts: every figure script draws a small sweep"
           COMMAND ${ISAC_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_plots.py
                   $<TARGET_FILE:isac> proposed a2c bfwot twobf fixed)
  # The scripts draw with the isac package of this build tree.
  set_tests_properties("scripts: every figure script draws a small sweep" PROPERTIES LABELS scripts
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  # The isac Python package's pytest suite (tests/python), one ctest per
  # file so that its parts share the two cores with the other tests.
  if(TARGET isac_python)
    file(GLOB isac_pytest_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
    foreach(test_file ${isac_pytest_files})
      get_filename_component(test_name ${test_file} NAME_WE)
      add_test(NAME "python: ${test_name}"
               COMMAND ${ISAC_SYSTEM_PYTHON} -m pytest -q -p no:cacheprovider
                       --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest-${test_name} ${test_file}
               WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
      set_tests_properties("python: ${test_name}" PROPERTIES LABELS python
        ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ISAC_BINARY=$<TARGET_FILE:isac>")
    endforeach()
  endif()
  # A sharded sweep on a real (one-node, local) Slurm: its own label, run by
  # its own stage of .ci/run, skipped (exit 77) only where Slurm cannot start.
  add_test(NAME "slurm: a sharded sweep on a local Slurm cluster equals the one-machine run"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_slurm_sweep.sh $<TARGET_FILE:isac>)
  set_tests_properties("slurm: a sharded sweep on a local Slurm cluster equals the one-machine run"
                       PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE)
  add_test(NAME "slurm: local-cluster.sh stop ends the running tasks before the daemons"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_slurm_stop.sh $<TARGET_FILE:isac>)
  set_tests_properties("slurm: local-cluster.sh stop ends the running tasks before the daemons"
                       PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE)
endif()

# scripts/slurm/submit.sh against stand-ins for sbatch, squeue and scancel:
# its refusals, the environment and log names of the tasks and a
# resubmission's dependencies, without a cluster (fast, every preset).
add_test(NAME "scripts: slurm/submit.sh refusals, ISAC, logs and resubmission dependencies"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_submit.sh $<TARGET_FILE:isac>)
set_tests_properties("scripts: slurm/submit.sh refusals, ISAC, logs and resubmission dependencies"
                     PROPERTIES LABELS scripts TIMEOUT 120)

# The byte-flip sweep (bytes/byte_flip_sweep.cpp): the readers of `isac` on
# a small results file (200 KB) with one byte flipped, in a child per
# offset, about 0.1 s of CPU each. The suite flips every 997th offset (about
# 200); the "bytes" label, every 31st (about 6 500, some 5 minutes on 2
# cores), is a stage of its own in .ci/run (ctest --preset bytes), which the
# release and asan presets leave out. Every offset: `test_byte_flips` with
# no arguments (about 2.5 hours on 2 cores).
add_executable(test_byte_flips bytes/byte_flip_sweep.cpp bytes/raw_ranges.cpp
               ${PROJECT_SOURCE_DIR}/fuzz/results_base.cpp
               ${PROJECT_SOURCE_DIR}/fuzz/results_readers.cpp)
target_include_directories(test_byte_flips PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_byte_flips PRIVATE isac_io isac_sweep)
add_test(NAME "bytes: a byte flipped at every 997th offset" COMMAND test_byte_flips --sample 997)
set_tests_properties("bytes: a byte flipped at every 997th offset" PROPERTIES LABELS io TIMEOUT 600)
add_test(NAME "bytes: a byte flipped at every 31st offset" COMMAND test_byte_flips --sample 31)
set_tests_properties("bytes: a byte flipped at every 31st offset"
                     PROPERTIES LABELS bytes TIMEOUT 3000 RUN_SERIAL TRUE)
