// SPDX-License-Identifier: MIT
// Minimal omnidirectional loop: OrthExp (thesis eqs. 3.1-3.11) with the
// heuristic speed of eq. 3.10 drives a lemniscate while the robot keeps
// looking at a fixed point; then Ofc (sec. 6.4.5) in path mode on the same
// course.
#include <cstdio>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/plant.hpp"

template <class C>
int drive(const char* name, const C& controller, const pathctl::Omni<double>& robot,
          const pathctl::Polyline<double>& path) {
  using namespace pathctl;
  typename C::State state;
  sim::PlantParams<Omni<double>> pp;
  pp.truth = robot;
  pp.with_lag(0.1);
  auto plant = sim::Plant<Omni<double>>::create(pp, robot.make_state({0, 0.2, 0}), 0.02).value();
  for (int k = 0; k < 8000; ++k) {
    const auto out = controller(plant.observe(), path, state);
    if (out.status == Status::goal_reached) {
      std::printf("%s: goal after %.1f s\n", name, plant.time());
      return 0;
    }
    if (!is_operational(out.status)) break;
    plant.step(out.command);
  }
  std::printf("%s: goal not reached\n", name);
  return 1;
}

int main() {
  using namespace pathctl;
  const auto path = shapes::lemniscate<double>(20.0).value();
  const Omni<double> robot({}, {2.0, 3.0, 3.0});  // 2 m/s, 3 rad/s, 3 m/s^2
  OrthExp<Omni<double>>::Params op;
  op.cruise.speed = 1.0;
  op.heading_mode = HeadingMode::look_at;
  op.look_at = {0, 3};  // keep the camera on this point [m]
  const auto orth = with_speed_policy(OrthExp<Omni<double>>(robot, op), HeuristicSpeed<double>{});
  Ofc<Omni<double>>::Params fp;
  fp.mode = Ofc<Omni<double>>::Mode::path;
  fp.cruise.speed = 0.8;
  return drive("OrthExp + eq. 3.10", orth, robot, path) | drive("Ofc (path mode)", Ofc<Omni<double>>(robot, fp), robot, path);
}
