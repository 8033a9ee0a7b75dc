// SPDX-License-Identifier: MIT
// pathctl - Pbr: path following of skid-steered vehicles by Pentzer,
// Brennan and Reichard (2014) (thesis section 4.8, eqs. 4.55-4.58): a
// unicycle law (de Wit et al. 1993) applied to a virtual differential drive
// whose wheels are the ICRs estimated online by an EKF (IcrEkf, eq. 4.56).
//
// Virtual differential drive. A body point with x = x_icr has no lateral
// velocity (v_y = -x_icr w, eq. 4.1), so the point
//   P = Q + R(theta) q,  q = (x_icr, (y_icr_l + y_icr_r) / 2)
// between the two tread ICRs moves like a unicycle with forward speed
// v_P = v_x - q_y w. Eq. 4.58 prints q_y = (y_icr_l - y_icr_r) / 2, half the
// track; with symmetric ICRs (y_l = -y_r) the virtual drive is centred and
// that value would shift the path by half the track, so pathctl uses the
// midpoint, which is what the geometry of Figure 4.6 gives.
// The path is offset by the same vector in its own frame,
//   P'(s) = p(s) + q_x t(s) + q_y n(s),
// with p(s) and the heading of t(s) exactly as the path interpolates them
// (linear in each segment), and P is projected onto P' exactly: on each
// segment D(tau) = |P - P'(tau)|^2 is minimised by a safeguarded Newton
// iteration on D'(tau) = 0 with its exact derivatives, and the search walks
// from segment to segment from a warm start (the last foot point, or the
// robot's projection shifted by q_x) to the local minimum of D(s), to 1e-12
// in tau (detail::offset_foot). The offset is recomputed from
// the current estimate every step (the reference implementation appended the
// offset path each cycle but indexed it from the start, freezing q at its
// first estimate).
// Law (eq. 4.57): v_P = u(t) (the desired speed), and
//   w = -k1 v_P d sin(th_e) / th_e - k2 |v_P| th_e,
// with d the signed distance of P to P', th_e its heading error, and
// sin(th_e) / th_e evaluated by sinc (NaN at th_e = 0 in the reference code).
// Treads from the estimated ICR model without alphas (eq. 4.55).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "pathctl/core/contract.hpp"
#include "pathctl/detail/law_base.hpp"
#include "pathctl/detail/offset_path.hpp"
#include "pathctl/estimate/icr_ekf.hpp"
#include "pathctl/model/skid_steer.hpp"
#include "pathctl/path/interface.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/speed/goal.hpp"
#include "pathctl/speed/hbz_speed.hpp"

namespace pathctl {

/// Parameters. The thesis gives no gains; the defaults are the "tuned
/// across the speed range" set of docs/skid-steer.md.
/// (The Params of Pbr<Model>.)
template <class Model>
struct PbrParams {
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  S k1{S(2.0)};          ///< lateral gain [1/m^2]
  S k2{S(2.0)};          ///< heading gain [1/m]
  S speed{S(1.0)};       ///< desired speed u of the virtual drive [m/s]
  S max_omega{S(1.5)};   ///< yaw-rate limit [rad/s]
  bool curvature_feedforward{false};  ///< add v_P c to w (not in eq. 4.57)
  typename IcrEkf<S>::Params ekf{};   ///< the estimator
  GoalApproach<S> goal{};  ///< slow down and stop at the end of the path
  ProjectionParams<S> projection{};  ///< settings of the windowed projection onto the path

  /// Field-by-field check: the first field out of its documented range
  /// (static strings: firmware-safe).
  Validation validate() const noexcept {
    return detail::Validator("Pbr::Params")
        .positive("k1", k1)
        .positive("k2", k2)
        .positive("speed", speed)
        .positive("max_omega", max_omega)
        .sub("ekf", ekf.validate())
        .sub("goal", goal.validate())
        .result();
  }
  /// True when every field is finite and within its documented range (validate().ok()).
  bool valid() const noexcept { return validate().ok(); }
};

/// PBR path following (Pentzer, Brennan and Reichard 2014; thesis section
/// 4.8, eqs. 4.55-4.58): the ICR offset path and its IcrEkf; SkidSteer.
template <class Model>
class Pbr : public detail::LawBase<Model, PbrParams<Model>> {
  using Base = detail::LawBase<Model, PbrParams<Model>>;
  using Base::model_, Base::p_, Base::valid_;

 public:
  using typename Base::S, typename Base::Command, typename Base::Output;
  /// The parameters (PbrParams).
  using Params = PbrParams<Model>;
  static_assert(std::is_same<Command, TreadSpeeds<S>>::value, "pathctl: Pbr drives SkidSteer<S> models only (the law needs the ICR model, eqs. 4.55-4.58)");

  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    typename IcrEkf<S>::State ekf{};  ///< ICR estimate and pose filter
    ProjectionHint<S> hint{};         ///< projection of the robot on the path
    Index segment{Polyline<S>::npos};  ///< path lookup hint (segment of the last query)
    TreadSpeeds<S> last{};            ///< previous command (EKF input without encoders)
    S s_offset{0};                    ///< arc length of the foot point on the offset path [m]
    bool foot_valid{false};           ///< s_offset holds a foot point (warm start)
    std::uint64_t foot_path{0};       ///< identity of the path s_offset belongs to
    bool started{false};  ///< false until the first step
  };

  /// A law driving `model` (required: a law without a robot does not
  /// compile) with `params` (default: the documented gains); check valid()
  /// before use.
  explicit Pbr(Model model, Params params = Params{}) noexcept
      : Base("Pbr", model, params), ekf_(params.ekf) {}

  /// One control step: the command for `obs` on `path`, updating `st` (const, noexcept, no allocation).
  template <class Path>
  Output operator()(const Observation<S>& obs, const Path& path, State& st) const noexcept {
    const typename Model::State x = model_.make_state(obs.pose, obs.steering);
    static_assert(detail::PathInterface<Path, S, true>::ok, "pathctl: see the path-interface error above");
    if (const Status pre = this->checked(obs, path); pre != Status::ok) return detail::safe_output(model_, x, pre);
    // Never keep a non-finite state: reset it and report numerical_error.
    if (!(st.ekf.x.allFinite() && st.ekf.P.allFinite() && all_finite(st.last.left, st.last.right, st.s_offset))) return detail::reset_state<Output>(model_, x, st);

    // EKF: predict with the treads of the last period, correct with the pose.
    if (!st.ekf.initialized) {
      st.ekf = ekf_.init(obs.pose);
    } else {
      const TreadSpeeds<S> applied = obs.wheels.valid ? TreadSpeeds<S>{obs.wheels.left, obs.wheels.right} : st.last;
      ekf_.predict(st.ekf, applied, obs.dt);
      if (ekf_.update(st.ekf, obs.pose) != Status::ok) {
        st.ekf = ekf_.init(obs.pose);  // a singular filter restarts
      }
    }
    const Direction dir = path.direction();
    const S sgn = direction_sign<S>(dir);
    const IcrParams<S> est = ekf_.icr(st.ekf);
    const IcrParams<S> icr = dir == Direction::forward ? est : flipped(est);
    const Pose2<S> drive = detail::driving_pose(obs.pose, dir);
    const Vec2<S> q{icr.x_icr, (icr.y_icr_l + icr.y_icr_r) / S(2)};
    const Vec2<S> P = to_world(drive, q);

    // Exact projection of P onto the offset path: warm-started from the
    // last foot point while the robot stays on the same pass of the path,
    // else from the robot's projection shifted by q_x along the path.
    const Projection<S> pr = path.project(obs.pose.position(), st.hint, p_.projection);
    const bool warm = st.foot_valid && !detail::path_changed(st.foot_path, path) && !pr.reacquired &&
                      std::abs(st.s_offset - pr.s) < S(2) * (std::abs(q.x) + std::abs(q.y)) + S(1);
    const S s_start = warm ? st.s_offset : pr.s + q.x;
    const detail::OffsetFoot<S> foot = detail::offset_foot(path, P, q, s_start, st.segment, Index(4096));
    st.segment = foot.segment;
    st.s_offset = foot.s;
    st.foot_valid = true;
    st.foot_path = detail::path_id(path);
    const Vec2<S> tan = foot.tangent;
    const S th_t = tan.squared_norm() > tiny<S>() ? std::atan2(tan.y, tan.x) : foot.theta;
    const Vec2<S> r = P - foot.point;
    const S tan_len = tan.norm();
    const Vec2<S> tn = tan_len > tiny<S>() ? tan * (S(1) / tan_len) : Vec2<S>{std::cos(foot.theta), std::sin(foot.theta)};
    const S d = tn.cross(r);  // signed, positive left
    const S th_e = angle_diff(drive.theta, th_t);

    Output out;
    detail::fill_errors(out.diag, pr, obs.pose, path.length(), dir);
    out.diag.lyapunov = S(0);
    const S remaining = out.diag.remaining;
    if (const Status g = detail::goal_status(model_, p_.goal, remaining, path, obs); g != Status::ok) {
      detail::end_of_path(model_, x, out, g, path, p_.goal);
      st.last = out.command;
      return out;
    }
    const S v_lim = model_.max_speed();
    detail::model_capped(p_.speed, v_lim, out.diag);
    S v = std::min(std::min(p_.speed, v_lim), p_.goal.limit(remaining, v_lim));
    S w = -p_.k1 * v * d * sinc(th_e) - p_.k2 * std::abs(v) * th_e;  // eq. 4.57
    if (p_.curvature_feedforward) w += v * foot.kappa;
    w = clamp(w, -p_.max_omega, p_.max_omega);
    // Body speed of Q from the virtual drive's speed: v_x = v_P + q_y w.
    const S vx = v + q.y * w;
    // Treads from the estimated model (eq. 4.55, no alphas), driving frame.
    TreadSpeeds<S> drive_cmd{vx - icr.y_icr_l * w, vx - icr.y_icr_r * w};
    // Back to the real robot: reversing swaps and negates the treads.
    Command cmd = dir == Direction::forward ? drive_cmd : Command{-drive_cmd.right, -drive_cmd.left};
    out.command = cmd;
    out.diag.v = sgn * vx;
    out.diag.omega = w;
    out.status = pr.reacquired ? Status::lost : Status::ok;
    detail::finalize(model_, x, out);
    st.last = out.command;
    return out;
  }

  /// The current ICR estimate of a state.
  IcrParams<S> estimate(const State& st) const noexcept { return ekf_.icr(st.ekf); }

 private:
  IcrEkf<S> ekf_;
};

}  // namespace pathctl
