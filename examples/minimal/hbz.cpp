// SPDX-License-Identifier: MIT
// Minimal HBZ loop (thesis ch. 4, eq. 4.15): a Summit-XL-class skid-steer
// robot on grass follows a figure eight at up to 2 m/s, closed on sim::Plant
// with 0.1 s tread lag and one period of command delay. Exit code 0 when the
// goal is reached.
#include <cstdio>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/plant.hpp"

int main() {
  using namespace pathctl;
  const auto path = shapes::lemniscate<double>(30.0).value();  // 30 m lap [m]
  const SkidSteer<double> robot(IcrParams<double>::grass(), {3.0, 4.0});  // tread limit 3 m/s, 4 m/s^2
  Hbz<SkidSteer<double>>::Params p;
  p.v_max = 2.0;  // [m/s]
  const Hbz<SkidSteer<double>> controller(robot, p);
  Hbz<SkidSteer<double>>::State state;  // caller-owned

  sim::PlantParams<SkidSteer<double>> pp;
  pp.truth = robot;
  pp.with_lag(0.1).delay_periods = 1;
  auto plant = sim::Plant<SkidSteer<double>>::create(pp, robot.make_state({0, 0, 0}), 0.02).value();

  double max_err = 0;
  for (int k = 0; k < 5000; ++k) {  // 50 Hz, at most 100 s
    const auto out = controller(plant.observe(), path, state);
    if (out.status == Status::goal_reached) {
      std::printf("HBZ: goal after %.1f s, max |y_e| %.3f m\n", plant.time(), max_err);
      return 0;
    }
    if (!is_operational(out.status)) break;
    if (k > 100) max_err = std::max(max_err, std::abs(out.diag.y_e));
    plant.step(out.command);
  }
  std::printf("HBZ: goal not reached\n");
  return 1;
}
