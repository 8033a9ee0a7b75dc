// SPDX-License-Identifier: MIT
// pathctl - HbzFollow: target (person) following with the HBZ law (thesis
// section 5.4, eqs. 5.2-5.4).
//
// The target's arc length s_p on the path (its windowed projection) and the
// virtual target s give the curvilinear distance Ds = s_p - s and the
// following error e_p = Ds - l(t), l the desired distance. Along the HBZ law
// e_p' = v_p - (v_x cos th_e + x_icr w sin th_e + gamma x_e) - l'   (eq. 5.3)
// and the speed law
//   v_x = (v_p - x_icr w sin th_e - gamma x_e - l' + k_e e_p) / cos th_e   (eq. 5.4)
// makes e_p' = -k_e e_p. That v_x is the V_m given to the speed scheme
// eq. 4.33, whose output is restrained by the obstacle factor eq. 5.2.
//
// Choices beyond the printed equations, each documented:
//  * eq. 5.4 divides by cos th_e: the divisor is kept >= cos_min (0.3 by
//    default) so the speed stays bounded near th_e = +-pi/2;
//  * eq. 4.33 returns alpha V_m / (1 + |y c|), less than V_m, so "V_m = v_x"
//    would make the robot slower than eq. 5.4 asks and leave a following
//    error; pathctl inverts the small-error branch, V_m = v_x (1 + |y c|) /
//    alpha, capped at the tread limit, so that the scheme returns v_x;
//  * the robot never overtakes: v_x >= 0, and it stops when its own arc
//    length comes within `min_gap` of the target's;
//  * a target ahead of the path's end (e.g. a short local path of the
//    planner) has s_p = path length + its distance from the end.
// The previous step's yaw rate is used in eq. 5.4 (w is computed after v).
#pragma once

#include <algorithm>
#include <cmath>

#include "pathctl/core/contract.hpp"
#include "pathctl/detail/law_base.hpp"
#include "pathctl/path/interface.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/control/hbz.hpp"
#include "pathctl/detail/hbz_law.hpp"
#include "pathctl/speed/hbz_speed.hpp"
#include "pathctl/speed/obstacle_factor.hpp"

namespace pathctl {

/// Parameters, immutable once the object is built (defaults and units per field).
/// (The Params of HbzFollow<Model>.)
template <class Model>
struct HbzFollowParams {
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  HbzParams<Model> hbz{};  ///< lateral law and speed scheme (hbz.v_max caps the speed)
  S distance{S(3.0)};   ///< desired curvilinear distance l [m]
  S k_e{S(1.0)};        ///< following gain k_e [1/s]
  S cos_min{S(0.3)};    ///< lower bound of cos th_e in eq. 5.4
  S min_gap{S(1.0)};    ///< stop when the robot is this close behind the target along the path [m]
  ObstacleFactor<S> obstacle{};  ///< eq. 5.2

  /// Field-by-field check: the first field out of its documented range
  /// (static strings: firmware-safe).
  Validation validate() const noexcept {
    return detail::Validator("HbzFollow::Params")
        .sub("hbz", hbz.validate())
        .positive("distance", distance)
        .positive("k_e", k_e)
        .that(is_finite(cos_min) && cos_min > S(0) && cos_min <= S(1), "cos_min", cos_min, "in (0, 1]")
        .nonnegative("min_gap", min_gap)
        .that(min_gap < distance, "min_gap", min_gap, "less than distance")
        .sub("obstacle", obstacle.validate())
        .result();
  }
  /// True when every field is finite and within its documented range (validate().ok()).
  bool valid() const noexcept { return validate().ok(); }
};

/// HBZ (Huskić, Buck and Zell) following a moving target along a path at a desired distance (thesis eqs. 5.2-5.4); SkidSteer.
template <class Model>
class HbzFollow : public detail::LawBase<Model, HbzFollowParams<Model>> {
  using Base = detail::LawBase<Model, HbzFollowParams<Model>>;
  using Base::model_, Base::p_, Base::valid_;

 public:
  using typename Base::S, typename Base::Command, typename Base::Output;
  /// The parameters (HbzFollowParams).
  using Params = HbzFollowParams<Model>;
  static_assert(detail::is_skid_steer<Model>::value,
                "pathctl: HbzFollow drives SkidSteer<S> models only (the law needs the ICR model, eqs. 4.1-4.8)");

  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    detail::VirtualTarget<S> target{};  ///< virtual target s (thesis sec. 4.3)
    ProjectionHint<S> target_hint{};  ///< projection of the followed target
    S omega_prev{0};  ///< previous yaw-rate command [rad/s]
    S distance_prev{0};   ///< l of the previous step, for l'
    bool started{false};  ///< false until the first step
  };

  /// A law driving `model` (required: a law without a robot does not
  /// compile) with `params` (default: the documented gains); check valid()
  /// before use.
  explicit HbzFollow(Model model, Params params = Params{}) noexcept
      : Base("HbzFollow", model, params) {}

  /// One step with the desired distance of the parameters.
  template <class Path>
  Output operator()(const Observation<S>& obs, const Path& path, State& st) const noexcept {
    return step(obs, path, st, p_.distance);
  }

  /// One step with a time-varying desired distance l(t) [m] (l' is taken
  /// from the change since the previous step).
  template <class Path>
  Output step(const Observation<S>& obs, const Path& path, State& st, S desired) const noexcept {
    static_assert(detail::PathInterface<Path, S>::ok, "pathctl: see the path-interface error above");
    const typename Model::State x = model_.make_state(obs.pose, obs.steering);
    if (!valid_) return detail::safe_output(model_, x, Status::invalid_params);
    if (detail::check_observation(obs) != Status::ok || detail::check_magnitudes(obs, model_) != Status::ok ||
        !is_finite(desired) || !(desired > S(0))) {
      return detail::safe_output(model_, x, Status::invalid_input);
    }
    if (path.empty()) return detail::safe_output(model_, x, Status::empty_path);
    // Never keep a non-finite state: reset it and report numerical_error.
    if (!all_finite(st.target.s, st.omega_prev, st.distance_prev)) return detail::reset_state<Output>(model_, x, st);
    const auto& hp = p_.hbz;
    const IcrParams<S> icr = model_.params();  // forward driving only
    bool reacquired = false;
    const detail::TargetErrors<S> e =
        st.target.errors(path, obs.pose, obs.pose, hp.projection, hp.reset_distance, reacquired);
    const S c = e.p.kappa, dc = e.p.dkappa;
    Output out;
    detail::fill_target_diag(out.diag, path, st.target.s, e, reacquired);
    if (!obs.target.valid || !obs.target.pose.is_finite() || !is_finite(obs.target.speed)) {
      // Nobody to follow: stop and hold position.
      out.command = model_.stop(x);
      out.status = Status::not_found;
      st.omega_prev = S(0);
      detail::finalize(model_, x, out);
      return out;
    }
    const S l_dot = st.started ? (desired - st.distance_prev) / obs.dt : S(0);
    st.distance_prev = desired;
    st.started = true;
    // A target beyond the path's end (a short local path) counts the
    // straight distance from the end on top of the path length.
    const Projection<S> tp = detail::project_point(path, obs.target.pose.position(), st.target_hint, hp.projection, 0);
    S s_p = tp.s;
    if (path.length() - tp.s < S(1e-6)) {
      const auto end = path.at(path.length());
      const Vec2<S> d = obs.target.pose.position() - end.position();
      const S ahead = d.x * std::cos(end.theta) + d.y * std::sin(end.theta);
      if (ahead > S(0)) s_p += std::hypot(d.x, d.y);
    }
    const S e_p = (s_p - st.target.s) - desired;
    const S gap = s_p - (st.target.s + e.x_e);  // robot's own arc length behind the target
    // The law's transcendental terms depend on the errors only: once per
    // step (sin and cos th_e for eq. 5.4 too).
    const detail::HbzGeometry<S> geo = detail::hbz_geometry<S, S>(hp.gains, icr.x_icr, e.y_e, e.th_e, c);
    // Eq. 5.4 with the previous yaw rate and a guarded cos th_e.
    const S wp = st.omega_prev;
    const S cos_g = std::max(geo.ct, p_.cos_min);
    S v_x = (obs.target.speed - icr.x_icr * wp * geo.st - hp.gains.gamma * e.x_e - l_dot + p_.k_e * e_p) /
            cos_g;
    const S v_cap = detail::model_capped(hp.v_max, model_.max_speed(), out.diag);
    v_x = clamp(v_x, S(0), v_cap);
    if (gap < p_.min_gap) v_x = S(0);
    // V_m for eq. 4.33 such that its small-error branch returns v_x.
    const S tread_limit = model_.limits().max_tread_speed;
    const S lyap = detail::hbz_lyapunov(e.x_e, e.y_e, geo, hp.gains.sigma);
    out.diag.lyapunov = lyap;
    const bool left = wp >= S(0);
    const S alpha = left ? icr.alpha_r : icr.alpha_l;
    const S y_dom = left ? icr.y_icr_r : icr.y_icr_l;
    const S v_m = std::min(v_x * (S(1) + std::abs(y_dom * c)) / alpha, tread_limit);
    S v = v_x > S(0) ? hbz_speed(icr, v_m, lyap, hp.epsilon, wp, c) : S(0);
    v *= p_.obstacle(obs.obstacle);  // eq. 5.2
    // Lateral law (eq. 4.15) at this speed; implicit w as in Hbz.
    auto law = [&, v](auto w) {
      using T = decltype(w);
      return detail::hbz_terms<T, S>(hp.gains, icr.x_icr, geo, T(e.x_e), T(e.y_e), T(c), T(dc),
                                     T(v), w);
    };
    S w = clamp(detail::implicit_omega<S>(law, wp), -hp.max_omega, hp.max_omega);
    if (!(v > S(1e-3))) w = S(0);  // waiting: no turning on the spot
    st.target.advance(path, law(w).s_dot, obs.dt);
    st.omega_prev = w;
    out.diag.v = v;
    out.diag.omega = w;
    Command cmd = model_.from_body(v, w, x);
    detail::scale_pair_to(cmd.left, cmd.right, std::max(v_m, S(1e-3)));
    out.command = cmd;
    out.status = reacquired ? Status::lost : Status::ok;
    detail::finalize(model_, x, out);
    return out;
  }

};

}  // namespace pathctl
