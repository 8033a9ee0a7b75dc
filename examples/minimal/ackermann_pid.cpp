// SPDX-License-Identifier: MIT
// Minimal AckermannPid loop (thesis eq. 6.22): a PID on the weighted front
// and rear axle errors, with a dead-time prediction matching the plant's
// two periods of command delay.
#include <cstdio>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/plant.hpp"

int main() {
  using namespace pathctl;
  const auto path = shapes::oval<double>(15.0, 5.0).value();
  Bicycle<double>::Limits lim;
  lim.max_speed = 3.0;       // [m/s]
  lim.max_steer = 0.5;       // [rad]
  lim.max_steer_rate = 1.5;  // [rad/s]
  lim.max_accel = 2.0;       // [m/s^2]
  const Bicycle<double> car({1.2}, lim);
  AckermannPid<Bicycle<double>>::Params p;
  p.cruise.speed = 2.0;  // [m/s]
  p.dead_time = 0.04;    // two periods of 0.02 s [s]
  const AckermannPid<Bicycle<double>> controller(car, p);
  AckermannPid<Bicycle<double>>::State state;

  sim::PlantParams<Bicycle<double>> pp;
  pp.truth = car;
  pp.delay_periods = 2;
  auto plant = sim::Plant<Bicycle<double>>::create(pp, car.make_state({0, -0.4, 0}), 0.02).value();

  for (int k = 0; k < 5000; ++k) {
    const auto out = controller(plant.observe(), path, state);
    if (out.status == Status::goal_reached) {
      std::printf("AckermannPid: goal after %.1f s\n", plant.time());
      return 0;
    }
    if (!is_operational(out.status)) break;
    plant.step(out.command);
  }
  std::printf("AckermannPid: goal not reached\n");
  return 1;
}
