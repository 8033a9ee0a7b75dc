# SPDX-License-Identifier: MIT
# pathctl tests. Layout mirrors include/pathctl/. Randomized tests read
# PATHCTL_TEST_SEED and PATHCTL_TEST_COUNT from the environment.
find_package(Catch2 2 REQUIRED)

function(pathctl_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pathctl::pathctl pathctl_warnings pathctl_sanitize
    Catch2::Catch2WithMain)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

pathctl_add_test(test_core core/test_core.cpp)
pathctl_add_test(test_validation core/test_validation.cpp core/test_validation_rules.cpp)
# One goal definition, no ok stall, for every controller x model (issue 13.3).
pathctl_add_test(test_goal test_goal.cpp)
# The parameter defaults that docs/ tables state, against the code.
pathctl_add_test(test_doc_defaults test_doc_defaults.cpp)
target_compile_definitions(test_doc_defaults PRIVATE PATHCTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pathctl_add_test(test_path path/test_polyline.cpp path/test_shapes.cpp path/test_path_queries_total.cpp path/test_reacquisition.cpp)
pathctl_add_test(test_static_polyline path/test_static_polyline.cpp)
pathctl_add_test(test_float_shape_math path/test_float_shape_math.cpp)
pathctl_add_test(test_model model/test_models.cpp)
pathctl_add_test(test_pure_pursuit control/test_pure_pursuit.cpp)
pathctl_add_test(test_allocations test_allocations.cpp)

# Every header compiles on its own, without exceptions and RTTI, warning-free.
file(GLOB_RECURSE PATHCTL_PUBLIC_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/include/pathctl/*.hpp)
if(NOT PATHCTL_HAVE_TUNE)
  list(FILTER PATHCTL_PUBLIC_HEADERS EXCLUDE REGEX "^pathctl/tune/tune.hpp$")  # needs NLopt (warned above)
endif()
if(NOT PATHCTL_HAVE_MUJOCO)
  list(FILTER PATHCTL_PUBLIC_HEADERS EXCLUDE REGEX "^pathctl/sim/mujoco_plant.hpp$")  # needs MuJoCo (warned above)
endif()
# PATHCTL_HEADER_CHECK_EACH=OFF keeps instantiate.cpp (every template for
# float and double) and drops the one-TU-per-header check: the clang pass
# of tests/run_all.sh sets it, because clang uses the same libstdc++ here,
# so a header that misses an include fails the g++ pass's check alike.
option(PATHCTL_HEADER_CHECK_EACH "Compile every public header on its own" ON)
set(_header_tus "")
if(NOT PATHCTL_HEADER_CHECK_EACH)
  set(PATHCTL_PUBLIC_HEADERS "")
endif()
foreach(h IN LISTS PATHCTL_PUBLIC_HEADERS)
  string(MAKE_C_IDENTIFIER "${h}" _id)
  set(_tu ${CMAKE_CURRENT_BINARY_DIR}/headers/${_id}.cpp)
  file(GENERATE OUTPUT ${_tu} CONTENT "#include \"${h}\"\n#include \"${h}\"\n")
  list(APPEND _header_tus ${_tu})
endforeach()
add_library(pathctl_header_check OBJECT ${_header_tus} instantiate.cpp)
target_link_libraries(pathctl_header_check PRIVATE pathctl::pathctl pathctl_warnings
  $<$<BOOL:${PATHCTL_HAVE_TUNE}>:pathctl::tune> $<$<BOOL:${PATHCTL_HAVE_MUJOCO}>:pathctl::mujoco>)
# A compile check only (nothing runs): -O0 saves most of its compile time.
target_compile_options(pathctl_header_check PRIVATE -fno-exceptions -fno-rtti -O0)

# The folders of include/pathctl/ form a stack (docs/concepts.md): no header
# includes one from a folder above its own.
# The committed field lists are what python/gen_fields.py writes now.
find_program(PATHCTL_GEN_PYTHON NAMES python3)
if(PATHCTL_GEN_PYTHON)
  add_test(NAME fields_header_current
    COMMAND ${CMAKE_COMMAND} -DPYTHON=${PATHCTL_GEN_PYTHON} -DSRC=${PROJECT_SOURCE_DIR}
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/fields_check.hpp -P ${CMAKE_CURRENT_SOURCE_DIR}/check_fields_header.cmake)
else()
  message(WARNING "pathctl: python3 not found: the test fields_header_current "
                  "(include/pathctl/tune/fields.hpp is current) is skipped")
endif()

add_test(NAME layering
  COMMAND ${CMAKE_COMMAND} -DPATHCTL_INCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)

# A law on a model it does not drive fails with one readable static_assert.
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET _eigen_inc 0 _eigen_inc)
add_test(NAME misuse_errors
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
    -DEIGEN_DIR=${_eigen_inc} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/misuse
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_misuse_errors.cmake)

# GCC 12 at -O3 -march=native -Wall -Wextra: pathctl.hpp, with the IcrEkf
# instantiated, draws no warning, Eigen's AVX-512 code included (issue 18;
# README, "Compiler warnings"). A compile only, about 25 s.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_test(NAME native_eigen_warnings
    COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -O3 -march=native -Wall -Wextra -Werror
      -I${PROJECT_SOURCE_DIR}/include -isystem ${_eigen_inc}
      -c ${CMAKE_CURRENT_SOURCE_DIR}/warnings/native_eigen.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/native_eigen.o)
endif()

# CHANGELOG.md's newest release is the version in version.hpp.
add_test(NAME changelog_version
  COMMAND ${CMAKE_COMMAND} -DCHANGELOG=${PROJECT_SOURCE_DIR}/CHANGELOG.md -DVERSION=${PROJECT_VERSION}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_changelog.cmake)

# The API reference builds without a warning: every public type, function
# and member of include/pathctl/ (detail/ excepted) has a doc comment.
if(PATHCTL_DOXYGEN)
  file(READ ${PROJECT_BINARY_DIR}/docs/Doxyfile _doxyfile)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile.strict
    "${_doxyfile}\nWARN_AS_ERROR = FAIL_ON_WARNINGS\nOUTPUT_DIRECTORY = ${CMAKE_CURRENT_BINARY_DIR}/api_docs\n"
    "WARN_LOGFILE = ${CMAKE_CURRENT_BINARY_DIR}/api_docs/warnings.txt\n")
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/api_docs)
  add_test(NAME api_docs_no_warnings COMMAND ${PATHCTL_DOXYGEN} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile.strict
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
else()
  message(WARNING "pathctl: doxygen not found: the API documentation test (api_docs_no_warnings) is skipped; "
                  "install the Debian package doxygen")
endif()

# The installed package works for a consumer project: install into a fresh
# prefix, configure and build tests/package against it, run its control loop.
add_test(NAME package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DPATHCTL_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DPATHCTL_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_consumer
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DPYTHON=$<$<BOOL:${PATHCTL_HAVE_PYTHON}>:${Python3_EXECUTABLE}>"
    "-DPYTHON_DIR=$<$<BOOL:${PATHCTL_HAVE_PYTHON}>:${PATHCTL_PYTHON_INSTALL_DIR}>"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake)
# The replaced global operator new/delete pair malloc/free by design.
target_compile_options(test_allocations PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-mismatched-new-delete>)
pathctl_add_test(test_sim sim/test_sim.cpp)
pathctl_add_test(test_hbz control/test_hbz.cpp)
pathctl_add_test(test_icr_ekf estimate/test_icr_ekf.cpp)
pathctl_add_test(test_icr_fit estimate/test_icr_fit.cpp)
pathctl_add_test(test_slpinl_pbr control/test_slpinl_pbr.cpp control/test_pbr_exact.cpp)
pathctl_add_test(test_hbz_dynamic_follow control/test_hbz_dynamic_follow.cpp)
pathctl_add_test(test_reference_defects test_reference_defects.cpp)

# Defect "configuration names that do not match the names read, so tuned
# values were silently ignored": parameters are typed structs, so a
# misspelled name is a compile error. This test builds a translation unit
# with one and passes when the build fails.
add_executable(pathctl_misspelled_param EXCLUDE_FROM_ALL misspelled_param.cpp)
target_link_libraries(pathctl_misspelled_param PRIVATE pathctl::pathctl)
add_test(NAME misspelled_parameter_does_not_compile
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target pathctl_misspelled_param)
set_tests_properties(misspelled_parameter_does_not_compile PROPERTIES WILL_FAIL TRUE)
pathctl_add_test(test_car_like control/test_car_like.cpp)
pathctl_add_test(test_speed speed/test_policies.cpp)
pathctl_add_test(test_obstacles world/test_obstacle_set.cpp)
pathctl_add_test(test_local_planner plan/test_local_planner.cpp)
pathctl_add_test(test_global_planners plan/test_global_planners.cpp)
pathctl_add_test(test_planned_follower compose/test_planned_follower.cpp)
pathctl_add_test(test_generic control/test_generic.cpp)
pathctl_add_test(test_hardening test_hardening.cpp)
pathctl_add_test(test_battery test_battery.cpp)
# Every controller of the comparison registry (examples/controllers.hpp) x
# model x adversarial scenario (issue 13.4).
# The JSON reader and writer of Params (NLopt-free, issue 17.3).
pathctl_add_test(test_params_json tune/test_params_json.cpp)
pathctl_add_test(test_conformance sim/test_conformance.cpp)
target_include_directories(test_conformance PRIVATE ${PROJECT_SOURCE_DIR}/examples)
target_compile_options(test_conformance PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-mismatched-new-delete>)
target_compile_options(test_battery PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-mismatched-new-delete>)
target_compile_options(test_static_polyline PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-mismatched-new-delete>)
# The tuner (issue 17): only with NLopt (the top-level CMakeLists.txt warns
# when it is missing).
if(PATHCTL_HAVE_TUNE)
  pathctl_add_test(test_tune tune/test_tune.cpp)
  target_link_libraries(test_tune PRIVATE pathctl::tune)
  set_tests_properties(test_tune PROPERTIES COST 100)  # a long run under the sanitizers: start it early
endif()
# The physics plant (issue 16): only with MuJoCo (the top-level
# CMakeLists.txt warns when it is missing).
if(PATHCTL_HAVE_MUJOCO)
  pathctl_add_test(test_mujoco sim/test_mujoco.cpp)
  target_link_libraries(test_mujoco PRIVATE pathctl::mujoco)
endif()
# The longest runs start first (ctest -j: a fresh build tree has no timings).
set_tests_properties(test_battery test_conformance test_icr_fit PROPERTIES COST 100)
if(PATHCTL_SANITIZE)
  # 1e6 steps run in the optimised build; under the sanitizers 1e5 (the
  # same cases, a tenth of them) keep the test command within its budget.
  set_tests_properties(test_battery PROPERTIES ENVIRONMENT "PATHCTL_TEST_COUNT=10")
  # A seeded quarter of the conformance product under the sanitizers.
  set_tests_properties(test_conformance PROPERTIES ENVIRONMENT "PATHCTL_CONFORMANCE_STRIDE=4")
  # The sanitizer pass compiles at -O0 (tests/run_all.sh): half the compile
  # time of -O1. The tests whose runs dominate that pass keep -O1.
  set(_long_runs test_battery test_conformance test_icr_fit test_generic test_slpinl_pbr)
  if(PATHCTL_HAVE_TUNE)
    list(APPEND _long_runs test_tune)  # 131 s at -O0
  endif()
  foreach(t IN LISTS _long_runs)
    target_compile_options(${t} PRIVATE -O1)
  endforeach()
endif()

# libFuzzer targets (clang only): the controllers (every law x model through
# the adversarial battery), the calibration CSV reader and fit, and the
# planners on arbitrary numbers. The test command builds them in its
# sanitizer pass (tests/run_all.sh) and runs:
#   fuzz_controllers_replay  every input of tests/fuzz_corpus/controllers/
#                            (the seed corpus and every past crash input)
#   fuzz_controllers_60s     60 s of fuzzing from that corpus (new inputs go
#                            to the build tree, not the repository)
# By hand:
#   cmake -S . -B build/fuzz -DCMAKE_CXX_COMPILER=clang++ -DPATHCTL_BUILD_FUZZERS=ON
#   cmake --build build/fuzz --target fuzz_controllers
#   build/fuzz/tests/fuzz_controllers -max_total_time=600 tests/fuzz_corpus/controllers
option(PATHCTL_BUILD_FUZZERS "Build the libFuzzer targets (clang)" OFF)
if(PATHCTL_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PATHCTL_BUILD_FUZZERS needs clang (libFuzzer)")
  endif()
  foreach(f fuzz_controllers fuzz_icr_csv fuzz_planner)
    add_executable(${f} ${f}.cpp)
    target_link_libraries(${f} PRIVATE pathctl::pathctl)
    target_include_directories(${f} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_compile_options(${f} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g)
    target_link_options(${f} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
  # The controller fuzzer runs (replay and 60 s): optimised, for executions
  # per second. The other two are built, not run, by the test command.
  target_compile_options(fuzz_controllers PRIVATE -O1)
  set(_corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus/controllers)
  add_test(NAME fuzz_controllers_replay COMMAND fuzz_controllers -runs=0 -rss_limit_mb=4096 ${_corpus})
  add_test(NAME fuzz_controllers_60s
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
      $<TARGET_FILE:fuzz_controllers> -max_total_time=60 -timeout=20 -rss_limit_mb=4096 -print_final_stats=1
      ${CMAKE_CURRENT_BINARY_DIR}/fuzz_work ${_corpus})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz_work)
  set_tests_properties(fuzz_controllers_60s PROPERTIES TIMEOUT 300 COST 1000)
  set_tests_properties(fuzz_controllers_replay PROPERTIES COST 500)
endif()
