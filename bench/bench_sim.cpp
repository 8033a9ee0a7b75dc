// SPDX-License-Identifier: MIT
// Benchmarks of the simulator: plant steps per second for each model (lag on
// every channel, one-period delay, 10 substeps, pose and twist noise), and a
// full closed-loop control period (controller + plant).
#include <benchmark/benchmark.h>

#include "build_note.hpp"

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/sim.hpp"

using namespace pathctl;

template <class Model>
static void BM_PlantStep(benchmark::State& state) {
  sim::PlantParams<Model> p;
  p.truth = presets::lab<Model>();
  p.with_lag(0.15);
  p.delay_periods = 1;
  p.substeps = 10;
  p.pose_sigma_xy = 0.01;
  p.pose_sigma_theta = 0.005;
  p.twist_sigma_v = 0.01;
  auto plant = sim::Plant<Model>::create(p, {}, 0.02).value();
  std::array<double, Model::Command::channels> a{};
  a.fill(0.3);
  const auto cmd = Model::Command::from_array(a);
  for (auto _ : state) {
    plant.step(cmd);
    benchmark::DoNotOptimize(plant.true_state());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_TEMPLATE(BM_PlantStep, Unicycle<double>);
BENCHMARK_TEMPLATE(BM_PlantStep, SkidSteer<double>);
BENCHMARK_TEMPLATE(BM_PlantStep, Bicycle<double>);
BENCHMARK_TEMPLATE(BM_PlantStep, BiSteer<double>);
BENCHMARK_TEMPLATE(BM_PlantStep, Omni<double>);

// One simulated control period of the reference scenario: pure pursuit
// step plus plant step, restarting at the goal.
static void BM_ClosedLoopPeriod(benchmark::State& state) {
  const auto sc = sim::scenarios::reference<double>();
  auto plant = sc.make_plant().value();
  const PurePursuit<SkidSteer<double>> pp(sc.nominal, {});
  PurePursuit<SkidSteer<double>>::State st;
  for (auto _ : state) {
    const auto out = pp(plant.observe(), sc.route.front(), st);
    plant.step(out.command);
    if (out.status == Status::goal_reached) {
      plant = sc.make_plant().value();
      st = {};
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ClosedLoopPeriod);
