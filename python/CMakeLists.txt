# The isac Python package. build/python/isac/ receives the pure-Python files
# of isac/ and the extension module _core, so that PYTHONPATH=build/python
# imports the package straight from the build tree.
find_program(ISAC_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
# pybind11 builds against the interpreter that has numpy, pandas and h5py
# (Debian's), not whichever python3 comes first on PATH.
if(ISAC_SYSTEM_PYTHON AND NOT PYTHON_EXECUTABLE)
  set(PYTHON_EXECUTABLE ${ISAC_SYSTEM_PYTHON} CACHE FILEPATH "Python of the isac package")
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(WARNING "pybind11 not found: the isac Python package is not built "
                  "(scripts/install-deps.sh installs pybind11-dev)")
  return()
endif()

set(isac_python_dir ${PROJECT_BINARY_DIR}/python/isac)
file(GLOB isac_python_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO and no stripping, which would add minutes to the link of
# a module that is all static engine code.
pybind11_add_module(isac_python MODULE NO_EXTRAS ${isac_python_srcs})
target_link_libraries(isac_python PRIVATE isac_run isac_io isac_conic)
target_compile_definitions(isac_python PRIVATE ISAC_VERSION="${PROJECT_VERSION}")
set_target_properties(isac_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${isac_python_dir}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

file(GLOB isac_python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/isac/*.py)
set(isac_python_copies)
foreach(source ${isac_python_files})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${isac_python_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${isac_python_dir}/${name}
    DEPENDS ${source} VERBATIM)
  list(APPEND isac_python_copies ${isac_python_dir}/${name})
endforeach()
add_custom_target(isac_python_files ALL DEPENDS ${isac_python_copies})
add_dependencies(isac_python isac_python_files)
