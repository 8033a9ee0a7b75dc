# SPDX-License-Identifier: MIT
# The newest released entry of CHANGELOG.md ("## [x.y.z] - date", below
# "## [Unreleased]") is the version of include/pathctl/version.hpp.
# Run: cmake -DCHANGELOG=<file> -DVERSION=<x.y.z> -P check_changelog.cmake
file(STRINGS "${CHANGELOG}" _entries REGEX "^## \\[[0-9]+\\.[0-9]+\\.[0-9]+\\] - [0-9][0-9][0-9][0-9]-[0-9][0-9]-[0-9][0-9]$")
if(NOT _entries)
  message(FATAL_ERROR "check_changelog: no released entry '## [x.y.z] - YYYY-MM-DD' in ${CHANGELOG}")
endif()
list(GET _entries 0 _top)
string(REGEX REPLACE "^## \\[([0-9.]+)\\].*" "\\1" _top_version "${_top}")
if(NOT _top_version STREQUAL VERSION)
  message(FATAL_ERROR "check_changelog: CHANGELOG.md's newest release is ${_top_version}, version.hpp says ${VERSION}")
endif()
message(STATUS "check_changelog: newest release ${_top_version} matches version.hpp")
