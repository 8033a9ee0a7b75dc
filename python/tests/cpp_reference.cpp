// SPDX-License-Identifier: MIT
// The C++ side of the Python bindings' round-trip tests and of
// bench/python_run.py: the same inputs as the tests give the bindings,
// computed by the library directly, printed at full precision (%.17g).
//
//   pathctl_py_reference run <trace.csv> [--time N]
//       HBZ (v_max 0.5 m/s) on the reference lemniscate for 200 s: exactly
//       10,000 control steps (50 Hz, a timeout). Writes the whole trace;
//       prints the metrics as JSON and, with --time, the wall time of N such
//       runs without a trace [s per run].
//   pathctl_py_reference fit       fit_icr on the simulated calibration log (Summit XL, grass, 3 min, seed 1)
//   pathctl_py_reference project   windowed projection of 500 points along a spiral onto a 2-lap lemniscate
//   pathctl_py_reference tune      the tuner: Stanley on the Gloin's U-curve at 0.6 m/s, 6 evaluations, seed 3
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/calibration.hpp"
#include "pathctl/sim/sim.hpp"
#ifdef PATHCTL_HAVE_TUNE
#include "pathctl/tune/laws.hpp"
#include "pathctl/tune/tune.hpp"
#endif

namespace {

using namespace pathctl;
using Skid = SkidSteer<double>;

/// The scenario of `run`: the reference scenario cut at 200 s (built once,
/// as the Python side builds it once).
const sim::Scenario<Skid>& reference_scenario() {
  static const sim::Scenario<Skid> sc = [] {
    auto s = sim::scenarios::reference<double>();
    s.max_time = 200.0;
    return s;
  }();
  return sc;
}

/// The run of `run`: HBZ at 0.5 m/s on reference_scenario(), a fresh plant.
sim::RunResult<double> reference_run(bool trace) {
  const auto& sc = reference_scenario();
  Hbz<Skid>::Params p;
  p.v_max = 0.5;
  const Hbz<Skid> law(sc.nominal, p);
  auto plant = sc.make_plant();
  auto cfg = sc.run_config();
  cfg.record_trace = trace;
  return sim::run(law, plant.value(), sc.route, cfg);
}

int run(int argc, char** argv) {
  const auto r = reference_run(true);
  std::FILE* f = std::fopen(argv[2], "w");
  if (!f) return 2;
  std::fprintf(f, "t,x,y,theta,x_meas,y_meas,theta_meas,v_left,v_right,v_cmd,omega_cmd,speed,s,progress,error,"
                  "theta_e,lyapunov,clearance,subpath,status\n");
  for (const auto& row : r.trace) {
    const double v[] = {row.t, row.true_pose.x, row.true_pose.y, row.true_pose.theta, row.measured_pose.x,
                        row.measured_pose.y, row.measured_pose.theta, row.command[0], row.command[1], row.v_cmd,
                        row.omega_cmd, row.speed, row.s, row.progress, row.error, row.theta_e, row.lyapunov,
                        row.clearance};
    for (double x : v) std::fprintf(f, "%.17g,", x);
    std::fprintf(f, "%d,%d\n", row.subpath, static_cast<int>(row.status));
  }
  std::fclose(f);
  const auto& m = r.metrics;
  std::printf("{\"mean_abs_error\": %.17g, \"max_abs_error\": %.17g, \"mean_speed\": %.17g, \"time\": %.17g, "
              "\"completed\": %s, \"steps\": %zu, \"stop_reason\": \"%s\"",
              m.mean_abs_error, m.max_abs_error, m.mean_speed, m.time, m.completed ? "true" : "false",
              r.trace.size(), m.stop_reason.c_str());
  if (argc == 5 && std::strcmp(argv[3], "--time") == 0) {
    const int n = std::atoi(argv[4]);
    const auto t0 = std::chrono::steady_clock::now();
    double sink = 0;
    for (int i = 0; i < n; ++i) sink += reference_run(false).metrics.mean_abs_error;
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf(", \"seconds_per_run\": %.6g, \"sink\": %.3g", dt / n, sink);
  }
  std::printf("}\n");
  return 0;
}

int fit() {
  const auto log = sim::simulated_calibration_log(presets::summit_xl(IcrParams<double>::grass()), false, 3.0, 1);
  const auto r = fit_icr(log);
  if (!r) return 3;
  const auto& p = r->params;
  std::printf("{\"x_icr\": %.17g, \"y_icr_l\": %.17g, \"y_icr_r\": %.17g, \"alpha_l\": %.17g, \"alpha_r\": %.17g, "
              "\"rms_position\": %.17g, \"samples\": %d, \"log_samples\": %zu, \"log_sum_x\": %.17g}\n",
              p.x_icr, p.y_icr_l, p.y_icr_r, p.alpha_l, p.alpha_r, r->rms_position, r->samples, log.size(),
              [&] {
                double s = 0;
                for (const auto& q : log) s += q.pose.x;
                return s;
              }());
  return 0;
}

int project() {
  const auto path = shapes::lemniscate<double>(22.15, 2).value();
  ProjectionHint<double> hint;
  std::printf("{\"s\": [");
  std::string lateral;
  char buf[40];
  for (int i = 0; i < 500; ++i) {
    const double a = 0.05 * i, r = 0.5 + 0.01 * i;
    const auto pr = path.project({r * std::cos(a), r * std::sin(a)}, hint);
    std::printf("%s%.17g", i ? ", " : "", pr.s);
    std::snprintf(buf, sizeof buf, "%s%.17g", i ? ", " : "", pr.lateral);
    lateral += buf;
  }
  std::printf("], \"lateral\": [%s]}\n", lateral.c_str());
  return 0;
}

int tune_case() {
#ifdef PATHCTL_HAVE_TUNE
  using Car = Bicycle<double>;
  const auto sc = sim::scenarios::u_curve(presets::gloin<Car>(), sim::robots::gloin_footprint<double>(true));
  const auto law = tune::laws::stanley<Car>();
  tune::Options opt;
  opt.max_evaluations = 6;
  opt.seed = 3;
  opt.threads = 1;
  const auto r = tune::tune(law, {tune::Case<Car>{sc, 0.6}}, tune::Objective{}, opt);
  std::printf("{\"gains\": [");
  for (std::size_t i = 0; i < r.gains.size(); ++i) std::printf("%s%.17g", i ? ", " : "", r.gains[i]);
  std::printf("], \"cost\": %.17g, \"evaluations\": %d}\n", r.best.cost, r.evaluations);
  return 0;
#else
  std::printf("{}\n");
  return 0;
#endif
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 3 && std::strcmp(argv[1], "run") == 0) return run(argc, argv);
  if (argc == 2 && std::strcmp(argv[1], "fit") == 0) return fit();
  if (argc == 2 && std::strcmp(argv[1], "project") == 0) return project();
  if (argc == 2 && std::strcmp(argv[1], "tune") == 0) return tune_case();
  std::fprintf(stderr, "usage: pathctl_py_reference run <trace.csv> [--time N] | fit | project | tune\n");
  return 1;
}
