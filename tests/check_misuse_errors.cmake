# SPDX-License-Identifier: MIT
# Readable misuse errors (issue 14): a law instantiated on a model it does
# not drive fails to compile with one static_assert that names the models it
# supports, not with errors from inside the law's header.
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
    "  ${law}<${model}<double>> c;\n  ${law}<${model}<double>>::State st;\n  Observation<double> o;\n"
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
if(_failed)
  message(FATAL_ERROR "check_misuse_errors:\n${_failed}")
endif()
list(LENGTH _cases _n)
message(STATUS "check_misuse_errors: ${_n} misuses each fail with the law's static_assert")
