# SPDX-License-Identifier: MIT
# The Python bindings (PATHCTL_BUILD_PYTHON): the extension module
# pathctl._pathctl built with pybind11 (Debian pybind11-dev) against the
# interpreter PATHCTL_PYTHON (default /usr/bin/python3, Debian's, which has
# python3-numpy), and the package python/pathctl copied beside it in
# <build>/python, importable with PYTHONPATH=<build>/python. Installed into
# the interpreter's site-packages layout under CMAKE_INSTALL_PREFIX.

set(_gen ${CMAKE_CURRENT_BINARY_DIR}/gen/fields.hpp)
file(GLOB _pathctl_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/pathctl/*/*.hpp)
add_custom_command(OUTPUT ${_gen}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/gen
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gen_fields.py ${PROJECT_SOURCE_DIR}/include ${_gen}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen_fields.py ${_pathctl_headers}
  COMMENT "pathctl: field lists of the Python bindings from the headers" VERBATIM)

pybind11_add_module(pathctl_python MODULE NO_EXTRAS  # no LTO: its serial link step doubles the build time
  src/module.cpp src/core_path.cpp src/models.cpp src/controllers_skid.cpp src/controllers_other.cpp
  src/compositions.cpp src/sim.cpp src/estimate_tune.cpp ${_gen})
set_target_properties(pathctl_python PROPERTIES OUTPUT_NAME _pathctl
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/pathctl)
target_include_directories(pathctl_python PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/gen ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The library (with the tuner when NLopt was found) and the project's
# warnings (-Werror) for the module and the C++ reference of its tests.
function(pathctl_python_link target)
  if(TARGET pathctl_warnings)
    target_link_libraries(${target} PRIVATE pathctl_warnings)
  endif()
  if(PATHCTL_HAVE_TUNE)
    target_link_libraries(${target} PRIVATE pathctl::tune)
    target_compile_definitions(${target} PRIVATE PATHCTL_HAVE_TUNE=1)
  else()
    target_link_libraries(${target} PRIVATE pathctl::pathctl)
  endif()
endfunction()
pathctl_python_link(pathctl_python)
# The test command builds the module at -O1 (PATHCTL_PYTHON_OPTIMIZE=-O1 in
# tests/run_all.sh: half the compile time of -O3, the same results bit for
# bit, which the round-trip tests check against the -O3 C++ reference); by
# default it gets the build type's flags (Release: -O3), which the timing
# in docs/python.md uses.
set(PATHCTL_PYTHON_OPTIMIZE "" CACHE STRING "Optimisation flag of the Python module (empty: the build type's)")
if(PATHCTL_PYTHON_OPTIMIZE)
  target_compile_options(pathctl_python PRIVATE ${PATHCTL_PYTHON_OPTIMIZE})
endif()

file(GLOB _py_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pathctl/*.py)
foreach(_f ${_py_sources})
  get_filename_component(_n ${_f} NAME)
  configure_file(${_f} ${CMAKE_CURRENT_BINARY_DIR}/pathctl/${_n} COPYONLY)
endforeach()

if(PATHCTL_INSTALL)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c
    "import sys, sysconfig; p = sysconfig.get_path('platlib'); pre = [x for x in ('/usr/local/', sys.prefix + '/') if p.startswith(x)]; print(p[len(pre[0]):] if pre else 'lib/python3/dist-packages')"
    OUTPUT_VARIABLE _site OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(PATHCTL_PYTHON_INSTALL_DIR "${_site}" CACHE STRING
    "Install directory of the Python package, relative to CMAKE_INSTALL_PREFIX")
  install(TARGETS pathctl_python LIBRARY DESTINATION ${PATHCTL_PYTHON_INSTALL_DIR}/pathctl)
  install(FILES ${_py_sources} DESTINATION ${PATHCTL_PYTHON_INSTALL_DIR}/pathctl)
endif()

# Tests (README's test command): pytest over python/tests with the module
# from this build, the C++ reference run beside it for the round trips, and
# the examples run headless (matplotlib's Agg backend).
if(PATHCTL_BUILD_TESTS)
  add_executable(pathctl_py_reference tests/cpp_reference.cpp)
  pathctl_python_link(pathctl_py_reference)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy, matplotlib"
    RESULT_VARIABLE _pytest_missing OUTPUT_QUIET ERROR_QUIET)
  if(_pytest_missing)
    message(WARNING "pathctl: the Python tests are skipped: ${Python3_EXECUTABLE} lacks pytest, numpy or "
                    "matplotlib (Debian packages python3-pytest python3-numpy python3-matplotlib)")
  else()
    add_test(NAME python_bindings
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python_bindings PROPERTIES COST 60
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PATHCTL_CPP_REFERENCE=$<TARGET_FILE:pathctl_py_reference>;PATHCTL_PYTHON_EXAMPLES=${PROJECT_SOURCE_DIR}/examples/python;PATHCTL_INCLUDE_DIR=${PROJECT_SOURCE_DIR}/include;MPLBACKEND=Agg")
  endif()
endif()
