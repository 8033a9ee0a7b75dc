# SPDX-License-Identifier: MIT
# pathctl examples: the demo and the comparison tools.
function(pathctl_add_example name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pathctl::pathctl pathctl_warnings pathctl_sanitize)
endfunction()

pathctl_add_example(pathctl_demo demo.cpp)

if(PATHCTL_BUILD_TESTS)
  add_test(NAME demo_smoke COMMAND pathctl_demo ${CMAKE_CURRENT_BINARY_DIR}/demo-smoke)
  set_tests_properties(demo_smoke PROPERTIES FIXTURES_REQUIRED demo_dir)
  add_test(NAME demo_dir COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/demo-smoke)
  set_tests_properties(demo_dir PROPERTIES FIXTURES_SETUP demo_dir)
endif()

pathctl_add_example(pathctl_compare compare.cpp)

pathctl_add_example(pathctl_tune_skid tune_skid.cpp)
pathctl_tool_optimize(pathctl_tune_skid)
# The tuner applied the same way to every skid-steer law (needs NLopt).
if(PATHCTL_HAVE_TUNE)
  pathctl_add_example(pathctl_tune tune.cpp)
  target_link_libraries(pathctl_tune PRIVATE pathctl::tune)
  pathctl_tool_optimize(pathctl_tune)
  if(PATHCTL_BUILD_TESTS)
    # The tuned gains that the comparison tables use (examples/controllers.hpp,
    # tuned_gains) are what the tool finds: every law of the small robots,
    # and two laws of each skid-steered robot (the whole skid-steer tuning
    # takes minutes; `pathctl_tune --check` checks all of it).
    add_test(NAME tune_gains_pinned COMMAND pathctl_tune --robot gloin,bisteer,omni,unicycle --check)
    add_test(NAME tune_gains_pinned_skid COMMAND pathctl_tune --robot skid --laws pure_pursuit,slpinl --check)
    set_tests_properties(tune_gains_pinned tune_gains_pinned_skid PROPERTIES COST 50)
  endif()
endif()

# The thesis's experiments on the physics plant (needs MuJoCo).
if(PATHCTL_HAVE_MUJOCO)
  pathctl_add_example(pathctl_physics physics.cpp)
  target_link_libraries(pathctl_physics PRIVATE pathctl::mujoco)
  pathctl_tool_optimize(pathctl_physics)
endif()

pathctl_add_example(pathctl_chapter3 chapter3.cpp)
pathctl_add_example(pathctl_person_follow person_follow.cpp)
pathctl_add_example(pathctl_chapter5 chapter5.cpp)
pathctl_add_example(pathctl_adversarial adversarial.cpp)
pathctl_tool_optimize(pathctl_adversarial)

pathctl_add_example(pathctl_icr_calibrate icr_calibrate.cpp)

# Every figure of docs/figures/ is rerun by its command and compared with the
# committed file (cmake/docs_figures.cmake); the chapter-5 experiment and the
# person-following system must also finish without a collision (their exit
# status says so). `cmake --build <dir> --target docs_figures` refreshes the
# committed figures.
set(_figure_programs pathctl_compare pathctl_chapter3 pathctl_chapter5 pathctl_person_follow pathctl_icr_calibrate)
set(_figure_args -DBIN=${CMAKE_CURRENT_BINARY_DIR} -DSRC=${PROJECT_SOURCE_DIR})
add_custom_target(docs_figures
  COMMAND ${CMAKE_COMMAND} ${_figure_args} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/docs-figures -DUPDATE=ON
    -P ${PROJECT_SOURCE_DIR}/cmake/docs_figures.cmake
  DEPENDS ${_figure_programs}
  COMMENT "Regenerating docs/figures")
if(PATHCTL_BUILD_TESTS)
  add_test(NAME docs_figures
    COMMAND ${CMAKE_COMMAND} ${_figure_args} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/docs-figures-check
      -P ${PROJECT_SOURCE_DIR}/cmake/docs_figures.cmake)
  set_tests_properties(docs_figures PROPERTIES COST 100)  # a long run: start it first
endif()

if(PATHCTL_BUILD_TESTS)
  # The calibration tool: a simulated log is fitted (exit 0); bad logs give
  # a message and a non-zero exit (the messages are checked in
  # tests/estimate/test_icr_fit.cpp).
  set(calib_dir ${CMAKE_CURRENT_BINARY_DIR}/calibration-smoke)
  file(MAKE_DIRECTORY ${calib_dir})
  file(WRITE ${calib_dir}/empty.csv "")
  file(WRITE ${calib_dir}/one_row.csv "t,v_left,v_right,x,y,theta\n0,1,1,0,0,0\n")
  file(WRITE ${calib_dir}/missing_column.csv "t,v_left,x,y,theta\n0,1,0,0,0\n0.02,1,0.02,0,0\n")
  file(WRITE ${calib_dir}/constant_time.csv "t,v_left,v_right,x,y,theta\n0,1,1,0,0,0\n0,1,1,0.02,0,0\n")
  file(WRITE ${calib_dir}/nan.csv "t,v_left,v_right,x,y,theta\n0,1,1,0,0,0\n0.02,nan,1,0.02,0,0\n")
  foreach(bad empty one_row missing_column constant_time nan)
    add_test(NAME icr_calibrate_rejects_${bad} COMMAND pathctl_icr_calibrate ${calib_dir}/${bad}.csv ${calib_dir})
    set_tests_properties(icr_calibrate_rejects_${bad} PROPERTIES WILL_FAIL TRUE)
  endforeach()
  add_test(NAME icr_calibrate_simulate COMMAND pathctl_icr_calibrate --simulate gravel ${calib_dir}/gravel.csv --minutes 2)
  set_tests_properties(icr_calibrate_simulate PROPERTIES FIXTURES_SETUP calib_log)
  add_test(NAME icr_calibrate_fits_simulated_log COMMAND pathctl_icr_calibrate ${calib_dir}/gravel.csv ${calib_dir})
  set_tests_properties(icr_calibrate_fits_simulated_log PROPERTIES FIXTURES_REQUIRED calib_log)
endif()

# One minimal, complete control loop per controller family (issue 20),
# each built and run as a test: it must reach the goal on sim::Plant.
foreach(name hbz slpinl pbr stanley input_scaling ackermann_pid omni planned)
  add_executable(pathctl_minimal_${name} minimal/${name}.cpp)
  target_link_libraries(pathctl_minimal_${name} PRIVATE pathctl::pathctl pathctl_warnings)
  if(PATHCTL_BUILD_TESTS)
    add_test(NAME minimal_${name} COMMAND pathctl_minimal_${name})
  endif()
endforeach()

# Programs that print a table of docs/: each is a test that fails when the
# page and the program's output part (cmake/check_doc_output.cmake).
function(pathctl_docs_table test_name name source doc)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE pathctl::pathctl pathctl_warnings)
  if(PATHCTL_BUILD_TESTS)
    add_test(NAME ${test_name}
      COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:${name}> -DDOC=${PROJECT_SOURCE_DIR}/${doc}
        -P ${PROJECT_SOURCE_DIR}/cmake/check_doc_output.cmake)
  endif()
endfunction()
pathctl_docs_table(docs_pure_pursuit_table pathctl_pure_pursuit_behaviour pure_pursuit_behaviour.cpp docs/pure-pursuit.md)
pathctl_docs_table(docs_your_robot_table pathctl_your_robot your_robot.cpp docs/your-robot.md)

# Firmware (docs/firmware.md): the closed loop of examples/firmware built for
# the host, and the test that cross-builds it for a Cortex-M4F, runs it under
# QEMU and compares the two (skipped, with the reason, without the toolchain).
pathctl_add_example(pathctl_firmware_host firmware/host_main.cpp)
target_compile_options(pathctl_firmware_host PRIVATE -fno-exceptions -fno-rtti)
target_compile_definitions(pathctl_firmware_host PRIVATE PATHCTL_FLOAT_SHAPE_MATH)
if(PATHCTL_BUILD_TESTS)
  find_program(PATHCTL_ARM_GXX arm-none-eabi-g++)
  find_program(PATHCTL_QEMU_ARM qemu-system-arm)
  if(NOT PATHCTL_ARM_GXX OR NOT PATHCTL_QEMU_ARM)
    message(STATUS "pathctl: firmware_qemu will be skipped: arm-none-eabi-g++ or qemu-system-arm not found "
                   "(Debian: gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm)")
  endif()
  add_test(NAME firmware_qemu
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/firmware/check.sh $<TARGET_FILE:pathctl_firmware_host>
                   ${CMAKE_CURRENT_BINARY_DIR}/firmware-arm)
  set_tests_properties(firmware_qemu PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()
