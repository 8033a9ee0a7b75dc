// SPDX-License-Identifier: MIT
// Minimal Stanley loop (thesis eq. 6.21) on an Ackermann car (Bicycle)
// along a sine road, closed on sim::Plant with steering lag and rate limit.
#include <cstdio>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/plant.hpp"

int main() {
  using namespace pathctl;
  const auto path = shapes::sine<double>(2.0, 30.0, 60.0).value();  // amplitude, wavelength, length [m]
  Bicycle<double>::Limits lim;
  lim.max_speed = 4.0;       // [m/s]
  lim.max_steer = 0.5;       // [rad]
  lim.max_steer_rate = 1.5;  // [rad/s]
  lim.max_accel = 2.0;       // [m/s^2]
  const Bicycle<double> car({1.5}, lim);  // wheelbase 1.5 m
  Stanley<Bicycle<double>>::Params p;
  p.cruise.speed = 3.0;  // [m/s]
  const Stanley<Bicycle<double>> controller(car, p);
  Stanley<Bicycle<double>>::State state;

  sim::PlantParams<Bicycle<double>> pp;
  pp.truth = car;
  pp.tau = {0.2, 0.1};  // speed and steering lag [s]
  auto plant = sim::Plant<Bicycle<double>>::create(pp, car.make_state({0, 0.5, 0}), 0.02).value();

  for (int k = 0; k < 5000; ++k) {
    const auto out = controller(plant.observe(), path, state);
    if (out.status == Status::goal_reached) {
      std::printf("Stanley: goal after %.1f s\n", plant.time());
      return 0;
    }
    if (!is_operational(out.status)) break;
    plant.step(out.command);
  }
  std::printf("Stanley: goal not reached\n");
  return 1;
}
