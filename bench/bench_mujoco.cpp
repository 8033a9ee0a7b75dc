// SPDX-License-Identifier: MIT
// Benchmark of the physics plant (sim::MujocoPlant, issue 16): closed-loop
// control periods (controller + 10 physics steps at 500 Hz) of each vehicle
// driving its path, restarting at the goal. The counter `realtime` is
// simulated seconds per wall second (the target: at least 20 for one
// vehicle), on wall-clock time (UseRealTime); `items` are control periods.
//   build/<dir>/bench/pathctl_bench_mujoco
#include <benchmark/benchmark.h>

#include "build_note.hpp"

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/mujoco_plant.hpp"
#include "pathctl/sim/sim.hpp"

using namespace pathctl;
using S = double;

namespace {

template <class Model, class Law>
void drive(benchmark::State& state, const sim::Scenario<Model>& sc, const char* vehicle, const Law& law,
           const sim::Ground& ground = {}) {
  const std::string file = sim::vehicle_file(vehicle);
  auto plant = sim::physics_plant(sc, file, ground).value();
  typename Law::State st{};
  long periods = 0;
  for (auto _ : state) {
    const auto out = law(plant.observe(), sc.route.front(), st);
    plant.step(out.command);
    ++periods;
    if (out.status == Status::goal_reached || !is_operational(out.status)) {
      state.PauseTiming();
      plant = sim::physics_plant(sc, file, ground).value();
      st = {};
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(periods);
  state.counters["realtime"] =
      benchmark::Counter(double(periods) / sc.rate_hz, benchmark::Counter::kIsRate);
}

Hbz<SkidSteer<S>> hbz(const sim::Scenario<SkidSteer<S>>& sc, double v) {
  Hbz<SkidSteer<S>>::Params p;
  p.v_max = v;
  p.max_omega = sc.max_omega;
  p.gains.zeta = sc.hbz_zeta;
  return Hbz<SkidSteer<S>>(sc.nominal, p);
}

}  // namespace

// Summit XL class on grass, reference lemniscate, HBZ at 1.5 m/s.
static void BM_Physics_SummitXL_Hbz(benchmark::State& state) {
  const auto sc = sim::scenarios::reference<S>();
  drive(state, sc, "summit_xl", hbz(sc, 1.5));
}
BENCHMARK(BM_Physics_SummitXL_Hbz)->Unit(benchmark::kMicrosecond)->UseRealTime();

// RMP 440 class on grass, its oval, HBZ at 3 m/s.
static void BM_Physics_RMP440_Hbz(benchmark::State& state) {
  const auto sc = sim::scenarios::rmp440<S>(false);
  drive(state, sc, "rmp440", hbz(sc, 3.0));
}
BENCHMARK(BM_Physics_RMP440_Hbz)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Differential drive with casters, 2-lap lemniscate, PurePursuit at 1 m/s.
static void BM_Physics_DiffDrive_PurePursuit(benchmark::State& state) {
  const auto robot = presets::lab<Unicycle<S>>();
  Footprint<S> fp;
  fp.length = 0.6;
  fp.width = 0.55;
  const auto sc = sim::scenarios::lemniscate(robot, fp, 2);
  PurePursuit<Unicycle<S>>::Params p;
  p.cruise.speed = 1.0;
  drive(state, sc, "diff_drive", PurePursuit<Unicycle<S>>(sc.nominal, p));
}
BENCHMARK(BM_Physics_DiffDrive_PurePursuit)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Car (Gloin class) on vinyl, the chapter-6 U-curve, PurePursuit at 0.6 m/s.
static void BM_Physics_Car_PurePursuit(benchmark::State& state) {
  const auto sc = sim::scenarios::u_curve(sim::robots::gloin<Bicycle<S>>(), sim::robots::gloin_footprint<S>(true));
  PurePursuit<Bicycle<S>>::Params p;
  p.cruise.speed = 0.6;
  sim::Ground g;
  g.terrain = sim::Terrain::vinyl();
  drive(state, sc, "car", PurePursuit<Bicycle<S>>(sc.nominal, p), g);
}
BENCHMARK(BM_Physics_Car_PurePursuit)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Summit XL class over 5 cm bumps (height field), HBZ at 1 m/s on a line.
static void BM_Physics_SummitXL_Bumps(benchmark::State& state) {
  auto sc = sim::scenarios::reference<S>();
  sc.route = {shapes::line<S>(40.0).value()};
  sc.start = {0, 0, 0};
  sim::Ground g;
  g.bumps.height = 0.05;
  g.bumps.wavelength = 0.8;
  g.bumps.x_min = 1;
  g.bumps.x_max = 39;
  g.bumps.y_min = -3;
  g.bumps.y_max = 3;
  drive(state, sc, "summit_xl", hbz(sc, 1.0), g);
}
BENCHMARK(BM_Physics_SummitXL_Bumps)->Unit(benchmark::kMicrosecond)->UseRealTime();
