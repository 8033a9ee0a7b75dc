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
namespace detail {
/// A steered model (Bicycle or BiSteer) from its numbers: wheelbase [m],
/// speed [m/s], steering [rad], steering rate [rad/s], acceleration [m/s^2].
template <class Model>
Model steered(double wheelbase, double speed, double steer, double steer_rate, double accel) noexcept {
  using S = typename Model::Scalar;
  typename Model::Params p;
  p.wheelbase = S(wheelbase);
  typename Model::Limits l;
  l.max_speed = S(speed);
  l.max_steer = S(steer);
  l.max_steer_rate = S(steer_rate);
  l.max_accel = S(accel);
  return Model(p, l);
}
/// An omnidirectional model from its limits: speed [m/s], yaw rate [rad/s],
/// per-axis acceleration [m/s^2].
template <class S>
Omni<S> omni(double speed, double omega, double accel) noexcept {
  typename Omni<S>::Limits l;
  l.max_speed = S(speed);
  l.max_omega = S(omega);
  l.max_accel = S(accel);
  return Omni<S>({}, l);
}
}  // namespace detail

/// Gloin, the reconfigurable Ackermann / bi-steerable lab robot of chapter 3
/// (Model = Bicycle<S> or BiSteer<S>). The thesis gives no dimensions; these
/// are chosen for a small lab car: wheelbase 0.36 m, steering limit 0.42 rad
/// (24 deg), steering rate 1.2 rad/s, top speed 1.0 m/s (the experiments ran
/// at 0.6-0.8 m/s), 1 m/s^2.
template <class Model>
Model gloin() noexcept {
  return detail::steered<Model>(0.36, 1.0, 0.42, 1.2, 1.0);
}
/// Arnie, the omnidirectional RoboCup-based robot of chapter 3 (Li 2009):
/// about 0.5 m across; top speed 2.0 m/s (the thesis reached 1.73 m/s),
/// 3 rad/s, 2.5 m/s^2.
template <class S>
Omni<S> arnie() noexcept {
  return detail::omni<S>(2.0, 3.0, 2.5);
}
namespace detail {
/// lab<Model>() by model type.
template <class Model>
struct LabRobot;
/// lab<Model>() for one model.
template <class S>
struct LabRobot<SkidSteer<S>> {
  /// The robot.
  static SkidSteer<S> make() noexcept { return presets::summit_xl(IcrParams<S>::grass()); }
};
/// lab<Model>() for one model.
template <class S>
struct LabRobot<Unicycle<S>> {
  /// The robot.
  static Unicycle<S> make() noexcept {
    typename Unicycle<S>::Params p;
    p.track_width = S(0.5);
    typename Unicycle<S>::Limits l;
    l.max_speed = S(1.5);
    l.max_omega = S(2.5);
    l.max_wheel_speed = S(2.0);
    l.max_accel = S(2.0);
    return {p, l};
  }
};
/// lab<Model>() for one model.
template <class S>
struct LabRobot<Bicycle<S>> {
  /// The robot.
  static Bicycle<S> make() noexcept { return steered<Bicycle<S>>(0.5, 1.5, 0.5, 1.5, 2.0); }
};
/// lab<Model>() for one model.
template <class S>
struct LabRobot<BiSteer<S>> {
  /// The robot.
  static BiSteer<S> make() noexcept { return steered<BiSteer<S>>(0.5, 1.5, 0.5, 1.5, 2.0); }
};
/// lab<Model>() for one model.
template <class S>
struct LabRobot<Omni<S>> {
  /// The robot.
  static Omni<S> make() noexcept { return omni<S>(2.0, 3.0, 3.0); }
};
}  // namespace detail

/// A small lab robot of model type `Model`, the one the tests, benchmarks
/// and examples use where the robot is not the point (models themselves
/// have no default): SkidSteer = summit_xl(IcrParams::grass()); Unicycle:
/// track 0.5 m, 1.5 m/s, 2.5 rad/s, wheels 2 m/s, 2 m/s^2; Bicycle and
/// BiSteer: wheelbase 0.5 m, 1.5 m/s, steering 0.5 rad and 1.5 rad/s,
/// 2 m/s^2; Omni: 2 m/s, 3 rad/s, 3 m/s^2. Name your own robot instead.
template <class Model>
Model lab() noexcept {
  return detail::LabRobot<Model>::make();
}
}  // namespace presets
}  // namespace pathctl
