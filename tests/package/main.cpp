// SPDX-License-Identifier: MIT
// A small control loop against the installed pathctl package: pure pursuit
// drives an Ackermann robot once around a lemniscate. Exit code 0 when the
// goal is reached with a small error.
#include <pathctl/pathctl.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace pathctl;
  auto path = shapes::lemniscate<double>(22.15);
  if (!path) {
    std::printf("path: %s\n", path.message().c_str());
    return 1;
  }
  const Bicycle<double> robot = presets::gloin<Bicycle<double>>();
  const PurePursuit<Bicycle<double>> controller(robot, {});
  PurePursuit<Bicycle<double>>::State state;
  auto x = robot.make_state({0.2, -0.1, -0.6});
  double max_error = 0.0;
  for (int k = 0; k < 5000; ++k) {
    Observation<double> obs;
    obs.dt = 0.02;  // [s]
    obs.pose = x.pose;
    obs.steering = x.steer;
    const auto out = controller(obs, *path, state);
    if (out.status == Status::goal_reached) {
      std::printf("pathctl %s: goal reached after %d steps, max |e| %.3f m\n", version(), k, max_error);
      return max_error < 0.3 ? 0 : 1;
    }
    if (k > 100) max_error = std::fmax(max_error, std::fabs(out.diag.y_e));
    x = robot.integrate(x, out.command, obs.dt);
  }
  std::printf("goal not reached\n");
  return 1;
}
