# SPDX-License-Identifier: MIT
# pathctl benchmarks (Google Benchmark). Figures are quoted as ratios to
# BM_BaselineKernel measured in the same run; see docs/benchmarks.md.
find_package(benchmark REQUIRED)

function(pathctl_add_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pathctl::pathctl pathctl_warnings benchmark::benchmark_main)
  pathctl_tool_optimize(${name})
endfunction()

pathctl_add_bench(pathctl_bench bench_core.cpp)
pathctl_add_bench(pathctl_bench_sim bench_sim.cpp)
pathctl_add_bench(pathctl_bench_skid bench_skid.cpp)
pathctl_add_bench(pathctl_bench_car bench_car.cpp)
pathctl_add_bench(pathctl_bench_generic bench_generic.cpp)
pathctl_add_bench(pathctl_bench_plan bench_plan.cpp)
pathctl_add_bench(pathctl_bench_estimate bench_estimate.cpp)
# pathctl against hand-written pure pursuit and Stanley (issue 18).
pathctl_add_bench(pathctl_bench_reference bench_reference.cpp)
# The physics plant (needs MuJoCo): simulated seconds per wall second.
if(PATHCTL_HAVE_MUJOCO)
  pathctl_add_bench(pathctl_bench_mujoco bench_mujoco.cpp)
  target_link_libraries(pathctl_bench_mujoco PRIVATE pathctl::mujoco)
endif()
