// SPDX-License-Identifier: MIT
// Minimal PBR loop (thesis eqs. 4.55-4.58) with its ICR EKF (eq. 4.56): the
// controller is told vinyl ICR parameters, the robot drives on grass; the
// EKF estimates the ICR online from the measured poses and tread speeds.
#include <cstdio>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/plant.hpp"

int main() {
  using namespace pathctl;
  const auto path = shapes::rounded_rectangle<double>(10.0, 6.0, 2.0).value();  // [m]
  const SkidSteer<double> told(IcrParams<double>::vinyl(), {3.0, 4.0});
  const SkidSteer<double> truth(IcrParams<double>::grass(), {3.0, 4.0});
  Pbr<SkidSteer<double>>::Params p;
  p.speed = 1.0;                    // [m/s]
  p.curvature_feedforward = true;   // removes the c / k1 offset on curves
  const Pbr<SkidSteer<double>> controller(told, p);
  Pbr<SkidSteer<double>>::State state;

  sim::PlantParams<SkidSteer<double>> pp;
  pp.truth = truth;
  pp.with_lag(0.1);
  auto plant = sim::Plant<SkidSteer<double>>::create(pp, truth.make_state({0, 0, 0}), 0.02).value();

  for (int k = 0; k < 5000; ++k) {
    auto obs = plant.observe();  // includes the measured tread speeds for the EKF
    const auto out = controller(obs, path, state);
    if (out.status == Status::goal_reached) {
      std::printf("PBR: goal after %.1f s; left ICR y: told %.3f m, true %.3f m, EKF %.3f m\n", plant.time(),
                  told.params().y_icr_l, truth.params().y_icr_l, state.ekf.x(4));
      return 0;
    }
    if (!is_operational(out.status)) break;
    plant.step(out.command);
  }
  std::printf("PBR: goal not reached\n");
  return 1;
}
