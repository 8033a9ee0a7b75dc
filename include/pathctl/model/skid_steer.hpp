// SPDX-License-Identifier: MIT
// pathctl - SkidSteer: the ICR kinematic model of skid-steered vehicles
// (thesis section 4.3, eqs. 4.1-4.8, after Martinez et al. 2005 and Mandow et
// al. 2007).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/model/common.hpp"
#include "pathctl/model/unicycle.hpp"

namespace pathctl {

/// ICR parameters of a skid-steered vehicle on a given terrain (Figure 4.3):
/// the common x-coordinate of the three ICRs, the y-coordinates of the left
/// and right tread ICRs, and the tread efficiency factors alpha.
template <class S>
struct IcrParams {
  S x_icr{unset<S>()};    ///< longitudinal ICR coordinate [m] (v_y = -x_icr omega, eq. 4.1)
  S y_icr_l{unset<S>()};  ///< left tread ICR y-coordinate [m], > y_icr_r
  S y_icr_r{unset<S>()};  ///< right tread ICR y-coordinate [m]
  S alpha_l{unset<S>()};  ///< left tread factor [-] (tyre inflation, transmission; eq. 4.2)
  S alpha_r{unset<S>()};  ///< right tread factor [-]

  /// Robotnik Summit XL on grass, eq. 4.59.
  static IcrParams grass() { return {S(0.28), S(0.39), S(-0.49), S(0.9), S(0.91)}; }
  /// Robotnik Summit XL on vinyl, eq. 4.60.
  static IcrParams vinyl() { return {S(0.26), S(0.49), S(-0.35), S(0.8), S(0.83)}; }
  /// Robotnik Summit XL on macadam, eq. 4.61.
  static IcrParams macadam() { return {S(0.22), S(0.48), S(-0.47), S(0.88), S(0.9)}; }
  /// Segway RMP 440, eq. 4.62.
  static IcrParams rmp440() { return {S(0.6), S(0.74), S(-0.7), S(0.96), S(0.94)}; }
  /// Summit XL on gravel (configuration of the original implementation).
  static IcrParams gravel() { return {S(0.2244), S(0.4845), S(-0.474), S(0.87974), S(0.89856)}; }
  /// Summit XL in a corridor (configuration of the original implementation).
  static IcrParams corridor() { return {S(0.259), S(0.4786), S(-0.3496), S(0.8045), S(0.827)}; }
  /// An ideal differential drive with wheels `track` apart: alpha = 1,
  /// x_icr = 0, y_icr_l = -y_icr_r = track / 2 (the reduction below eq. 4.3).
  static IcrParams differential(S track) { return {S(0), track / S(2), -track / S(2), S(1), S(1)}; }

  /// Field-by-field check: given (no field has a default), finite, y_icr_l - y_icr_r > 0 (eq. 4.3 divides
  /// by y_icr_r - y_icr_l), alpha > 0. Static messages (firmware-safe).
  Validation validate() const noexcept {
    return pathctl::detail::Validator("IcrParams")
        .robot_numbers()
        .finite("x_icr", x_icr)
        .finite("y_icr_l", y_icr_l)
        .finite("y_icr_r", y_icr_r)
        .that(y_icr_l - y_icr_r > tiny<S>(), "y_icr_l", y_icr_l, "greater than y_icr_r (eq. 4.3 divides by y_icr_r - y_icr_l)")
        .positive("alpha_l", alpha_l)
        .positive("alpha_r", alpha_r)
        .result();
  }
  /// validate() as an Error with a message (host code).
  Error check() const { return to_error(validate()); }
  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return validate().ok(); }
};

/// Native command of a skid-steered vehicle: the tread speeds V_l, V_r.
template <class S>
struct TreadSpeeds {
  S left{0};   ///< V_l [m/s]
  S right{0};  ///< V_r [m/s]
  static constexpr int channels = 2;  ///< number of command channels
  /// Channel names for traces.
  static constexpr std::array<const char*, 2> names() noexcept { return {"v_left", "v_right"}; }
  /// The channels as an array.
  std::array<S, 2> to_array() const noexcept { return {left, right}; }
  /// The command from its channels.
  static TreadSpeeds from_array(const std::array<S, 2>& a) noexcept { return {a[0], a[1]}; }
};

/// The ICR model of a skid-steered vehicle. Body motion from the treads by
/// eq. 4.3, treads from body motion by eq. 4.2, global motion by eq. 4.8.
template <class S>
class SkidSteer {
 public:
  /// Scalar type (float or double).
  using Scalar = S;
  /// The native command: left and right tread speeds [m/s].
  using Command = TreadSpeeds<S>;
  /// The ICR parameters (eqs. 4.1-4.8).
  using Params = IcrParams<S>;
  /// Model state: the pose of the vehicle centre Q (Figure 4.4).
  struct State {
    Pose2<S> pose{};  ///< pose [m, m, rad]
  };
  /// Actuator limits.
  struct Limits {
    S max_tread_speed{unset<S>()};  ///< V_m, |tread speed| limit [m/s] (Summit XL: 3)
    S max_accel{unset<S>()};        ///< |d tread speed / dt| limit, used by plants [m/s^2]
  };
  static constexpr const char* name = "skid_steer";  ///< the model's name

  /// No robot: validate() fails with field "robot" (and every law built on
  /// it returns Status::invalid_params). Build from numbers or a preset.
  SkidSteer() noexcept = default;
  /// A model with ICR parameters `p` and limits `l`; every field must be
  /// given (check validate()). presets::summit_xl(terrain), presets::rmp440().
  SkidSteer(Params p, Limits l) noexcept : p_(p), l_(l), built_(true) {}

  /// The parameters.
  const Params& params() const noexcept { return p_; }
  /// The limits.
  const Limits& limits() const noexcept { return l_; }

  /// Field-by-field check of the parameters and limits (static messages).
  Validation validate() const noexcept {
    return detail::Validator("SkidSteer")
        .robot(built_)
        .sub("params", p_.validate())
        .positive("limits.max_tread_speed", l_.max_tread_speed)
        .positive("limits.max_accel", l_.max_accel)
        .result();
  }
  /// validate() as an Error with a message naming the field (host code).
  Error check() const { return to_error(validate()); }
  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return validate().ok(); }

  /// Eq. 4.3: v_x = (a_l V_l y_r - a_r V_r y_l) / (y_r - y_l),
  /// v_y = x_icr (a_r V_r - a_l V_l) / (y_r - y_l), omega = (a_l V_l - a_r V_r) / (y_r - y_l).
  Twist2<S> body_twist(const State&, const Command& c) const noexcept {
    const S d = p_.y_icr_r - p_.y_icr_l;
    const S l = p_.alpha_l * c.left, r = p_.alpha_r * c.right;
    return {(l * p_.y_icr_r - r * p_.y_icr_l) / d, p_.x_icr * (r - l) / d, (l - r) / d};
  }
  /// Eq. 4.2: V_l = (v_x - y_l omega) / a_l, V_r = (v_x - y_r omega) / a_r.
  Command from_body(S vx, S omega, const State& = {}) const noexcept {
    return {(vx - p_.y_icr_l * omega) / p_.alpha_l, (vx - p_.y_icr_r * omega) / p_.alpha_r};
  }
  /// Treads for forward speed v along curvature kappa of the body heading: omega = v kappa.
  Command from_curvature(S v, S kappa, const State& x = {}) const noexcept {
    return from_body(v, v * kappa, x);
  }
  /// Saturate to |V| <= V_m by scaling both treads by the same factor, which
  /// keeps the curvature (eq. 4.3 is linear in the treads) instead of
  /// clipping one tread and losing steering authority.
  Command saturate(const Command& c, const State& = {}) const noexcept {
    Command o = c;
    detail::scale_pair_to(o.left, o.right, l_.max_tread_speed);
    return o;
  }
  /// The safe command: stop (and hold the steering).
  Command stop(const State& = {}) const noexcept { return {S(0), S(0)}; }
  /// Exact integration of eq. 4.8 for constant treads over dt [s].
  State integrate(const State& x, const Command& c, S dt) const noexcept {
    return {integrate_twist(x.pose, body_twist(x, c), dt)};
  }
  /// Per-channel magnitude limits of the actuators: V_m per tread.
  std::array<S, 2> channel_limits() const noexcept { return {l_.max_tread_speed, l_.max_tread_speed}; }
  /// Per-channel rate limits (for plants).
  std::array<S, 2> rate_limits() const noexcept { return {l_.max_accel, l_.max_accel}; }
  /// Speed of the centre on a straight line at full tread speed [m/s].
  S max_speed() const noexcept {
    return l_.max_tread_speed * std::min(p_.alpha_l, p_.alpha_r);
  }
  /// Yaw-rate reachable with treads at +-V_m [rad/s].
  S max_omega() const noexcept {
    return l_.max_tread_speed * (p_.alpha_l + p_.alpha_r) / (p_.y_icr_l - p_.y_icr_r);
  }
  /// Eq. 4.23: largest curvature with both treads in [0, V_m],
  /// 1 / sqrt(y_l^2 + x_icr^2) [1/m].
  S max_curvature() const noexcept { return S(1) / std::hypot(p_.y_icr_l, p_.x_icr); }
  /// Eq. 4.25: smallest (most negative) curvature, -1 / sqrt(y_r^2 + x_icr^2) [1/m].
  S min_curvature() const noexcept { return -S(1) / std::hypot(p_.y_icr_r, p_.x_icr); }
  /// A state at `pose` [m, m, rad] (with the steering angle [rad] where the model has one).
  State make_state(const Pose2<S>& pose, S = S(0)) const noexcept { return {pose}; }

 private:
  Params p_;
  Limits l_;
  bool built_{false};
};

namespace detail {
/// True for SkidSteer<S> (the laws that need the ICR model check it).
template <class M>
struct is_skid_steer : std::false_type {};
/// True for SkidSteer<S>.
template <class S>
struct is_skid_steer<SkidSteer<S>> : std::true_type {};
}  // namespace detail

}  // namespace pathctl
