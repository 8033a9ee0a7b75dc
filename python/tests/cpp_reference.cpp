// SPDX-License-Identifier: MIT
// The C++ side of the Python bindings' round-trip test and timing script:
// runs HBZ (defaults, v_max 1 m/s) on the reference scenario and prints its
// metrics and a checksum of the trace at full precision, then (with
// --time N) the wall time of N such runs without a trace, per run [s].
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/sim.hpp"

int main(int argc, char** argv) {
  using namespace pathctl;
  using Skid = SkidSteer<double>;
  const auto sc = sim::scenarios::reference<double>();
  Hbz<Skid>::Params p;
  p.v_max = 1.0;
  const Hbz<Skid> law(sc.nominal, p);
  auto once = [&](bool trace) {
    auto plant = sc.make_plant();
    auto cfg = sc.run_config();
    cfg.record_trace = trace;
    return sim::run(law, plant.value(), sc.route, cfg);
  };
  const auto r = once(true);
  double sum_x = 0, sum_e = 0, sum_cmd = 0;
  for (const auto& row : r.trace) {
    sum_x += row.true_pose.x + row.true_pose.y;
    sum_e += row.error;
    sum_cmd += row.command[0] - row.command[1];
  }
  std::printf("{\"mean_abs_error\": %.17g, \"max_abs_error\": %.17g, \"mean_speed\": %.17g, \"time\": %.17g, "
              "\"completed\": %s, \"steps\": %zu, \"sum_xy\": %.17g, \"sum_error\": %.17g, \"sum_cmd\": %.17g",
              r.metrics.mean_abs_error, r.metrics.max_abs_error, r.metrics.mean_speed, r.metrics.time,
              r.metrics.completed ? "true" : "false", r.trace.size(), sum_x, sum_e, sum_cmd);
  if (argc == 3 && std::strcmp(argv[1], "--time") == 0) {
    const int n = std::atoi(argv[2]);
    const auto t0 = std::chrono::steady_clock::now();
    double sink = 0;
    for (int i = 0; i < n; ++i) sink += once(false).metrics.mean_abs_error;
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf(", \"seconds_per_run\": %.6g, \"sink\": %.3g", dt / n, sink);
  }
  std::printf("}\n");
  return 0;
}
