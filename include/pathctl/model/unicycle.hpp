// SPDX-License-Identifier: MIT
// pathctl - Unicycle model (eq. 6.1) with the differential-drive wheel mapping.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/model/common.hpp"

namespace pathctl {

/// Native command of a unicycle: forward speed and yaw rate.
template <class S>
struct UnicycleCommand {
  S v{0};      ///< forward speed [m/s]
  S omega{0};  ///< yaw rate [rad/s]
  static constexpr int channels = 2;  ///< number of command channels
  /// Channel names for traces.
  static constexpr std::array<const char*, 2> names() noexcept { return {"v", "omega"}; }
  /// The channels as an array.
  std::array<S, 2> to_array() const noexcept { return {v, omega}; }
  /// The command from its channels.
  static UnicycleCommand from_array(const std::array<S, 2>& a) noexcept { return {a[0], a[1]}; }
};

/// Left and right wheel (or tread) ground speeds [m/s].
template <class S>
struct WheelSpeeds {
  S left{0};   ///< left wheel ground speed [m/s]
  S right{0};  ///< right wheel ground speed [m/s]
};

/// The unicycle x' = v cos theta, y' = v sin theta, theta' = omega (eq. 6.1),
/// which is also a differential drive with wheels track_width apart.
template <class S>
class Unicycle {
 public:
  /// Scalar type (float or double).
  using Scalar = S;
  /// The native command (v, omega).
  using Command = UnicycleCommand<S>;
  /// Model state: the pose of the axle centre.
  struct State {
    Pose2<S> pose{};  ///< pose [m, m, rad]
  };
  /// Geometry of the differential drive.
  struct Params {
    S track_width{unset<S>()};  ///< distance between the wheels [m]
  };
  /// Actuator limits.
  struct Limits {
    S max_speed{unset<S>()};        ///< |v| limit [m/s]
    S max_omega{unset<S>()};        ///< |omega| limit [rad/s]
    S max_wheel_speed{unset<S>()};  ///< |wheel ground speed| limit [m/s]
    S max_accel{unset<S>()};        ///< |dv/dt| limit, used by plants [m/s^2]
  };
  static constexpr const char* name = "unicycle";  ///< the model's name

  /// No robot: validate() fails with field "robot" (and every law built on
  /// it returns Status::invalid_params). Build from numbers.
  Unicycle() noexcept = default;
  /// A model with the given geometry and limits; every field must be given
  /// (check validate()).
  Unicycle(Params p, Limits l) noexcept : p_(p), l_(l), built_(true) {}

  /// The parameters.
  const Params& params() const noexcept { return p_; }
  /// The limits.
  const Limits& limits() const noexcept { return l_; }

  /// Field-by-field check of the parameters and limits (static messages).
  Validation validate() const noexcept {
    return detail::Validator("Unicycle")
        .robot(built_)
        .positive("params.track_width", p_.track_width)
        .positive("limits.max_speed", l_.max_speed)
        .positive("limits.max_omega", l_.max_omega)
        .positive("limits.max_wheel_speed", l_.max_wheel_speed)
        .positive("limits.max_accel", l_.max_accel)
        .result();
  }
  /// validate() as an Error with a message naming the field (host code).
  Error check() const { return to_error(validate()); }
  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return validate().ok(); }

  /// Body twist produced by a command: (v, 0, omega).
  Twist2<S> body_twist(const State&, const Command& c) const noexcept { return {c.v, S(0), c.omega}; }
  /// Command for forward speed v [m/s] and yaw rate omega [rad/s].
  Command from_body(S v, S omega, const State&) const noexcept { return {v, omega}; }
  /// Command for speed v [m/s] along curvature kappa [1/m]: omega = v kappa.
  Command from_curvature(S v, S kappa, const State&) const noexcept { return {v, v * kappa}; }

  /// Wheel ground speeds: v -/+ omega w / 2.
  WheelSpeeds<S> to_wheels(const Command& c) const noexcept {
    const S h = p_.track_width / S(2);
    return {c.v - c.omega * h, c.v + c.omega * h};
  }
  /// Command from wheel ground speeds.
  Command from_wheels(const WheelSpeeds<S>& w) const noexcept {
    return {(w.left + w.right) / S(2), (w.right - w.left) / p_.track_width};
  }

  /// Saturate: clamp omega, scale (v, omega) together so that the speed and
  /// wheel limits hold while the curvature omega / v is preserved.
  Command saturate(const Command& c, const State& = {}) const noexcept {
    if (!all_finite(c.v, c.omega)) {
      return {S(0), S(0)};
    }
    S v = c.v, w = c.omega;
    S k = S(1);
    if (std::abs(v) > l_.max_speed) k = std::min(k, l_.max_speed / std::abs(v));
    if (std::abs(w) > l_.max_omega) k = std::min(k, l_.max_omega / std::abs(w));
    v *= k;
    w *= k;
    WheelSpeeds<S> ws = to_wheels({v, w});
    detail::scale_pair_to(ws.left, ws.right, l_.max_wheel_speed);
    return from_wheels(ws);
  }
  /// Safe command: stand still.
  Command stop(const State& = {}) const noexcept { return {S(0), S(0)}; }
  /// Exact integration over dt [s] for a constant command.
  State integrate(const State& x, const Command& c, S dt) const noexcept {
    return {integrate_twist(x.pose, body_twist(x, c), dt)};
  }
  /// Per-channel magnitude limits of the actuators (for plants that clip).
  std::array<S, 2> channel_limits() const noexcept { return {l_.max_speed, l_.max_omega}; }
  /// Per-channel rate limits for plants: acceleration on v, none on omega.
  std::array<S, 2> rate_limits() const noexcept { return {l_.max_accel, detail::no_limit<S>()}; }
  /// Speed limit of the reference point [m/s].
  S max_speed() const noexcept { return std::min(l_.max_speed, l_.max_wheel_speed); }
  /// Yaw-rate limit [rad/s].
  S max_omega() const noexcept { return l_.max_omega; }
  /// A state at `pose` (steering is ignored).
  State make_state(const Pose2<S>& pose, S = S(0)) const noexcept { return {pose}; }

 private:
  Params p_;
  Limits l_;
  bool built_{false};
};

}  // namespace pathctl
