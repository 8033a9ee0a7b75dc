// SPDX-License-Identifier: MIT
// pathctl - Bicycle (Ackermann) and BiSteer (double-steering) models,
// thesis section 6.4.1, eqs. 6.10-6.12.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/model/common.hpp"

namespace pathctl {

/// Native command of car-like models: speed of the reference point and the
/// front steering angle.
template <class S>
struct SteerCommand {
  S v{0};      ///< speed of the reference point [m/s]
  S steer{0};  ///< front steering angle [rad], positive turns left
  static constexpr int channels = 2;  ///< number of command channels
  /// Channel names for traces.
  static constexpr std::array<const char*, 2> names() noexcept { return {"v", "steer"}; }
  /// The channels as an array.
  std::array<S, 2> to_array() const noexcept { return {v, steer}; }
  /// The command from its channels.
  static SteerCommand from_array(const std::array<S, 2>& a) noexcept { return {a[0], a[1]}; }
};

namespace detail {

/// Shared implementation of the bicycle-type models. `K` is the curvature
/// factor: curvature = K tan(steer) / wheelbase, K = 1 for Ackermann
/// (eq. 6.10) and K = 2 for symmetric double steering (eq. 6.11).
template <class S, int K>
class SteeredModel {
 public:
  /// Scalar type (float or double).
  using Scalar = S;
  using Command = SteerCommand<S>;
  /// State: pose of the reference point and the current front steering angle.
  struct State {
    Pose2<S> pose{};  ///< pose [m, m, rad]
    S steer{0};       ///< front steering angle [rad]
  };
  /// Parameters, immutable once the object is built (defaults and units per field).
  struct Params {
    S wheelbase{unset<S>()};  ///< distance between the axles [m]
  };
  /// Actuator and motion limits (used to saturate commands; plants also use the rates).
  struct Limits {
    S max_speed{unset<S>()};       ///< |v| limit [m/s]
    S max_steer{unset<S>()};       ///< |steering angle| limit [rad], < pi/2
    S max_steer_rate{unset<S>()};  ///< |steering rate| limit [rad/s]
    S max_accel{unset<S>()};       ///< |dv/dt| limit, used by plants [m/s^2]
  };

  /// No robot: validate() fails with field "robot" (and every law built on
  /// it returns Status::invalid_params). Build from numbers or a preset.
  SteeredModel() noexcept = default;
  /// A model with geometry `p` and limits `l`; every field must be given
  /// (check validate()). presets::gloin<Model>() names the thesis's car.
  SteeredModel(Params p, Limits l) noexcept : p_(p), l_(l), built_(true) {}

  /// The parameters.
  const Params& params() const noexcept { return p_; }
  /// The limits.
  const Limits& limits() const noexcept { return l_; }
  /// Wheelbase [m].
  S wheelbase() const noexcept { return p_.wheelbase; }

  /// Field-by-field check of the parameters and limits (static messages).
  Validation validate() const noexcept {
    return Validator(K == 1 ? "Bicycle" : "BiSteer")
        .robot(built_)
        .positive("params.wheelbase", p_.wheelbase)
        .positive("limits.max_speed", l_.max_speed)
        .that(positive_finite(l_.max_steer) && l_.max_steer < pi<S>() / S(2), "limits.max_steer", l_.max_steer,
              "in (0, pi/2)")
        .positive("limits.max_steer_rate", l_.max_steer_rate)
        .positive("limits.max_accel", l_.max_accel)
        .result();
  }
  /// validate() as an Error with a message naming the field (host code).
  Error check() const { return to_error(validate()); }
  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return validate().ok(); }

  /// Curvature of the reference point for a steering angle [1/m].
  S curvature(S steer) const noexcept { return S(K) * std::tan(steer) / p_.wheelbase; }
  /// Steering angle for a curvature [rad] (not saturated).
  S steer_for_curvature(S kappa) const noexcept {
    return std::atan(kappa * p_.wheelbase / S(K));
  }
  /// Largest |curvature| within the steering limit [1/m].
  S max_curvature() const noexcept { return curvature(l_.max_steer); }

  /// Body twist: (v, 0, v K tan(steer) / L), eq. 6.12.
  Twist2<S> body_twist(const State&, const Command& c) const noexcept {
    return {c.v, S(0), c.v * curvature(c.steer)};
  }
  /// Command for forward speed and yaw rate. At standstill the yaw rate
  /// cannot be produced; the steering is held.
  Command from_body(S v, S omega, const State& x) const noexcept {
    if (std::abs(v) < tiny<S>()) {
      return {v, x.steer};
    }
    return {v, steer_for_curvature(omega / v)};
  }
  /// Command for speed v along curvature kappa.
  Command from_curvature(S v, S kappa, const State&) const noexcept {
    return {v, steer_for_curvature(kappa)};
  }
  /// Clamp speed and steering angle into the limits.
  Command saturate(const Command& c, const State& x = {}) const noexcept {
    if (!all_finite(c.v, c.steer)) {
      return stop(x);
    }
    return {clamp(c.v, -l_.max_speed, l_.max_speed), clamp(c.steer, -l_.max_steer, l_.max_steer)};
  }
  /// Safe command: stop and hold the current steering angle.
  Command stop(const State& x) const noexcept {
    // Finite whatever the limits hold (an invalid model still stops safely).
    const S held = is_finite(x.steer) ? x.steer : S(0);
    return {S(0), positive_finite(l_.max_steer) ? clamp(held, -l_.max_steer, l_.max_steer) : held};
  }
  /// Exact integration for a constant command (ideal steering): an arc of
  /// curvature K tan(steer) / L.
  State integrate(const State& x, const Command& c, S dt) const noexcept {
    return {integrate_twist(x.pose, body_twist(x, c), dt), c.steer};
  }
  /// Per-channel magnitude limits of the actuators: speed and steering angle.
  std::array<S, 2> channel_limits() const noexcept { return {l_.max_speed, l_.max_steer}; }
  /// Per-channel rate limits (for plants).
  std::array<S, 2> rate_limits() const noexcept { return {l_.max_accel, l_.max_steer_rate}; }
  /// Speed limit of the reference point [m/s].
  S max_speed() const noexcept { return l_.max_speed; }
  /// Yaw-rate limit at top speed and full steering [rad/s].
  S max_omega() const noexcept { return l_.max_speed * max_curvature(); }
  /// A state at `pose` [m, m, rad] (with the steering angle [rad] where the model has one).
  State make_state(const Pose2<S>& pose, S steer = S(0)) const noexcept { return {pose, steer}; }

 private:
  Params p_;
  Limits l_;
  bool built_{false};
};

}  // namespace detail

/// Ackermann vehicle as a bicycle with rear-wheel drive (eq. 6.12): the
/// reference point is the rear-axle centre, curvature tan(steer) / L (eq. 6.10).
template <class S>
class Bicycle : public detail::SteeredModel<S, 1> {
 public:
  using detail::SteeredModel<S, 1>::SteeredModel;
  static constexpr const char* name = "bicycle";  ///< the model's name
  /// Front-axle centre of a state [m].
  Vec2<S> front_axle(const typename detail::SteeredModel<S, 1>::State& x) const noexcept {
    return to_world(x.pose, Vec2<S>{this->wheelbase(), S(0)});
  }
};

/// Symmetric double-steering vehicle (rear angle = -front angle): the
/// reference point is the centre between the axles, curvature
/// 2 tan(steer) / L (eq. 6.11), twice as sharp as Ackermann.
template <class S>
class BiSteer : public detail::SteeredModel<S, 2> {
 public:
  using detail::SteeredModel<S, 2>::SteeredModel;
  static constexpr const char* name = "bi_steer";  ///< the model's name
  /// Front-axle centre of a state [m].
  Vec2<S> front_axle(const typename detail::SteeredModel<S, 2>::State& x) const noexcept {
    return to_world(x.pose, Vec2<S>{this->wheelbase() / S(2), S(0)});
  }
  /// Rear-axle centre of a state [m].
  Vec2<S> rear_axle(const typename detail::SteeredModel<S, 2>::State& x) const noexcept {
    return to_world(x.pose, Vec2<S>{-this->wheelbase() / S(2), S(0)});
  }
};

}  // namespace pathctl
