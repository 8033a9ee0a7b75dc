// SPDX-License-Identifier: MIT
// pathctl - named robots: the vehicles of the thesis with their parameters
// and limits, so that code can name the robot it means instead of relying
// on a model's default Params and Limits. Firmware-safe (no allocation).
// The simulator's scenarios use them (sim::robots).
#pragma once

#include "pathctl/model/bicycle.hpp"
#include "pathctl/model/omni.hpp"
#include "pathctl/model/skid_steer.hpp"
#include "pathctl/model/unicycle.hpp"

namespace pathctl {
namespace presets {

/// Robotnik Summit XL (section 4.9.1): skid-steered, 50 kg, tread limit
/// 3 m/s (the thesis: "can theoretically reach 3 m/s ... practical maximum
/// 2.5 m/s"), on the terrain whose ICR parameters are given
/// (IcrParams::grass(), vinyl(), macadam(), gravel(), corridor(); eqs.
/// 4.59-4.61). Tread acceleration limit 4 m/s^2 (chosen: 2.5 m/s in 0.6 s).
template <class S>
SkidSteer<S> summit_xl(const IcrParams<S>& terrain) noexcept {
  typename SkidSteer<S>::Limits l;
  l.max_tread_speed = S(3.0);
  l.max_accel = S(4.0);
  return SkidSteer<S>(terrain, l);
}
/// Segway RMP 440 (section 4.9.2): skid-steered, 150 kg, up to about 8 m/s,
/// ICR eq. 4.62. Tread acceleration limit 3 m/s^2 (chosen for a 150 kg robot).
template <class S>
SkidSteer<S> rmp440(const IcrParams<S>& terrain = IcrParams<S>::rmp440()) noexcept {
  typename SkidSteer<S>::Limits l;
  l.max_tread_speed = S(8.0);
  l.max_accel = S(3.0);
  return SkidSteer<S>(terrain, l);
}
/// Gloin, the reconfigurable Ackermann / bi-steerable lab robot of chapter 3
/// (Model = Bicycle<S> or BiSteer<S>). The thesis gives no dimensions; these
/// are chosen for a small lab car: wheelbase 0.36 m, steering limit 0.42 rad
/// (24 deg), steering rate 1.2 rad/s, top speed 1.0 m/s (the experiments ran
/// at 0.6-0.8 m/s), 1 m/s^2.
template <class Model>
Model gloin() noexcept {
  using S = typename Model::Scalar;
  typename Model::Params p;
  p.wheelbase = S(0.36);
  typename Model::Limits l;
  l.max_speed = S(1.0);
  l.max_steer = S(0.42);
  l.max_steer_rate = S(1.2);
  l.max_accel = S(1.0);
  return Model(p, l);
}
/// Arnie, the omnidirectional RoboCup-based robot of chapter 3 (Li 2009):
/// about 0.5 m across; top speed 2.0 m/s (the thesis reached 1.73 m/s),
/// 3 rad/s, 2.5 m/s^2.
template <class S>
Omni<S> arnie() noexcept {
  typename Omni<S>::Limits l;
  l.max_speed = S(2.0);
  l.max_omega = S(3.0);
  l.max_accel = S(2.5);
  return Omni<S>({}, l);
}
}  // namespace presets
}  // namespace pathctl
