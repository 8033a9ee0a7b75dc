// SPDX-License-Identifier: MIT
// pathctl - HbzDynamic: the HBZ law backstepped into the dynamics (thesis
// section 4.6, eqs. 4.44-4.50). The kinematic law assumes the velocities
// (v, w) follow their desired values; with the dynamic model reduced to
// eta' = u (eq. 4.43) this controller outputs the accelerations u = (v', w')
// that make them do so.
//
// Derivation (re-done; see the notes below). With the virtual control
// phi = desired th_e' of eq. 4.44 and eps = th_e' - phi,
//   V' = -gamma x_e^2 - (zeta/sigma) u^2 + (1/sigma) r(u) eps,
//   r(u) = d|sin u|/du = sign(sin u) cos u.
// With V_1 = V + (eps^2 + (v - v_d)^2) / 2 (eq. 4.46), choosing
//   eps' = -(1/sigma) r(u) - k_eps eps,   v' = v_d' - k_v (v - v_d)
// gives V_1' = -gamma x_e^2 - (zeta/sigma) u^2 - k_eps eps^2 - k_v (v - v_d)^2 <= 0.
// Since th_e = theta - theta_t, th_e'' = w' - c s'' - (dc/ds) s'^2, so
//   w' = eps' + phi' + c s'' + (dc/ds) s'^2.                          (eq. 4.50)
// phi' and s'' contain w' themselves (phi and s' depend on w); both are
// affine in w', and w' is solved for exactly. phi' and s'' are the exact
// derivatives of the law's expressions along the error dynamics of
// eq. 4.12, computed by forward automatic differentiation (Jet), with
// d(dc/ds)/dt taken as 0 (the path gives no third derivative).
//
// Notes on the printed equations: eq. 4.45 and eq. 4.48 print the factor
// F(u) = |sin u| / (sin u cos u) where the derivation gives its inverse r(u),
// and eq. 4.48 multiplies it by eps; eq. 4.49 prints c s' for c s''. With the
// printed forms the cross term (1/sigma) r eps does not cancel. pathctl
// implements the version for which V_1' <= 0 (tested along closed-loop runs).
// The desired speed v_d is the HBZ speed scheme (eq. 4.33) passed through a
// first-order filter with time constant tau_d, so that v_d' is known exactly.
#pragma once

#include <algorithm>
#include <cmath>

#include "pathctl/core/contract.hpp"
#include "pathctl/detail/law_base.hpp"
#include "pathctl/path/interface.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/control/hbz.hpp"
#include "pathctl/detail/hbz_law.hpp"
#include "pathctl/detail/jet.hpp"
#include "pathctl/model/skid_steer.hpp"
#include "pathctl/speed/goal.hpp"
#include "pathctl/speed/hbz_speed.hpp"

namespace pathctl {

/// Output of a dynamic controller: the accelerations, plus the native
/// command obtained by integrating them (for robots that take velocities).
template <class Command, class S>
struct DynamicOutput : Output<Command, S> {
  S v_dot{0};      ///< commanded forward acceleration [m/s^2]
  S omega_dot{0};  ///< commanded yaw acceleration [rad/s^2]
};

/// Parameters, immutable once the object is built (defaults and units per field).
/// (The Params of HbzDynamic<Model>.)
template <class Model>
struct HbzDynamicParams {
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  detail::HbzGains<S> gains{};  ///< as Hbz
  S k_eps{S(5)};      ///< k_eps [1/s]
  S k_v{S(3)};        ///< k_vd [1/s]
  S tau_d{S(0.3)};    ///< time constant of the desired-speed filter [s]
  S v_max{S(2.5)};    ///< V_m of the speed scheme [m/s], capped at the tread limit
  S epsilon{S(0.5)};  ///< threshold of the speed scheme
  S max_omega{S(3.0)};      ///< limit of the integrated yaw-rate command [rad/s]
  S max_v_dot{S(5.0)};      ///< acceleration limit [m/s^2]
  S max_omega_dot{S(20.0)}; ///< yaw acceleration limit [rad/s^2]
  bool use_measured_velocity{true};  ///< eta from the observation (else the integrated command)
  GoalApproach<S> goal{};  ///< slow down and stop at the end of the path
  S reset_distance{S(3.0)};  ///< re-project the virtual target when the robot is farther [m]
  ProjectionParams<S> projection{};  ///< settings of the windowed projection onto the path

  /// Field-by-field check: the first field out of its documented range
  /// (static strings: firmware-safe).
  Validation validate() const noexcept {
    return detail::Validator("HbzDynamic::Params")
        .sub("gains", gains.validate())
        .positive("k_eps", k_eps)
        .positive("k_v", k_v)
        .positive("tau_d", tau_d)
        .positive("v_max", v_max)
        .positive("epsilon", epsilon)
        .positive("max_omega", max_omega)
        .positive("max_v_dot", max_v_dot)
        .positive("max_omega_dot", max_omega_dot)
        .sub("goal", goal.validate())
        .positive("reset_distance", reset_distance)
        .result();
  }
  /// True when every field is finite and within its documented range (validate().ok()).
  bool valid() const noexcept { return validate().ok(); }
};

/// HBZ (Huskić, Buck and Zell) on the dynamic extension (thesis eqs. 4.44-4.50): integrated speed and yaw-rate commands by backstepping, with acceleration limits; SkidSteer.
template <class Model>
class HbzDynamic : public detail::LawBase<Model, HbzDynamicParams<Model>> {
  using Base = detail::LawBase<Model, HbzDynamicParams<Model>>;
  using Base::model_, Base::p_, Base::valid_;

 public:
  using typename Base::S, typename Base::Command;
  /// The parameters (HbzDynamicParams).
  using Params = HbzDynamicParams<Model>;
  /// Result of one step, with the commanded accelerations.
  using Output = DynamicOutput<Command, S>;
  static_assert(detail::is_skid_steer<Model>::value,
                "pathctl: HbzDynamic drives SkidSteer<S> models only (the law needs the ICR model, eqs. 4.1-4.8)");

  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    detail::VirtualTarget<S> target{};  ///< virtual target s (thesis sec. 4.3)
    S v_d{0};      ///< filtered desired speed [m/s]
    S v_cmd{0};    ///< integrated speed command [m/s] (driving frame)
    S w_cmd{0};    ///< integrated yaw-rate command [rad/s]
    bool started{false};  ///< false until the first step
  };

  /// A law driving `model` (required: a law without a robot does not
  /// compile) with `params` (default: the documented gains); check valid()
  /// before use.
  explicit HbzDynamic(Model model, Params params = Params{}) noexcept
      : Base("HbzDynamic", model, params) {}

  /// One control step: the command for `obs` on `path`, updating `st` (const, noexcept, no allocation).
  template <class Path>
  Output operator()(const Observation<S>& obs, const Path& path, State& st) const noexcept {
    const typename Model::State x = model_.make_state(obs.pose, obs.steering);
    static_assert(detail::PathInterface<Path, S>::ok, "pathctl: see the path-interface error above");
    if (const Status pre = this->checked(obs, path); pre != Status::ok) return detail::safe_output_as<Output>(model_, x, pre);
    // Never keep a non-finite state: reset it and report numerical_error.
    if (!(all_finite(st.target.s, st.v_d, st.v_cmd, st.w_cmd))) return detail::reset_state<Output>(model_, x, st);
    const Direction dir = path.direction();
    const S sgn = direction_sign<S>(dir);
    const IcrParams<S> icr = dir == Direction::forward ? model_.params() : flipped(model_.params());
    const Pose2<S> drive = detail::driving_pose(obs.pose, dir);
    bool reacquired = false;
    const detail::TargetErrors<S> e =
        st.target.errors(path, obs.pose, drive, p_.projection, p_.reset_distance, reacquired);
    const S c = e.p.kappa, dc = e.p.dkappa;
    // Current velocities in the driving frame.
    if (!st.started) {
      st.v_cmd = sgn * obs.twist.vx;
      st.w_cmd = obs.twist.omega;
      st.v_d = st.v_cmd;
      st.started = true;
    }
    const S v = p_.use_measured_velocity ? sgn * obs.twist.vx : st.v_cmd;
    const S w = p_.use_measured_velocity ? obs.twist.omega : st.w_cmd;

    Output out;
    const S remaining = detail::fill_target_diag(out.diag, path, st.target.s, e, reacquired);
    if (const Status g = detail::goal_status(model_, p_.goal, remaining, path, obs); g != Status::ok) {
      detail::end_of_path(model_, x, out, g, path, p_.goal);
      st.v_cmd = st.w_cmd = S(0);
      return out;
    }

    // Desired speed: eq. 4.33 through a first-order filter (v_d' exact).
    const detail::HbzTerms<S> now = detail::hbz_law<S, S>(p_.gains, icr.x_icr, e.x_e, e.y_e, e.th_e, c, dc, v, w);
    const S lyap = detail::hbz_lyapunov(e.x_e, e.y_e, now.u, p_.gains.sigma);
    const S v_m = detail::model_capped(p_.v_max, model_.limits().max_tread_speed, out.diag);
    S v_target = hbz_speed(icr, v_m, lyap, p_.epsilon, w, c);
    v_target = std::min(v_target, p_.goal.limit(remaining, v_m));
    const S v_d_dot = (v_target - st.v_d) / p_.tau_d;

    // eps = th_e' - phi with the actual th_e' = w - c s'.
    const S eps = (w - c * now.s_dot) - now.phi;
    const S su = std::sin(now.u);
    const S r = su / std::sqrt(su * su + sq(p_.gains.delta)) * std::cos(now.u);  // d|sin u|/du, smoothed
    const S eps_dot = -r / p_.gains.sigma - p_.k_eps * eps;
    const S v_dot = v_d_dot - p_.k_v * (v - st.v_d);

    // phi' and s'' along eq. 4.12: jet direction 0 = d/dt with w' = 0,
    // direction 1 = d/dw.
    using J = detail::Jet<S, 2>;
    const S ct = std::cos(e.th_e), stn = std::sin(e.th_e);
    const S s_dot = now.s_dot;
    const S xe_dot = v * ct + icr.x_icr * w * stn - s_dot * (S(1) - c * e.y_e);
    const S ye_dot = v * stn - icr.x_icr * w * ct - c * s_dot * e.x_e;
    const S the_dot = w - c * s_dot;
    const J jx = J::make(e.x_e, {xe_dot, S(0)});
    const J jy = J::make(e.y_e, {ye_dot, S(0)});
    const J jt = J::make(e.th_e, {the_dot, S(0)});
    const J jc = J::make(c, {dc * s_dot, S(0)});
    const J jdc = J::make(dc, {S(0), S(0)});
    const J jv = J::make(v, {v_dot, S(0)});
    const J jw = J::make(w, {S(0), S(1)});
    const detail::HbzTerms<J> d = detail::hbz_law<J, S>(p_.gains, icr.x_icr, jx, jy, jt, jc, jdc, jv, jw);
    // w' (1 - phi_w - c s'_w) = eps' + phi'_0 + c s''_0 + dc s'^2
    const S denom = S(1) - d.phi.d[1] - c * d.s_dot.d[1];
    S w_dot = eps_dot + d.phi.d[0] + c * d.s_dot.d[0] + dc * s_dot * s_dot;
    const Status status = reacquired ? Status::lost : Status::ok;
    // The affine solve is ill-conditioned only for large y_e x_icr; the
    // divisor is then kept at +-0.2 (the same guard as Hbz's implicit w).
    w_dot /= std::abs(denom) > S(0.2) ? denom : (denom < S(0) ? S(-0.2) : S(0.2));
    const S v_dot_c = clamp(v_dot, -p_.max_v_dot, p_.max_v_dot);
    const S w_dot_c = clamp(w_dot, -p_.max_omega_dot, p_.max_omega_dot);

    // Integrate: desired-speed filter, virtual target, velocity commands.
    // The filter is integrated exactly (v_d -> v_target with time constant
    // tau_d), so no accepted dt can overshoot; v_d stays within [0, V_m].
    st.v_d = clamp(v_target + (st.v_d - v_target) * std::exp(-obs.dt / p_.tau_d), S(0), v_m);
    st.target.advance(path, s_dot, obs.dt);
    st.v_cmd = clamp(v + v_dot_c * obs.dt, S(0), v_m);
    st.w_cmd = clamp(w + w_dot_c * obs.dt, -p_.max_omega, p_.max_omega);

    out.diag.lyapunov = lyap + (eps * eps + sq(v - st.v_d)) / S(2);  // V_1, eq. 4.46
    out.diag.v = sgn * st.v_cmd;
    out.diag.omega = st.w_cmd;
    out.v_dot = sgn * v_dot_c;
    out.omega_dot = w_dot_c;
    Command cmd = model_.from_body(sgn * st.v_cmd, st.w_cmd, x);
    detail::scale_pair_to(cmd.left, cmd.right, v_m);
    out.command = cmd;
    out.status = status;
    detail::finalize(model_, x, out);
    if (!all_finite(out.v_dot, out.omega_dot)) {
      out = detail::safe_output_as<Output>(model_, x, Status::numerical_error);
    }
    return out;
  }

};

}  // namespace pathctl
