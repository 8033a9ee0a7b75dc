// SPDX-License-Identifier: MIT
// Benchmarks of the skid-steer suite: one step of Hbz, HbzDynamic,
// HbzFollow, Slpinl and Pbr (with its EKF update) while driving the
// reference lemniscate on the nominal model, and IcrEkf predict + update.
#include <benchmark/benchmark.h>

#include "build_note.hpp"

#include "baseline.hpp"
#include "pathctl/pathctl.hpp"

using namespace pathctl;

BENCHMARK(BM_BaselineKernel);

namespace {
const Polyline<double>& lemniscate_path() {
  static const Polyline<double> p = shapes::lemniscate<double>(22.15, 50).value();
  return p;
}
}  // namespace

template <class Controller>
static void run_steps(benchmark::State& state, const Controller& c) {
  const SkidSteer<double> m = presets::lab<SkidSteer<double>>();
  const auto& path = lemniscate_path();
  typename Controller::State st;
  auto x = m.make_state({0.05, -0.05, -0.75});
  // The encoders and the body twist measure the treads applied during the
  // last period (the plant follows the command exactly), so that an
  // estimator (Pbr's EKF) sees the robot it drives and learns its ICRs.
  TreadSpeeds<double> applied{0.0, 0.0};
  for (auto _ : state) {
    Observation<double> o;
    o.dt = 0.02;  // [s]
    o.pose = x.pose;
    o.twist = m.body_twist(x, applied);
    o.wheels = {true, applied.left, applied.right};
    o.target = {true, {x.pose.x + 2.0, x.pose.y, x.pose.theta}, 1.0};
    const auto out = c(o, path, st);
    benchmark::DoNotOptimize(out);
    x = m.integrate(x, out.command, o.dt);
    applied = out.command;
    if (out.status == Status::goal_reached || !is_operational(out.status)) {
      st = {};
      x = m.make_state({0.05, -0.05, -0.75});
      applied = {0.0, 0.0};
    }
  }
}

static void BM_HbzStep(benchmark::State& s) { run_steps(s, Hbz<SkidSteer<double>>(presets::lab<SkidSteer<double>>())); }
static void BM_HbzDynamicStep(benchmark::State& s) { run_steps(s, HbzDynamic<SkidSteer<double>>(presets::lab<SkidSteer<double>>())); }
static void BM_SlpinlStep(benchmark::State& s) { run_steps(s, Slpinl<SkidSteer<double>>(presets::lab<SkidSteer<double>>())); }
static void BM_PbrStepWithEkf(benchmark::State& s) { run_steps(s, Pbr<SkidSteer<double>>(presets::lab<SkidSteer<double>>())); }
BENCHMARK(BM_HbzStep);
BENCHMARK(BM_HbzDynamicStep);
BENCHMARK(BM_SlpinlStep);
BENCHMARK(BM_PbrStepWithEkf);

// HbzFollow needs the target ahead on the path: the robot follows a
// target placed 3.5 m ahead along the path.
static void BM_HbzFollowStep(benchmark::State& state) {
  const SkidSteer<double> m = presets::lab<SkidSteer<double>>();
  const auto& path = lemniscate_path();
  const HbzFollow<SkidSteer<double>> c(presets::lab<SkidSteer<double>>());
  HbzFollow<SkidSteer<double>>::State st;
  auto x = m.make_state({0.05, -0.05, -0.75});
  double s_t = 3.5;
  for (auto _ : state) {
    Observation<double> o;
    o.dt = 0.02;  // [s]
    o.pose = x.pose;
    const auto q = path.at(s_t);
    o.target = {true, {q.x, q.y, q.theta}, 1.0};
    const auto out = c(o, path, st);
    benchmark::DoNotOptimize(out);
    x = m.integrate(x, out.command, o.dt);
    s_t += 0.02;
    if (s_t > path.length() - 1) {
      st = {};
      s_t = 3.5;
      x = m.make_state({0.05, -0.05, -0.75});
    }
  }
}
BENCHMARK(BM_HbzFollowStep);

static void BM_IcrEkfPredictUpdate(benchmark::State& state) {
  const IcrEkf<double> ekf;
  auto st = ekf.init({0, 0, 0});
  double t = 0;
  for (auto _ : state) {
    const TreadSpeeds<double> tr{1.0 + 0.3 * std::sin(t), 1.0 + 0.3 * std::cos(t)};
    ekf.predict(st, tr, 0.02);
    const Pose2<double> z{st.x(0) + 0.001, st.x(1) - 0.001, st.x(2)};
    benchmark::DoNotOptimize(ekf.update(st, z));
    t += 0.01;
  }
}
BENCHMARK(BM_IcrEkfPredictUpdate);
