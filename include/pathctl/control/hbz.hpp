// SPDX-License-Identifier: MIT
// pathctl - Hbz: path following for skid-steered vehicles at high speed
// (thesis chapter 4: lateral law eq. 4.15 on the ICR model in path
// coordinates eq. 4.12, speed scheme eq. 4.33; Huskic et al. 2017).
//
// Per step:
//  1. the virtual target s (controller state) gives the errors (x_e, y_e,
//     th_e) of the robot in the path frame at s;
//  2. the speed v comes from eq. 4.33 (tread limit V_m capped at the model's,
//     Lyapunov value against epsilon, dominant tread by the turn direction),
//     limited by the goal approach;
//  3. the yaw rate solves w = th_e'(w) + c s'(w) (eq. 4.15 with
//     w = th_e' + c s'): the law is affine in w, so the fixed point is exact
//     and the law uses the very w it commands (OmegaSource::implicit). When
//     the fixed point is ill-conditioned (|1 - dF/dw| < 0.2, large y_e x_icr)
//     the previous command is used on the right-hand side instead; the
//     measured yaw rate or the previous command can also be chosen;
//  4. w is limited to +-max_omega, s advances with s' at that w;
//  5. treads from eq. 4.2, scaled together so that none exceeds V_m.
// Reverse sub-paths run the same law for the robot seen backwards (flipped
// ICR parameters, heading + pi) and negate the speed.
#pragma once

#include <algorithm>
#include <cmath>

#include "pathctl/core/contract.hpp"
#include "pathctl/detail/law_base.hpp"
#include "pathctl/detail/hbz_law.hpp"
#include "pathctl/detail/jet.hpp"
#include "pathctl/detail/virtual_target.hpp"
#include "pathctl/model/skid_steer.hpp"
#include "pathctl/path/interface.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/speed/goal.hpp"
#include "pathctl/speed/hbz_speed.hpp"

namespace pathctl {

/// Which yaw rate the right-hand side of the HBZ law uses.
enum class OmegaSource {
  implicit,          ///< the commanded w itself (exact fixed point of the affine law)
  previous_command,  ///< the previous step's command
  measured,          ///< the measured yaw rate of the observation
};

namespace detail {

/// Solve w = f(w) for the law f of eq. 4.15 (w = th_e' + c s'). f is affine
/// in w on each side of the kink where the clamp s' = max(0, ...) switches,
/// so: solve the affine equation of the piece that holds w0 (a jet seeded in
/// w gives its slope); if that solution lies on the other piece, solve that
/// piece's equation from there. The result is the exact fixed point and lies
/// on the piece whose equation it solves. Returns false when a piece is
/// ill-conditioned (|1 - df/dw| <= 0.2, large y_e x_icr) or no piece holds
/// its own solution (then no fixed point exists away from the kink).
template <class S, class F>
inline bool solve_affine_omega(F f, S w0, S& w_out) noexcept {
  using J = Jet<S, 1>;
  S w = w0;
  for (int piece = 0; piece < 2; ++piece) {
    const auto r = f(J::variable(w, 0));
    const S slope = r.omega.d[0];
    const S denom = S(1) - slope;
    if (!(std::abs(denom) > S(0.2)) || !is_finite(r.omega.v)) return false;
    const S solution = (r.omega.v - slope * w) / denom;
    if (!is_finite(solution)) return false;
    if (f(solution).s_clamped == r.s_clamped) {
      w_out = solution;
      return true;
    }
    w = solution;  // on the other piece: its equation next
  }
  return false;
}

/// The implicit yaw rate of the HBZ law f (OmegaSource::implicit; Hbz and
/// HbzFollow) [rad/s]: the fixed point w = f(w) of solve_affine_omega, and
/// where it is ill-conditioned or none exists, f at the previous command
/// w_prev [rad/s]. Near 1 - df/dw = 0 the fixed point (f - df/dw w) /
/// (1 - df/dw) passes through infinity, so its sign flips with the smallest
/// change of the state: commanding it (at the yaw-rate limit) makes the
/// loop chatter between +-max_omega step by step and leave the path (seen in
/// the test "HBZ converges on the nominal model from random starts" when
/// issue 40 asked for it; the closing note has the run).
template <class S, class F>
inline S implicit_omega(F f, S w_prev) noexcept {
  S w = S(0);
  if (solve_affine_omega<S>(f, w_prev, w)) return w;
  return f(w_prev).omega;
}

}  // namespace detail

/// Parameters; defaults are the thesis's (Summit XL, section 4.9.1).
/// (The Params of Hbz<Model>.)
template <class Model>
struct HbzParams {
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  detail::HbzGains<S> gains{};     ///< gamma 8, zeta 40, sigma 1, theta_a pi/4, k_psi 1
  S v_max{S(2.5)};                 ///< commanded V_m [m/s], capped at the model's tread limit
  S epsilon{S(0.5)};               ///< threshold on V for the speed scheme eq. 4.33
  /// Curvature preview of the speed scheme [s]: eq. 4.33 uses the largest
  /// |c| within v_m * preview metres ahead of the virtual target instead of
  /// c(s) alone, so the robot slows before a curve rather than in it (the
  /// look-ahead idea of eq. 3.6). 0 gives eq. 4.33 as printed.
  S speed_preview{S(0.4)};
  /// Keep v |c| within this fraction of max_omega, c the (previewed)
  /// curvature, so that the yaw-rate limit never makes the path
  /// infeasible; 0 disables (eq. 4.33 alone). Beyond the thesis, like the
  /// preview: eq. 4.33 knows the tread limit but not the yaw-rate limit.
  S omega_margin{S(0.8)};
  S max_omega{S(1.5)};             ///< yaw-rate limit [rad/s]
  OmegaSource omega_source{OmegaSource::implicit};  ///< yaw rate on the right-hand side of eq. 4.15
  GoalApproach<S> goal{};          ///< stop at the end of the path
  S reset_distance{S(3.0)};        ///< re-project the virtual target when the robot is farther [m]
  ProjectionParams<S> projection{};  ///< initial projection settings

  /// Field-by-field check: the first field out of its documented range
  /// (static strings: firmware-safe).
  Validation validate() const noexcept {
    return detail::Validator("Hbz::Params")
        .sub("gains", gains.validate())
        .positive("v_max", v_max)
        .positive("epsilon", epsilon)
        .nonnegative("speed_preview", speed_preview)
        .in("omega_margin", omega_margin, S(0), S(1), "in [0, 1]")
        .positive("max_omega", max_omega)
        .positive("reset_distance", reset_distance)
        .sub("goal", goal.validate())
        .result();
  }
  /// True when every field is finite and within its documented range (validate().ok()).
  bool valid() const noexcept { return validate().ok(); }
};

/// HBZ path following (Huskić, Buck and Zell 2017; thesis section 4.4, eqs.
/// 4.12-4.16, with the speed scheme of eq. 4.33) for SkidSteer (the law
/// needs the ICR model).
template <class Model>
class Hbz : public detail::LawBase<Model, HbzParams<Model>> {
  using Base = detail::LawBase<Model, HbzParams<Model>>;
  using Base::model_, Base::p_, Base::valid_;

 public:
  using typename Base::S, typename Base::Command, typename Base::Output;
  /// The parameters (HbzParams).
  using Params = HbzParams<Model>;
  static_assert(detail::is_skid_steer<Model>::value,
                "pathctl: Hbz drives SkidSteer<S> models only (the law needs the ICR model, eqs. 4.1-4.8)");

  /// Caller-owned state.
  struct State {
    detail::VirtualTarget<S> target{};  ///< virtual target s
    S omega_prev{0};            ///< previous yaw-rate command [rad/s]
    S v_prev{0};                ///< previous speed command [m/s] (driving frame)
  };

  /// A law driving `model` (required: a law without a robot does not
  /// compile) with `params` (default: the documented gains); check valid()
  /// before use.
  explicit Hbz(Model model, Params params = Params{}) noexcept
      : Base("Hbz", model, params) {}

  /// One control step.
  template <class Path>
  Output operator()(const Observation<S>& obs, const Path& path, State& st) const noexcept {
    const typename Model::State x = model_.make_state(obs.pose, obs.steering);
    static_assert(detail::PathInterface<Path, S>::ok, "pathctl: see the path-interface error above");
    if (const Status pre = this->checked(obs, path); pre != Status::ok) return detail::safe_output(model_, x, pre);
    // Never keep a non-finite state: reset it and report numerical_error.
    if (!(all_finite(st.target.s, st.omega_prev, st.v_prev))) return detail::reset_state<Output>(model_, x, st);

    const Direction dir = path.direction();
    const S sgn = direction_sign<S>(dir);
    const IcrParams<S> icr = dir == Direction::forward ? model_.params() : flipped(model_.params());
    const Pose2<S> drive = detail::driving_pose(obs.pose, dir);
    Output out;
    bool reacquired = false;
    const detail::TargetErrors<S> e =
        st.target.errors(path, obs.pose, drive, p_.projection, p_.reset_distance, reacquired);
    const S c = e.p.kappa, dc = e.p.dkappa;
    const S remaining = detail::fill_target_diag(out.diag, path, st.target.s, e, reacquired);

    // Goal (GoalApproach::at_end): within the tolerance of the end along
    // the path (remaining = L - s - x_e) and near the end point.
    if (const Status g = detail::goal_status(model_, p_.goal, remaining, path, obs); g != Status::ok) {
      out.diag.lyapunov = S(0);
      return detail::end_of_path(model_, x, out, g, path, p_.goal);
    }

    // Speed scheme (eq. 4.33) with V of the current errors and the turn
    // direction of the previous command; one refinement if w changes sign.
    const S v_m = detail::model_capped(p_.v_max, model_.limits().max_tread_speed, out.diag);
    S c_speed = c;
    if (p_.speed_preview > S(0)) {
      const S ahead = v_m * p_.speed_preview;
      const S step = std::max(ahead / S(8), S(0.05));
      Index h = st.target.segment;
      for (S d = step; d <= ahead + tiny<S>(); d += step) {
        const S k = detail::path_curvature<detail::CurvatureField::kappa>(path, st.target.s + d, h, 0);
        if (std::abs(k) > std::abs(c_speed)) c_speed = k;
      }
    }
    // The law's transcendental terms depend on the errors only: once per
    // step, for the up to seven evaluations below.
    const detail::HbzGeometry<S> geo = detail::hbz_geometry<S, S>(p_.gains, icr.x_icr, e.y_e, e.th_e, c);
    auto law_at = [&](S v) {
      return [&, v](auto w) {
        using T = decltype(w);
        return detail::hbz_terms<T, S>(p_.gains, icr.x_icr, geo, T(e.x_e), T(e.y_e), T(c), T(dc),
                                       T(v), w);
      };
    };
    // V (eq. 4.13 as corrected in detail/hbz_law.hpp) depends on u, not on w.
    const S lyap = detail::hbz_lyapunov(e.x_e, e.y_e, geo, p_.gains.sigma);
    S v = S(0), w = S(0);
    for (int pass = 0; pass < 2; ++pass) {
      const S turn = pass == 0 ? st.omega_prev : w;
      v = hbz_speed(icr, v_m, lyap, p_.epsilon, turn, c_speed);
      if (p_.omega_margin > S(0) && std::abs(c_speed) > tiny<S>()) {
        v = std::min(v, p_.omega_margin * p_.max_omega / std::abs(c_speed));
      }
      v = std::min(v, p_.goal.limit(remaining, v_m));
      w = omega_for(law_at(v), obs, st, sgn);
      if ((w >= S(0)) == (turn >= S(0))) break;
    }
    w = clamp(w, -p_.max_omega, p_.max_omega);
    // Advance the virtual target with s' at the commanded w.
    const detail::HbzTerms<S> fin = law_at(v)(w);
    st.target.advance(path, fin.s_dot, obs.dt);
    st.omega_prev = w;
    st.v_prev = v;

    out.diag.lyapunov = lyap;
    out.diag.v = sgn * v;
    out.diag.omega = w;
    // Treads (eq. 4.2) of the real robot: speed sgn * v, same yaw rate.
    Command cmd = model_.from_body(sgn * v, w, x);
    detail::scale_pair_to(cmd.left, cmd.right, v_m);
    out.command = cmd;
    out.status = reacquired ? Status::lost : Status::ok;
    detail::finalize(model_, x, out);
    return out;
  }

 private:
  template <class Law>
  S omega_for(Law law, const Observation<S>& obs, const State& st, S sgn) const noexcept {
    switch (p_.omega_source) {
      case OmegaSource::implicit:
        return detail::implicit_omega<S>(law, st.omega_prev);
      case OmegaSource::previous_command:
        return law(st.omega_prev).omega;
      case OmegaSource::measured:
        // yaw rate is the same in the driving frame
        (void)sgn;
        return law(obs.twist.omega).omega;
    }
    return law(st.omega_prev).omega;
  }

};

}  // namespace pathctl
