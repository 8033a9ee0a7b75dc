# SPDX-License-Identifier: MIT
# Every figure of docs/figures/ rerun by the commands that make it (issue 20):
# the full comparison, the chapter 3 and chapter 5 reproductions, the person
# following run and the ICR calibration of a simulated grass log, all
# written to OUT; then each docs/figures/*.svg is compared byte for byte
# with the file of the same name. A figure that no command writes, or one
# that the commands now draw differently, fails the check.
#   cmake -DBIN=<examples build dir> -DSRC=<source dir> -DOUT=<scratch dir>
#         [-DUPDATE=ON] -P docs_figures.cmake
# UPDATE=ON copies the regenerated figures into docs/figures instead
# (the way to refresh them: `cmake --build <build> --target docs_figures`).
foreach(v BIN SRC OUT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "docs_figures: -D${v}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")

function(run)
  execute_process(COMMAND ${ARGN} OUTPUT_QUIET RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "docs_figures: '${ARGN}' failed (${rc})")
  endif()
endfunction()
run("${BIN}/pathctl_compare" --out "${OUT}")
run("${BIN}/pathctl_chapter3" "${OUT}")
run("${BIN}/pathctl_chapter5" "${OUT}")
run("${BIN}/pathctl_person_follow" "${OUT}")
run("${BIN}/pathctl_icr_calibrate" --simulate grass "${OUT}/grass_log.csv")
run("${BIN}/pathctl_icr_calibrate" "${OUT}/grass_log.csv" "${OUT}")

file(GLOB figures RELATIVE "${SRC}/docs/figures" "${SRC}/docs/figures/*.svg")
set(differ "")
set(n 0)
foreach(f IN LISTS figures)
  math(EXPR n "${n} + 1")
  if(NOT EXISTS "${OUT}/${f}")
    string(APPEND differ "  ${f}: no command writes it\n")
    continue()
  endif()
  if(UPDATE)
    file(COPY "${OUT}/${f}" DESTINATION "${SRC}/docs/figures")
    continue()
  endif()
  file(SHA256 "${OUT}/${f}" a)
  file(SHA256 "${SRC}/docs/figures/${f}" b)
  if(NOT a STREQUAL b)
    string(APPEND differ "  ${f}\n")
  endif()
endforeach()
if(n EQUAL 0)
  message(FATAL_ERROR "docs_figures: no figures in ${SRC}/docs/figures")
endif()
if(differ)
  message(FATAL_ERROR "docs_figures: these figures of docs/figures differ from what the commands draw now "
                      "(refresh them with the docs_figures target and look at them):\n${differ}")
endif()
if(UPDATE)
  message(STATUS "docs_figures: ${n} figures of docs/figures regenerated")
else()
  message(STATUS "docs_figures: all ${n} figures of docs/figures are what the commands draw")
endif()
