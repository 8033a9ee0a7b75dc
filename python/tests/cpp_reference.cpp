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
//   pathctl_py_reference params <file.json>
//       reads a law's Params exported by pathctl.tune_robot with the C++
//       reader (pathctl/tune/params_json.hpp) and prints them back as JSON
//       (params_to_json); a bad file: the reader's message, exit status 2
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/calibration.hpp"
#include "pathctl/sim/sim.hpp"
#include "pathctl/tune/params_json.hpp"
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
  tune::TuneOptions opt;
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

// One law for one model: read `path`, print it back.
template <class Law>
int echo_params(const std::string& path) {
  typename Law::Params p;
  const tune::ParamsRead r = tune::load_params<Law>(path, p);
  if (!r.ok()) {
    std::fprintf(stderr, "%s\n", r.message.c_str());
    return 2;
  }
  std::fputs(tune::params_to_json<Law>(p).c_str(), stdout);
  return 0;
}

// The family and model named in the file pick the C++ type to read it as.
int params(const std::string& path) {
  tune::JsonValue doc;
  std::string error;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  std::string text;
  if (f != nullptr) {
    char buf[4096];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
    std::fclose(f);
  }
  const tune::JsonValue* fam = tune::parse_json(text, doc, error) ? doc.find("family") : nullptr;
  const tune::JsonValue* mod = fam ? doc.find("model") : nullptr;
  const std::string k = fam && mod ? fam->string + "/" + mod->string : "";
  using Uni = Unicycle<double>;
  using Car = Bicycle<double>;
  if (k == "Hbz/skid_steer") return echo_params<Hbz<Skid>>(path);
  if (k == "Slpinl/skid_steer") return echo_params<Slpinl<Skid>>(path);
  if (k == "Pbr/skid_steer") return echo_params<Pbr<Skid>>(path);
  if (k == "PurePursuit/skid_steer") return echo_params<PurePursuit<Skid>>(path);
  if (k == "Slpinl/unicycle") return echo_params<Slpinl<Uni>>(path);
  if (k == "InputScaling/unicycle") return echo_params<InputScaling<Uni>>(path);
  if (k == "OrthExp/unicycle") return echo_params<OrthExp<Uni>>(path);
  if (k == "PurePursuit/unicycle") return echo_params<PurePursuit<Uni>>(path);
  if (k == "PurePursuit/bicycle") return echo_params<PurePursuit<Car>>(path);
  if (k == "Stanley/bicycle") return echo_params<Stanley<Car>>(path);
  if (k == "InputScaling/bicycle") return echo_params<InputScaling<Car>>(path);
  if (k == "AckermannPid/bicycle") return echo_params<AckermannPid<Car>>(path);
  if (k == "OrthExp/bicycle") return echo_params<OrthExp<Car>>(path);
  std::fprintf(stderr, "%s: no family/model pair this program reads (%s)\n", path.c_str(), k.c_str());
  return 2;
}

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "params") == 0) return params(argv[2]);
  if (argc >= 3 && std::strcmp(argv[1], "run") == 0) return run(argc, argv);
  if (argc == 2 && std::strcmp(argv[1], "fit") == 0) return fit();
  if (argc == 2 && std::strcmp(argv[1], "project") == 0) return project();
  if (argc == 2 && std::strcmp(argv[1], "tune") == 0) return tune_case();
  std::fprintf(stderr, "usage: pathctl_py_reference run <trace.csv> [--time N] | fit | project | tune | params <file.json>\n");
  return 1;
}
