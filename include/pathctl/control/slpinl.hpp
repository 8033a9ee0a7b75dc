// SPDX-License-Identifier: MIT
// pathctl - Slpinl: the unicycle path-following law of Soetanto, Lapierre and
// Pascoal (2003) with the speed control of Indiveri, Paulus and Ploeger (2007)
// (thesis section 4.7, eqs. 4.51-4.54). Drives a Unicycle, or a SkidSteer as
// the thesis did (the law ignores the ICR offsets; treads by eq. 4.2).
//
// Unicycle model at the virtual target s (eq. 4.51) and law (eq. 4.53):
//   s'    = v cos th_e + k1 x_e                                (clamped >= 0)
//   th_e' = delta' - gamma y_e v (sin th_e - sin delta) / (th_e - delta) - k2 (th_e - delta)
//   w     = th_e' + c s'
// with delta(y_e) = -theta_a tanh(k_delta y_e) and its analytic derivative
// delta' = -theta_a k_delta (1 - tanh^2) y_e', y_e' = v sin th_e - c s' x_e.
// The quotient (sin th_e - sin delta) / (th_e - delta) is evaluated as
// cos((th_e + delta) / 2) sinc((th_e - delta) / 2), finite at th_e = delta
// (the reference implementation produced NaN there).
// Lyapunov function (eq. 4.52): V = (x_e^2 + y_e^2) / 2 + (th_e - delta)^2 / (2 gamma).
// Speed (eq. 4.54): v = V_m / 2 when V >= eps, V_m / (1 + b |c|) otherwise.
#pragma once

#include <algorithm>
#include <cmath>

#include "pathctl/core/contract.hpp"
#include "pathctl/detail/law_base.hpp"
#include "pathctl/control/hbz.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/path/interface.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/speed/goal.hpp"

namespace pathctl {

/// Parameters. The thesis gives no values; the defaults are the
/// "tuned across the speed range" set of docs/skid-steer.md.
/// (The Params of Slpinl<Model>.)
template <class Model>
struct SlpinlParams {
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  S k1{S(0.25)};         ///< virtual target gain [1/s]
  S k2{S(2.0)};          ///< heading-error gain [1/s]
  S gamma{S(2.0)};       ///< weight of the cross term [1/m^2]
  S theta_a{pi<S>() / S(4)};  ///< largest approach angle of delta [rad]
  S k_delta{S(1.0)};     ///< slope of delta [1/m]
  S b{S(1.0)};           ///< curvature speed factor of eq. 4.54 [m]
  S epsilon{S(0.5)};     ///< threshold on V for eq. 4.54
  S v_max{S(1.0)};       ///< V_m [m/s], capped at the model's speed limit
  S max_omega{S(1.5)};   ///< yaw-rate limit [rad/s]
  GoalApproach<S> goal{};  ///< slow down and stop at the end of the path
  S reset_distance{S(3.0)};  ///< re-project the virtual target when farther [m]
  ProjectionParams<S> projection{};  ///< settings of the windowed projection onto the path

  /// Field-by-field check: the first field out of its documented range
  /// (static strings: firmware-safe).
  Validation validate() const noexcept {
    return detail::Validator("Slpinl::Params")
        .positive("k1", k1)
        .positive("k2", k2)
        .positive("gamma", gamma)
        .that(is_finite(theta_a) && theta_a > S(0) && theta_a < pi<S>() / S(2), "theta_a", theta_a, "in (0, pi/2)")
        .positive("k_delta", k_delta)
        .nonnegative("b", b)
        .positive("epsilon", epsilon)
        .positive("v_max", v_max)
        .positive("max_omega", max_omega)
        .positive("reset_distance", reset_distance)
        .sub("goal", goal.validate())
        .result();
  }
  /// True when every field is finite and within its documented range (validate().ok()).
  bool valid() const noexcept { return validate().ok(); }
};

/// SLPINL path following (Soetanto, Lapierre and Pascoal 2003, extended by
/// Indiveri, Nüchter and Lingemann 2007; thesis section 4.7, eqs. 4.51-4.54) with a virtual target; Unicycle and SkidSteer.
template <class Model>
class Slpinl : public detail::LawBase<Model, SlpinlParams<Model>> {
  using Base = detail::LawBase<Model, SlpinlParams<Model>>;
  using Base::model_, Base::p_, Base::valid_;

 public:
  using typename Base::S, typename Base::Command, typename Base::Output;
  /// The parameters (SlpinlParams).
  using Params = SlpinlParams<Model>;
  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    detail::VirtualTarget<S> target{};  ///< virtual target s
  };

  /// A law driving `model` (required: a law without a robot does not
  /// compile) with `params` (default: the documented gains); check valid()
  /// before use.
  explicit Slpinl(Model model, Params params = Params{}) noexcept
      : Base("Slpinl", model, params) {}

  /// One control step: the command for `obs` on `path`, updating `st` (const, noexcept, no allocation).
  template <class Path>
  Output operator()(const Observation<S>& obs, const Path& path, State& st) const noexcept {
    const typename Model::State x = model_.make_state(obs.pose, obs.steering);
    static_assert(detail::PathInterface<Path, S>::ok, "pathctl: see the path-interface error above");
    if (const Status pre = this->checked(obs, path); pre != Status::ok) return detail::safe_output(model_, x, pre);
    // Never keep a non-finite state: reset it and report numerical_error.
    if (!(is_finite(st.target.s))) return detail::reset_state<Output>(model_, x, st);
    const Direction dir = path.direction();
    const S sgn = direction_sign<S>(dir);
    const Pose2<S> drive = detail::driving_pose(obs.pose, dir);
    bool reacquired = false;
    const detail::TargetErrors<S> e =
        st.target.errors(path, obs.pose, drive, p_.projection, p_.reset_distance, reacquired);
    const S c = e.p.kappa;
    Output out;
    const S remaining = detail::fill_target_diag(out.diag, path, st.target.s, e, reacquired);
    const S th = std::tanh(p_.k_delta * e.y_e);
    const S delta = -p_.theta_a * th;
    const S z = angle_diff(e.th_e, delta);
    out.diag.lyapunov = (sq(e.x_e) + sq(e.y_e)) / S(2) + sq(z) / (S(2) * p_.gamma);
    if (const Status g = detail::goal_status(model_, p_.goal, remaining, path, obs); g != Status::ok) {
      return detail::end_of_path(model_, x, out, g, path, p_.goal);
    }
    // Speed, eq. 4.54 (and the goal approach).
    const S v_m = detail::model_capped(p_.v_max, model_.max_speed(), out.diag);
    S v = out.diag.lyapunov >= p_.epsilon ? v_m / S(2) : v_m / (S(1) + p_.b * std::abs(c));
    v = std::min(v, p_.goal.limit(remaining, v_m));
    // Law, eq. 4.53.
    const S st_e = std::sin(e.th_e), ct_e = std::cos(e.th_e);
    const S s_dot = std::max(v * ct_e + p_.k1 * e.x_e, S(0));
    const S y_dot = v * st_e - c * s_dot * e.x_e;
    const S delta_dot = -p_.theta_a * p_.k_delta * (S(1) - th * th) * y_dot;
    const S quotient = sin_difference_quotient(e.th_e, e.th_e - z);  // th_e - z == delta (wrapped)
    const S th_dot = delta_dot - p_.gamma * e.y_e * v * quotient - p_.k2 * z;
    const S w = clamp(th_dot + c * s_dot, -p_.max_omega, p_.max_omega);
    st.target.advance(path, s_dot, obs.dt);
    out.diag.v = sgn * v;
    out.diag.omega = w;
    Command cmd = model_.from_body(sgn * v, w, x);
    limit_to(cmd, v_m);
    out.command = cmd;
    out.status = reacquired ? Status::lost : Status::ok;
    detail::finalize(model_, x, out);
    return out;
  }

 private:
  // Keep wheel or tread commands within V_m by a common factor.
  void limit_to(Command& cmd, S v_m) const noexcept {
    if constexpr (std::is_same<Command, TreadSpeeds<S>>::value) {
      detail::scale_pair_to(cmd.left, cmd.right, v_m / std::min(model_.params().alpha_l, model_.params().alpha_r));
    } else {
      (void)cmd;
      (void)v_m;
    }
  }

};

}  // namespace pathctl
