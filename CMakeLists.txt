cmake_minimum_required(VERSION 3.16)

# The version lives here and only here; include/pathctl/version.hpp and the
# package version file are generated from it.
project(pathctl
  VERSION 0.1.0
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
option(PATHCTL_WERROR "Treat warnings as errors in pathctl's own targets" ${PATHCTL_TOP_LEVEL})
set(PATHCTL_SANITIZE "" CACHE STRING "Sanitizers for tests and examples, e.g. address,undefined")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/pathctl/version.hpp @ONLY)

add_library(pathctl INTERFACE)
add_library(pathctl::pathctl ALIAS pathctl)
target_compile_features(pathctl INTERFACE cxx_std_17)
target_include_directories(pathctl INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pathctl INTERFACE Eigen3::Eigen)

# Installation: headers, the generated version header, the exported target
# and the package configuration. Header-only, so the package is architecture
# independent and lives under share/.
set(PATHCTL_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/pathctl/cmake)
install(TARGETS pathctl EXPORT pathctlTargets)
install(DIRECTORY include/pathctl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/pathctl/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pathctl)
install(EXPORT pathctlTargets NAMESPACE pathctl:: DESTINATION ${PATHCTL_CMAKE_DIR})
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

if(PATHCTL_BUILD_TESTS OR PATHCTL_BUILD_BENCHMARKS OR PATHCTL_BUILD_EXAMPLES)
  include(cmake/pathctl_warnings.cmake)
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
