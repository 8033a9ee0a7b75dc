# SPDX-License-Identifier: MIT
# Install pathctl from PATHCTL_BINARY_DIR into a fresh prefix under WORK_DIR,
# then configure, build and run the consumer project against that prefix.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}")
  endif()
endfunction()

run(${CMAKE_COMMAND} --install ${PATHCTL_BINARY_DIR} --prefix ${prefix})
run(${CMAKE_COMMAND} -S ${PATHCTL_SOURCE_DIR}/tests/package -B ${WORK_DIR}/build
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer)
if(EXISTS ${WORK_DIR}/build/consumer_tune)
  run(${WORK_DIR}/build/consumer_tune)
endif()
if(EXISTS ${WORK_DIR}/build/consumer_mujoco)
  run(${WORK_DIR}/build/consumer_mujoco)
endif()
# The Python package, when it was built: installed under the prefix in the
# interpreter's site-packages layout, imported from there (not from the
# build tree) and driven through one closed-loop run.
if(PYTHON AND PYTHON_DIR)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${PYTHON_DIR} ${PYTHON} -c
    "import pathctl as pc, sys; assert pc.__file__.startswith(sys.argv[1]), pc.__file__; sc = pc.sim.scenarios.reference(); r = sc.run(pc.Hbz(sc.nominal, v_max=1.0)); assert r.metrics.completed; print('installed Python package:', pc.__file__, 'mean |e| %.3f m' % r.metrics.mean_abs_error)"
    ${prefix}
    WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the installed Python package failed (${rc})")
  endif()
endif()
