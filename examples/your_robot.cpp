// SPDX-License-Identifier: MIT
// The figures of docs/your-robot.md: what a skid-steer robot's spec sheet
// gets wrong and what smoothing raw waypoints buys. A Husky-class robot
// (geometric track 0.555 m; on grass its treads behave like a track of
// about 1.7 x that, with the ICR 3 cm ahead and 10 % tread slip: the
// simulated truth) runs HBZ at 1 m/s on sim::Plant (0.1 s tread lag, one
// period of delay), told (a) the geometric track, (b) the track times the
// vendor's odometry factor 1.7, (c) the true ICR parameters. Then the same
// robot on a 12 x 8 m rectangle given only by corner waypoints, driven
// (d) on the raw polyline and (e) on smooth_path of the same waypoints.
// Prints a Markdown table (mean and max |y_e| after the first 2 m).
#include <cmath>
#include <cstdio>
#include <vector>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/plant.hpp"

namespace {
using namespace pathctl;

struct Figures {
  double mean{0}, max{0};
  bool goal{false};
};

Figures drive(const SkidSteer<double>& told, const SkidSteer<double>& truth, const Polyline<double>& path) {
  Hbz<SkidSteer<double>>::Params p;
  p.v_max = 1.0;
  const Hbz<SkidSteer<double>> c(told, p);
  Hbz<SkidSteer<double>>::State st;
  sim::PlantParams<SkidSteer<double>> pp;
  pp.truth = truth;
  pp.with_lag(0.1).delay_periods = 1;
  const auto q = path.at(0.0);
  auto plant = sim::Plant<SkidSteer<double>>::create(pp, truth.make_state({q.x, q.y, q.theta}), 0.02).value();
  Figures f;
  long n = 0;
  for (int k = 0; k < 20000; ++k) {
    const auto out = c(plant.observe(), path, st);
    if (out.status == Status::goal_reached) {
      f.goal = true;
      break;
    }
    if (!is_operational(out.status)) break;
    if (out.diag.s > 2.0) {
      f.mean += std::abs(out.diag.y_e);
      f.max = std::max(f.max, std::abs(out.diag.y_e));
      ++n;
    }
    plant.step(out.command);
  }
  if (n) f.mean /= double(n);
  return f;
}

void row(const char* what, const Figures& f) {
  std::printf("| %s | %.3f | %.3f | %s |\n", what, f.mean, f.max, f.goal ? "yes" : "no");
}
}  // namespace

int main() {
  const double track = 0.555;                                          // geometric track [m]
  const IcrParams<double> truth_icr{0.03, 0.47, -0.47, 0.9, 0.9};     // the simulated grass truth
  const SkidSteer<double>::Limits lim{1.5, 3.0};                       // tread limit [m/s], accel [m/s^2]
  const SkidSteer<double> truth(truth_icr, lim);
  const auto lem = shapes::lemniscate<double>(30.0, 2).value();
  std::printf("| HBZ at 1 m/s, told | mean \\|y_e\\| [m] | max \\|y_e\\| [m] | goal |\n|---|---|---|---|\n");
  row("(a) geometric track 0.555 m", drive(SkidSteer<double>(IcrParams<double>::differential(track), lim), truth, lem));
  row("(b) track x odometry factor 1.7", drive(SkidSteer<double>(IcrParams<double>::differential(1.7 * track), lim), truth, lem));
  row("(c) the true ICR parameters", drive(truth, truth, lem));
  const std::vector<Vec2<double>> corners{{0, 0}, {12, 0}, {12, 8}, {0, 8}, {0, 0.5}};
  row("(d) raw corner waypoints (true ICR)", drive(truth, truth, Polyline<double>::create(corners).value()));
  row("(e) smooth_path of the same waypoints", drive(truth, truth, smooth_path<double>(corners, 0.05).value()));
  return 0;
}
