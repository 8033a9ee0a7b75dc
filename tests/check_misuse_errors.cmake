# SPDX-License-Identifier: MIT
# Readable misuse errors (issue 14): a law instantiated on a model it does
# not drive fails to compile with one static_assert that names the models it
# supports, not with errors from inside the law's header. Issue 40: a path
# type without a member the law needs fails with the static_assert naming
# it, as the first error. (That a law cannot be built without its robot is
# checked by static_asserts in tests/core/test_validation.cpp.)
# Run: cmake -DCXX=<compiler> -DINCLUDE_DIR=<repo>/include -DEIGEN_DIR=<dir> -DWORK=<dir> -P check_misuse_errors.cmake
set(_cases
  "Hbz|Bicycle|Hbz drives SkidSteer<S>"
  "HbzDynamic|Unicycle|HbzDynamic drives SkidSteer<S>"
  "HbzFollow|Omni|HbzFollow drives SkidSteer<S>"
  "Pbr|Bicycle|Pbr drives SkidSteer<S>"
  "Stanley|SkidSteer|Stanley drives Bicycle<S> and BiSteer<S>"
  "AckermannPid|Unicycle|AckermannPid drives Bicycle<S> and BiSteer<S>"
  "InputScaling|Omni|InputScaling drives Unicycle<S>, Bicycle<S> and BiSteer<S>")
file(MAKE_DIRECTORY "${WORK}")
set(_failed "")
foreach(c IN LISTS _cases)
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 law)
  list(GET parts 1 model)
  list(GET parts 2 message)
  set(src "${WORK}/misuse_${law}_${model}.cpp")
  file(WRITE "${src}" "#include \"pathctl/pathctl.hpp\"\nint main() {\n  using namespace pathctl;\n"
    "  ${law}<${model}<double>> c(${model}<double>{});\n  ${law}<${model}<double>>::State st;\n  Observation<double> o;\n"
    "  const auto p = shapes::line<double>(5.0).value();\n  (void)c(o, p, st);\n}\n")
  execute_process(COMMAND ${CXX} -std=c++17 -fsyntax-only -I${INCLUDE_DIR} -I${EIGEN_DIR} ${src}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(all "${out}${err}")
  string(REGEX MATCHALL "error:" errors "${all}")
  list(LENGTH errors n)
  string(FIND "${all}" "${message}" at)
  if(rc EQUAL 0 OR at EQUAL -1 OR n GREATER 2)
    string(APPEND _failed "  ${law}<${model}>: rc ${rc}, ${n} errors, message found: ${at}\n")
  endif()
endforeach()

# Issue 40: a duck-typed path without a member the law needs fails with the
# static_assert that names the member, as the first error. "Law|Model|the
# member left out|words of the message".
set(_paths
  "Pbr|SkidSteer|vertex|Pbr needs the path's `PathPoint<S> vertex(Index i) const`"
  "Pbr|SkidSteer|size|Pbr needs the path's `Index size() const`"
  "Stanley|Bicycle|project|the path type needs `Projection<S> project("
  "Hbz|SkidSteer|direction|the path type needs `Direction direction() const`")
# Member definitions of a duck path; "@" stands for ";" (a CMake list separator).
set(_members
  "empty|  bool empty() const { return p.empty() @ }"
  "length|  double length() const { return p.length() @ }"
  "direction|  Direction direction() const { return p.direction() @ }"
  "at|  PathPoint<double> at(double s, Index h = Polyline<double>::npos) const { return p.at(s, h) @ }"
  "project|  Projection<double> project(const Vec2<double>& q, ProjectionHint<double>& h, const ProjectionParams<double>& o = {}) const { return p.project(q, h, o) @ }"
  "size|  Index size() const { return p.size() @ }"
  "vertex|  PathPoint<double> vertex(Index i) const { return p.vertex(i) @ }")
set(_path_checks 0)
foreach(c IN LISTS _paths)
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 law)
  list(GET parts 1 model)
  list(GET parts 2 missing)
  list(GET parts 3 message)
  set(body "")
  foreach(m IN LISTS _members)
    string(FIND "${m}" "|" bar)
    string(SUBSTRING "${m}" 0 ${bar} name)
    math(EXPR from "${bar} + 1")
    string(SUBSTRING "${m}" ${from} -1 code)
    string(REPLACE "@" ";" code "${code}")
    if(NOT name STREQUAL missing)
      string(APPEND body "${code}\n")
    endif()
  endforeach()
  set(src "${WORK}/path_without_${missing}_${law}.cpp")
  file(WRITE "${src}" "#include \"pathctl/pathctl.hpp\"\nusing namespace pathctl;\nstruct DuckPath {\n"
    "  Polyline<double> p = shapes::line<double>(5.0).value();\n${body}};\nint main() {\n"
    "  const ${law}<${model}<double>> c(presets::lab<${model}<double>>());\n"
    "  ${law}<${model}<double>>::State st;\n  Observation<double> o;\n  const DuckPath path;\n"
    "  (void)c(o, path, st);\n}\n")
  execute_process(COMMAND ${CXX} -std=c++17 -fsyntax-only -I${INCLUDE_DIR} -I${EIGEN_DIR} ${src}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(all "${out}${err}")
  string(FIND "${all}" "error:" first)
  string(FIND "${all}" "${message}" at)
  if(rc EQUAL 0 OR at EQUAL -1)
    string(APPEND _failed "  ${law} on a path without ${missing}: rc ${rc}, message found: ${at}\n")
  else()
    # The named member is the first error, not one from inside the law.
    string(SUBSTRING "${all}" ${first} 400 first_error)
    string(FIND "${first_error}" "${message}" in_first)
    if(in_first EQUAL -1)
      string(APPEND _failed "  ${law} on a path without ${missing}: the first error is not the member's:\n${first_error}\n")
    else()
      math(EXPR _path_checks "${_path_checks} + 1")
    endif()
  endif()
endforeach()

if(_failed)
  message(FATAL_ERROR "check_misuse_errors:\n${_failed}")
endif()
list(LENGTH _cases _n)
message(STATUS "check_misuse_errors: ${_n} misuses each fail with the law's static_assert; "
               "${_path_checks} paths without a member fail with the member's name first")
