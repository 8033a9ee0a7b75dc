// SPDX-License-Identifier: MIT
// The physics component of the installed package: the vehicle file is found
// under the install prefix (share/pathctl/mujoco), HBZ drives the physics
// Summit XL class through the reference lemniscate and completes it.
#include <cstdio>
#include <string>

#include <pathctl/pathctl.hpp>
#include <pathctl/sim/mujoco_plant.hpp>

int main() {
  using namespace pathctl;
  const auto sc = sim::scenarios::reference<double>();
  const std::string file = sim::vehicle_file("summit_xl");
  auto plant = sim::physics_plant(sc, file);
  if (!plant) {
    std::printf("physics plant: %s\n", plant.message().c_str());
    return 1;
  }
  Hbz<SkidSteer<double>>::Params p;
  p.v_max = 1.0;
  p.max_omega = sc.max_omega;
  auto cfg = sc.run_config();
  cfg.record_trace = false;
  const auto r = sim::run(Hbz<SkidSteer<double>>(sc.nominal, p), plant.value(), sc.route, cfg);
  std::printf("installed physics plant (%s): completed %d, mean |e| %.3f m\n", file.c_str(), int(r.metrics.completed),
              r.metrics.mean_abs_error);
  return r.metrics.completed ? 0 : 1;
}
