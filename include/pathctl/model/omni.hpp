// SPDX-License-Identifier: MIT
// pathctl - Omni: an omnidirectional base (eq. 3.4) that translates in any
// direction and rotates independently.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/model/common.hpp"

namespace pathctl {

/// Native command of an omnidirectional base: the body twist.
template <class S>
struct OmniCommand {
  S vx{0};     ///< forward velocity [m/s]
  S vy{0};     ///< lateral velocity, positive left [m/s]
  S omega{0};  ///< yaw rate [rad/s]
  static constexpr int channels = 3;  ///< number of command channels
  /// Channel names for traces.
  static constexpr std::array<const char*, 3> names() noexcept { return {"vx", "vy", "omega"}; }
  /// The channels as an array.
  std::array<S, 3> to_array() const noexcept { return {vx, vy, omega}; }
  /// The command from its channels.
  static OmniCommand from_array(const std::array<S, 3>& a) noexcept { return {a[0], a[1], a[2]}; }
};

/// Omnidirectional base; its native command is the body twist itself.
template <class S>
class Omni {
 public:
  /// Scalar type (float or double).
  using Scalar = S;
  /// The native command (vx, vy, omega).
  using Command = OmniCommand<S>;
  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    Pose2<S> pose{};  ///< pose of the base centre [m, m, rad]
  };
  struct Params {};
  /// Actuator and motion limits (used to saturate commands; plants also use the rates).
  struct Limits {
    S max_speed{unset<S>()};  ///< |(vx, vy)| limit [m/s]
    S max_omega{unset<S>()};  ///< |omega| limit [rad/s]
    S max_accel{unset<S>()};  ///< per-axis acceleration limit, used by plants [m/s^2]
  };
  static constexpr const char* name = "omni";  ///< the model's name

  /// No robot: validate() fails with field "robot" (and every law built on
  /// it returns Status::invalid_params). Build from numbers or a preset.
  Omni() noexcept = default;
  /// A model with the given parameters and limits; every field must be
  /// given (check validate()). presets::arnie() names the thesis's robot.
  Omni(Params p, Limits l) noexcept : p_(p), l_(l), built_(true) {}
  /// The parameters.
  const Params& params() const noexcept { return p_; }
  /// The limits.
  const Limits& limits() const noexcept { return l_; }

  /// Field-by-field check of the limits (static messages).
  Validation validate() const noexcept {
    return detail::Validator("Omni")
        .robot(built_)
        .positive("limits.max_speed", l_.max_speed)
        .positive("limits.max_omega", l_.max_omega)
        .positive("limits.max_accel", l_.max_accel)
        .result();
  }
  /// validate() as an Error with a message naming the field (host code).
  Error check() const { return to_error(validate()); }
  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return validate().ok(); }

  /// Body twist [m/s, m/s, rad/s] that command `c` produces.
  Twist2<S> body_twist(const State&, const Command& c) const noexcept { return {c.vx, c.vy, c.omega}; }
  /// Command for forward speed v [m/s] and yaw rate omega [rad/s].
  Command from_body(S v, S omega, const State&) const noexcept { return {v, S(0), omega}; }
  /// Command for speed v [m/s] along curvature kappa [1/m].
  Command from_curvature(S v, S kappa, const State&) const noexcept { return {v, S(0), v * kappa}; }
  /// Command that moves with speed `speed` in world direction `alpha` [rad]
  /// (eq. 3.4) while turning at omega.
  Command from_world_direction(S speed, S alpha, S omega, const State& x) const noexcept {
    const S a = alpha - x.pose.theta;
    return {speed * std::cos(a), speed * std::sin(a), omega};
  }
  /// Scale the translation to max_speed (keeping its direction) and clamp omega.
  Command saturate(const Command& c, const State& = {}) const noexcept {
    if (!all_finite(c.vx, c.vy, c.omega)) {
      return {};
    }
    Command o = c;
    const S v = std::hypot(c.vx, c.vy);
    if (v > l_.max_speed) {
      o.vx *= l_.max_speed / v;
      o.vy *= l_.max_speed / v;
    }
    o.omega = clamp(c.omega, -l_.max_omega, l_.max_omega);
    return o;
  }
  /// The safe command: stop (and hold the steering).
  Command stop(const State& = {}) const noexcept { return {}; }
  /// Exact integration of a constant command over dt [s].
  State integrate(const State& x, const Command& c, S dt) const noexcept {
    return {integrate_twist(x.pose, body_twist(x, c), dt)};
  }
  /// Per-channel magnitude limits of the actuators.
  std::array<S, 3> channel_limits() const noexcept { return {l_.max_speed, l_.max_speed, l_.max_omega}; }
  /// Per-channel rate limits (for plants).
  std::array<S, 3> rate_limits() const noexcept { return {l_.max_accel, l_.max_accel, detail::no_limit<S>()}; }
  /// Speed limit of the reference point [m/s].
  S max_speed() const noexcept { return l_.max_speed; }
  /// Yaw-rate limit [rad/s].
  S max_omega() const noexcept { return l_.max_omega; }
  /// A state at `pose` [m, m, rad] (with the steering angle [rad] where the model has one).
  State make_state(const Pose2<S>& pose, S = S(0)) const noexcept { return {pose}; }

 private:
  Params p_;
  Limits l_;
  bool built_{false};
};

}  // namespace pathctl
