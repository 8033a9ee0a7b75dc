# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.16)

# The version lives in include/pathctl/version.hpp and only there (so that a
# copy of include/ is complete); the project version and the package version
# file are read from it.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/pathctl/version.hpp" _pathctl_version_line
  REGEX "^#define PATHCTL_VERSION_STRING \"[0-9]+\\.[0-9]+\\.[0-9]+\"")
string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" _pathctl_version "${_pathctl_version_line}")
if(NOT _pathctl_version MATCHES "^[0-9]+\\.[0-9]+\\.[0-9]+$")
  message(FATAL_ERROR "pathctl: no PATHCTL_VERSION_STRING in include/pathctl/version.hpp")
endif()
project(pathctl
  VERSION ${_pathctl_version}
  DESCRIPTION "Header-only path-following control for wheeled mobile robots"
  LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(PATHCTL_TOP_LEVEL ON)
else()
  set(PATHCTL_TOP_LEVEL OFF)
endif()

option(PATHCTL_BUILD_TESTS "Build the pathctl tests" ${PATHCTL_TOP_LEVEL})
option(PATHCTL_BUILD_BENCHMARKS "Build the pathctl benchmarks" ${PATHCTL_TOP_LEVEL})
option(PATHCTL_BUILD_EXAMPLES "Build the pathctl examples" ${PATHCTL_TOP_LEVEL})
option(PATHCTL_INSTALL "Install pathctl (headers, CMake package); off when added with add_subdirectory"
  ${PATHCTL_TOP_LEVEL})
option(PATHCTL_BUILD_PYTHON "Build the Python bindings (pybind11; python/)" ${PATHCTL_TOP_LEVEL})
option(PATHCTL_WERROR "Treat warnings as errors in pathctl's own targets" ${PATHCTL_TOP_LEVEL})
set(PATHCTL_SANITIZE "" CACHE STRING "Sanitizers for tests and examples, e.g. address,undefined")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(pathctl INTERFACE)
add_library(pathctl::pathctl ALIAS pathctl)
target_compile_features(pathctl INTERFACE cxx_std_17)
target_include_directories(pathctl INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pathctl INTERFACE Eigen3::Eigen)

# The tuner (include/pathctl/tune/, issue 17): a component of its own,
# pathctl::tune, because it needs NLopt (Debian libnlopt-cxx-dev); the core
# stays Eigen-only. Skipped, with a message, when NLopt is not installed.
find_package(NLopt CONFIG QUIET)
if(NLopt_FOUND)
  add_library(pathctl_tuner INTERFACE)
  add_library(pathctl::tune ALIAS pathctl_tuner)
  set_target_properties(pathctl_tuner PROPERTIES EXPORT_NAME tune)
  find_package(Threads REQUIRED)
  target_link_libraries(pathctl_tuner INTERFACE pathctl ${NLOPT_LIBRARIES} Threads::Threads)
  set(PATHCTL_HAVE_TUNE ON)
else()
  set(PATHCTL_HAVE_TUNE OFF)
  message(WARNING "pathctl: NLopt not found: the tuner component (pathctl::tune), its test and "
                  "pathctl_tune are skipped; install the Debian package libnlopt-cxx-dev")
endif()

# The physics plant (include/pathctl/sim/mujoco_plant.hpp, issue 16): a
# component of its own, pathctl::mujoco, because it needs MuJoCo (Debian
# libmujoco-dev); the vehicle files of share/mujoco/ are found through
# PATHCTL_MUJOCO_VEHICLE_DIR (the source tree here, share/pathctl/mujoco
# once installed). Skipped, with a message, when MuJoCo is not installed.
find_package(mujoco CONFIG QUIET)
if(mujoco_FOUND)
  include(cmake/mujoco_fixup.cmake)
  add_library(pathctl_mujoco INTERFACE)
  add_library(pathctl::mujoco ALIAS pathctl_mujoco)
  set_target_properties(pathctl_mujoco PROPERTIES EXPORT_NAME mujoco)
  target_link_libraries(pathctl_mujoco INTERFACE pathctl mujoco::mujoco)
  target_compile_definitions(pathctl_mujoco INTERFACE
    "PATHCTL_MUJOCO_VEHICLE_DIR=\"$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/share/mujoco>$<INSTALL_INTERFACE:$<INSTALL_PREFIX>/${CMAKE_INSTALL_DATADIR}/pathctl/mujoco>\"")
  set(PATHCTL_HAVE_MUJOCO ON)
else()
  set(PATHCTL_HAVE_MUJOCO OFF)
  message(WARNING "pathctl: MuJoCo not found: the physics plant (pathctl::mujoco), its tests, benchmark and "
                  "pathctl_physics are skipped; install the Debian package libmujoco-dev")
endif()

# Installation (PATHCTL_INSTALL): headers, the exported target
# and the package configuration. Header-only, so the package is architecture
# independent and lives under share/.
if(PATHCTL_INSTALL)
  set(PATHCTL_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/pathctl/cmake)
  install(TARGETS pathctl EXPORT pathctlTargets)
  install(DIRECTORY include/pathctl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT pathctlTargets NAMESPACE pathctl:: DESTINATION ${PATHCTL_CMAKE_DIR})
  if(PATHCTL_HAVE_TUNE)
    install(TARGETS pathctl_tuner EXPORT pathctlTuneTargets)
    install(EXPORT pathctlTuneTargets NAMESPACE pathctl:: DESTINATION ${PATHCTL_CMAKE_DIR})
  endif()
  if(PATHCTL_HAVE_MUJOCO)
    install(TARGETS pathctl_mujoco EXPORT pathctlMujocoTargets)
    install(EXPORT pathctlMujocoTargets NAMESPACE pathctl:: DESTINATION ${PATHCTL_CMAKE_DIR})
    install(FILES cmake/mujoco_fixup.cmake DESTINATION ${PATHCTL_CMAKE_DIR})
    install(DIRECTORY share/mujoco/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pathctl/mujoco FILES_MATCHING PATTERN "*.xml")
  endif()
  configure_package_config_file(cmake/pathctlConfig.cmake.in
    ${PROJECT_BINARY_DIR}/pathctlConfig.cmake
    INSTALL_DESTINATION ${PATHCTL_CMAKE_DIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/pathctlConfigVersion.cmake
    VERSION ${PROJECT_VERSION}
    COMPATIBILITY SameMajorVersion
    ARCH_INDEPENDENT)
  install(FILES
    ${PROJECT_BINARY_DIR}/pathctlConfig.cmake
    ${PROJECT_BINARY_DIR}/pathctlConfigVersion.cmake
    DESTINATION ${PATHCTL_CMAKE_DIR})
endif()

# API reference: `cmake --build <dir> --target docs` runs Doxygen (Debian
# package doxygen) over include/pathctl/ into <dir>/docs/html.
find_program(PATHCTL_DOXYGEN doxygen)
if(PATHCTL_DOXYGEN)
  configure_file(docs/api/Doxyfile.in ${PROJECT_BINARY_DIR}/docs/Doxyfile @ONLY)
  add_custom_target(docs COMMAND ${PATHCTL_DOXYGEN} ${PROJECT_BINARY_DIR}/docs/Doxyfile
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "Doxygen: API reference in ${PROJECT_BINARY_DIR}/docs/html" VERBATIM)
elseif(PATHCTL_TOP_LEVEL)
  message(STATUS "pathctl: doxygen not found, the 'docs' target (API reference) is not available")
endif()

if(PATHCTL_BUILD_TESTS OR PATHCTL_BUILD_BENCHMARKS OR PATHCTL_BUILD_EXAMPLES)
  include(cmake/pathctl_warnings.cmake)
endif()
# The optimisation flag of the benchmarks and of the tools that no test runs
# (pathctl_tune, pathctl_tune_skid, pathctl_adversarial, pathctl_physics):
# empty, the build type's (Release: -O3). The test command only compiles
# them and sets -O1 (tests/run_all.sh), which halves their compile time.
set(PATHCTL_TOOLS_OPTIMIZE "" CACHE STRING "Optimisation flag of the benchmarks and untested tools (empty: the build type's)")
function(pathctl_tool_optimize target)
  if(PATHCTL_TOOLS_OPTIMIZE)
    target_compile_options(${target} PRIVATE ${PATHCTL_TOOLS_OPTIMIZE})
    # The programs say so when they run (bench/build_note.hpp, examples/build_note.hpp).
    target_compile_definitions(${target} PRIVATE "PATHCTL_TOOLS_OPTIMIZE_FLAG=\"${PATHCTL_TOOLS_OPTIMIZE}\"")
  endif()
endfunction()
# The Python bindings (issue 21): pybind11 (Debian pybind11-dev) for the
# interpreter PATHCTL_PYTHON, Debian's python3 by default (its numpy,
# pytest and matplotlib are Debian packages too). Skipped, with a message,
# when either is missing.
if(PATHCTL_BUILD_PYTHON)
  if(EXISTS /usr/bin/python3)
    set(_pathctl_python_default /usr/bin/python3)
  else()
    set(_pathctl_python_default "")
  endif()
  set(PATHCTL_PYTHON "${_pathctl_python_default}" CACHE FILEPATH "Python interpreter of the bindings")
  if(PATHCTL_PYTHON)
    set(Python3_EXECUTABLE "${PATHCTL_PYTHON}")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    set(PATHCTL_HAVE_PYTHON ON)
    if(PATHCTL_BUILD_TESTS)
      enable_testing()
    endif()
    add_subdirectory(python)
  else()
    set(PATHCTL_HAVE_PYTHON OFF)
    message(WARNING "pathctl: the Python bindings, their tests and examples are skipped: "
                    "install the Debian packages pybind11-dev python3-dev python3-numpy (and python3-pytest, "
                    "python3-matplotlib for the tests), or set PATHCTL_BUILD_PYTHON=OFF")
  endif()
endif()
if(PATHCTL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PATHCTL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(PATHCTL_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
