# python/: the `ludingcal` Python module (pybind11, docs/python.md), linked from the same library
# targets as the ludingcal executable: no second implementation. Built into
# build/python/ludingcal/ (PYTHONPATH=build/python), installed by `cmake --install`.
#
# LUDINGCAL_PYTHON: AUTO (default: ON when pybind11 and the Python headers are found, OFF in the
# sanitizer build, whose module a plain interpreter cannot load), ON (required) or OFF.
set(LUDINGCAL_PYTHON AUTO CACHE STRING "Build the Python module: AUTO, ON or OFF")
if(LUDINGCAL_PYTHON STREQUAL "OFF" OR (LUDINGCAL_PYTHON STREQUAL "AUTO" AND LUDINGCAL_SANITIZE))
  return()
endif()

# The Debian interpreter (tools/setup.sh installs python3-numpy / python3-pytest for it), unless
# -DPython_EXECUTABLE=... names another; a PATH shim (pyenv) would otherwise be found first.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT (Python_FOUND AND pybind11_FOUND))
  if(LUDINGCAL_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "LUDINGCAL_PYTHON=ON needs python3-dev and pybind11-dev (tools/setup.sh)")
  endif()
  message(STATUS "ludingcal Python module: skipped (no pybind11-dev / python3-dev)")
  return()
endif()

include(${CMAKE_CURRENT_SOURCE_DIR}/pic.cmake)
ludingcal_position_independent(${PROJECT_SOURCE_DIR}/src)

pybind11_add_module(_core MODULE
  src/arrays.cpp src/convert.cpp src/document.cpp src/interrupt.cpp src/keywords.cpp src/module.cpp)
target_link_libraries(_core PRIVATE luding_app luding_warnings)
set(LUDINGCAL_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/ludingcal)
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${LUDINGCAL_PYTHON_DIR})

# The pure-Python part of the package, copied next to the extension on every build.
set(package_files __init__.py)
foreach(f ${package_files})
  add_custom_command(TARGET _core POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/ludingcal/${f} ${LUDINGCAL_PYTHON_DIR}/${f})
endforeach()

# Where `cmake --install` puts the package, relative to the prefix: the directory Debian's
# python3 searches under /usr/local (override with -DLUDINGCAL_PYTHON_INSTALL_DIR=...).
set(LUDINGCAL_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Install directory of the ludingcal Python package, relative to CMAKE_INSTALL_PREFIX")
install(TARGETS _core LIBRARY DESTINATION ${LUDINGCAL_PYTHON_INSTALL_DIR}/ludingcal)
install(FILES ludingcal/__init__.py DESTINATION ${LUDINGCAL_PYTHON_INSTALL_DIR}/ludingcal)

# tests/python (pytest): the module against the executable, run by ctest (so by tools/test.sh).
if(BUILD_TESTING)
  add_test(NAME python_pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python_pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;LUDINGCAL_BIN=$<TARGET_FILE:ludingcal>;LUDINGCAL_SOURCE=${PROJECT_SOURCE_DIR}"
    TIMEOUT 600)
  # The example script, as a user runs it (matplotlib; writes its plot into the build tree).
  add_test(NAME python_example
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/fit_from_csv.py
                   --plot ${CMAKE_CURRENT_BINARY_DIR}/fit_e_of_v.png)
  set_tests_properties(python_example PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
                       PASS_REGULAR_EXPRESSION "fit converged" TIMEOUT 300)
endif()
