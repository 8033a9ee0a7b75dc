// SPDX-License-Identifier: MIT
// The "Measured behaviour" table of docs/pure-pursuit.md: PurePursuit on
// every model, two laps of the 22.15 m lemniscate at 1 m/s, 50 Hz, start
// pose (0.4 m, -0.3 m, -0.3 rad) (the path starts at the origin), ideal actuators
// (the nominal model integrated exactly). Prints a Markdown table.
#include <cmath>
#include <cstdio>

#include "pathctl/pathctl.hpp"

namespace {
template <class Model>
void row(const char* name, const Model& m, const pathctl::Polyline<double>& path) {
  using namespace pathctl;
  typename PurePursuit<Model>::Params p;
  p.cruise.speed = 1.0;
  const PurePursuit<Model> c(m, p);
  typename PurePursuit<Model>::State st;
  auto x = m.make_state({0.4, -0.3, -0.3});  // the path starts at the origin
  double sum = 0, max_e = 0;
  long n = 0;
  bool goal = false;
  typename Model::Command last = m.stop(x);
  for (int k = 0; k < 20000; ++k) {
    Observation<double> o;
    o.pose = x.pose;
    o.twist = m.body_twist(x, last);  // the motion of the command being executed
    o.steering = steering_of(x);
    o.dt = 0.02;
    const auto out = c(o, path, st);
    if (out.status == Status::goal_reached) {
      goal = true;
      break;
    }
    sum += std::abs(out.diag.y_e);
    max_e = std::max(max_e, std::abs(out.diag.y_e));
    ++n;
    x = m.integrate(x, out.command, 0.02);
    last = out.command;
  }
  std::printf("| %s | %.3f | %.3f | %s |\n", name, n ? sum / double(n) : 0.0, max_e, goal ? "yes" : "no");
}
}  // namespace

int main() {
  using namespace pathctl;
  const auto path = shapes::lemniscate<double>(22.15, 2).value();
  std::printf("| model | mean \\|e\\| [m] | max \\|e\\| [m] (incl. start) | goal |\n|---|---|---|---|\n");
  row("unicycle", presets::lab<Unicycle<double>>(), path);
  row("skid_steer (grass ICR)", presets::lab<SkidSteer<double>>(), path);
  row("bicycle", presets::lab<Bicycle<double>>(), path);
  row("bi_steer", presets::lab<BiSteer<double>>(), path);
  row("omni", presets::lab<Omni<double>>(), path);
  return 0;
}
