// SPDX-License-Identifier: MIT
// Minimal local planner + follower (thesis ch. 5, eq. 5.1): the planner
// replans a short local path around boxes on a straight global path at
// 5 Hz, HBZ follows it at 50 Hz. The obstacle points would come from a
// laser scan; here they are the boxes' outlines.
#include <cmath>
#include <cstdio>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/plant.hpp"

int main() {
  using namespace pathctl;
  const auto path = shapes::line<double>(25.0).value();
  const SkidSteer<double> robot(IcrParams<double>::grass(), {3.0, 4.0});
  ObstacleSet<double> obstacles;
  obstacles.reserve(400);
  for (double cx : {6.0, 13.0, 19.0}) {  // 0.6 m boxes on or near the path
    const double cy = cx == 13.0 ? 0.5 : -0.2;
    for (int k = 0; k < 100; ++k) obstacles.add({cx + 0.3 * std::cos(0.0628 * k), cy + 0.3 * std::sin(0.0628 * k)});
  }
  obstacles.build();

  LocalPlanner<SkidSteer<double>>::Params lp;
  lp.footprint.length = 0.7;  // [m]
  lp.footprint.width = 0.6;   // [m]
  Hbz<SkidSteer<double>>::Params hp;
  hp.v_max = 1.5;
  using Controller = PlannedFollower<LocalPlanner<SkidSteer<double>>, Hbz<SkidSteer<double>>>;
  const Controller controller(LocalPlanner<SkidSteer<double>>(lp, robot), Hbz<SkidSteer<double>>(robot, hp));
  Controller::State state;
  controller.reserve(state);  // the one allocating call

  sim::PlantParams<SkidSteer<double>> pp;
  pp.truth = robot;
  pp.with_lag(0.1);
  auto plant = sim::Plant<SkidSteer<double>>::create(pp, robot.make_state({0, 0, 0}), 0.02).value();
  double clearance = 1e9;
  for (int k = 0; k < 5000; ++k) {
    auto obs = plant.observe();
    obs.obstacles = &obstacles;
    const auto out = controller(obs, path, state);
    if (out.status == Status::goal_reached) {
      std::printf("planner + HBZ: goal after %.1f s, closest obstacle point %.2f m\n", plant.time(), clearance);
      return clearance > 0.3 ? 0 : 1;
    }
    if (!is_operational(out.status)) break;
    plant.step(out.command);
    clearance = std::min(clearance, obstacles.distance(plant.true_state().pose.position()));
  }
  std::printf("planner + HBZ: goal not reached\n");
  return 1;
}
