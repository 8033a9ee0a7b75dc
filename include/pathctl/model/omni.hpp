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
  static constexpr int channels = 3;
  /// Channel names for traces.
  static constexpr std::array<const char*, 3> names() noexcept { return {"vx", "vy", "omega"}; }
  std::array<S, 3> to_array() const noexcept { return {vx, vy, omega}; }
  static OmniCommand from_array(const std::array<S, 3>& a) noexcept { return {a[0], a[1], a[2]}; }
};

/// Omnidirectional base; its native command is the body twist itself.
template <class S>
class Omni {
 public:
  using Scalar = S;
  using Command = OmniCommand<S>;
  struct State {
    Pose2<S> pose{};  ///< pose of the base centre [m, m, rad]
  };
  struct Params {};
  struct Limits {
    S max_speed{S(2.0)};  ///< |(vx, vy)| limit [m/s]
    S max_omega{S(3.0)};  ///< |omega| limit [rad/s]
    S max_accel{S(3.0)};  ///< per-axis acceleration limit, used by plants [m/s^2]
  };
  static constexpr const char* name = "omni";

  explicit Omni(Params p = {}, Limits l = {}) noexcept : p_(p), l_(l) {}
  const Params& params() const noexcept { return p_; }
  const Limits& limits() const noexcept { return l_; }

  Error check() const {
    if (!valid()) {
      return make_error(Status::invalid_params, "Omni: max_speed, max_omega, max_accel must be > 0");
    }
    return detail::ok_error();
  }
  bool valid() const noexcept {
    return detail::positive_finite(l_.max_speed) && detail::positive_finite(l_.max_omega) &&
           detail::positive_finite(l_.max_accel);
  }

  Twist2<S> body_twist(const State&, const Command& c) const noexcept { return {c.vx, c.vy, c.omega}; }
  Command from_body(S v, S omega, const State&) const noexcept { return {v, S(0), omega}; }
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
  Command stop(const State& = {}) const noexcept { return {}; }
  State integrate(const State& x, const Command& c, S dt) const noexcept {
    return {integrate_twist(x.pose, body_twist(x, c), dt)};
  }
  /// Per-channel magnitude limits of the actuators.
  std::array<S, 3> channel_limits() const noexcept { return {l_.max_speed, l_.max_speed, l_.max_omega}; }
  std::array<S, 3> rate_limits() const noexcept { return {l_.max_accel, l_.max_accel, detail::no_limit<S>()}; }
  S max_speed() const noexcept { return l_.max_speed; }
  S max_omega() const noexcept { return l_.max_omega; }
  State make_state(const Pose2<S>& pose, S = S(0)) const noexcept { return {pose}; }

 private:
  Params p_;
  Limits l_;
};

}  // namespace pathctl
