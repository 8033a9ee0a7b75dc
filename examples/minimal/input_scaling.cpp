// SPDX-License-Identifier: MIT
// Minimal input-scaling loop (thesis eqs. 6.1-6.17, chained form) on an
// Ackermann car around a U-curve, closed on sim::Plant with steering lag.
#include <cstdio>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/plant.hpp"

int main() {
  using namespace pathctl;
  const auto path = shapes::u_curve<double>(10.0, 4.0).value();  // straights 10 m, radius 4 m
  Bicycle<double>::Limits lim;
  lim.max_speed = 2.0;       // [m/s]
  lim.max_steer = 0.6;       // [rad]
  lim.max_steer_rate = 1.5;  // [rad/s]
  lim.max_accel = 2.0;       // [m/s^2]
  const Bicycle<double> car({1.0}, lim);
  InputScaling<Bicycle<double>>::Params p;
  p.cruise.speed = 1.5;  // [m/s]
  const InputScaling<Bicycle<double>> controller(car, p);
  InputScaling<Bicycle<double>>::State state;

  sim::PlantParams<Bicycle<double>> pp;
  pp.truth = car;
  pp.tau = {0.1, 0.05};
  auto plant = sim::Plant<Bicycle<double>>::create(pp, car.make_state({0, 0.3, 0.1}), 0.02).value();

  for (int k = 0; k < 5000; ++k) {
    const auto out = controller(plant.observe(), path, state);
    if (out.status == Status::goal_reached) {
      std::printf("InputScaling: goal after %.1f s\n", plant.time());
      return 0;
    }
    if (!is_operational(out.status)) break;
    plant.step(out.command);
  }
  std::printf("InputScaling: goal not reached\n");
  return 1;
}
