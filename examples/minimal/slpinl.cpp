// SPDX-License-Identifier: MIT
// Minimal SLPINL loop (thesis eqs. 4.51-4.54) on a differential-drive
// robot (Unicycle) around an oval, closed on sim::Plant with 0.1 s lag.
#include <cstdio>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/plant.hpp"

int main() {
  using namespace pathctl;
  const auto path = shapes::oval<double>(8.0, 3.0).value();  // straights 8 m, radius 3 m
  Unicycle<double>::Limits lim;
  lim.max_speed = 1.0;        // [m/s]
  lim.max_omega = 2.5;        // [rad/s]
  lim.max_wheel_speed = 2.0;  // [m/s]
  lim.max_accel = 2.0;        // [m/s^2]
  const Unicycle<double> robot({0.5}, lim);  // track 0.5 m
  Slpinl<Unicycle<double>>::Params p;
  p.v_max = 0.8;  // [m/s]
  const Slpinl<Unicycle<double>> controller(robot, p);
  Slpinl<Unicycle<double>>::State state;

  sim::PlantParams<Unicycle<double>> pp;
  pp.truth = robot;
  pp.with_lag(0.1);
  auto plant = sim::Plant<Unicycle<double>>::create(pp, robot.make_state({0, -0.3, 0}), 0.02).value();

  for (int k = 0; k < 5000; ++k) {
    const auto out = controller(plant.observe(), path, state);
    if (out.status == Status::goal_reached) {
      std::printf("SLPINL: goal after %.1f s\n", plant.time());
      return 0;
    }
    if (!is_operational(out.status)) break;
    plant.step(out.command);
  }
  std::printf("SLPINL: goal not reached\n");
  return 1;
}
