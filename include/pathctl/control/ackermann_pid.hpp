// SPDX-License-Identifier: MIT
// pathctl - AckermannPid: the PID line follower of thesis section 6.4.4
// (eq. 6.22) for Ackermann robots.
//
// Waypoints are taken every `waypoint_spacing` metres along the path. The
// line runs through the next waypoint wp_n ahead of the robot and the one
// before it, wp_{n-1}. The front and rear axle centres are predicted
// `dead_time` seconds ahead with the bicycle model at the current speed and
// steering, their signed distances to the line (positive left) are e_f and
// e_r, and
//   e = -(k1 e_f + k2 e_r) + wrap(theta_t - theta)                 (eq. 6.22)
// (the thesis writes k1 e_f + k2 e_r with the distances signed the other
// way) is the error a Pid turns into the steering angle. The next waypoint
// advances when the predicted rear axle passes the normal of the line at
// wp_n; at the end of the path wp_n stays the end point. Reverse sub-paths
// run the same law for the robot seen backwards with the axles' roles
// swapped and the steering negated.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "pathctl/core/contract.hpp"
#include "pathctl/detail/law_base.hpp"
#include "pathctl/control/pid.hpp"
#include "pathctl/model/bicycle.hpp"
#include "pathctl/path/interface.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/speed/cruise.hpp"

namespace pathctl {

/// Parameters, immutable once the object is built (defaults and units per field).
/// (The Params of AckermannPid<Model>.)
template <class Model>
struct AckermannPidParams {
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  S k1{S(2.0)};                ///< weight of the front-axle distance [rad/m]
  S k2{S(0.5)};                ///< weight of the rear-axle distance [rad/m]
  S dead_time{S(0.3)};         ///< prediction horizon [s], >= 0
  S waypoint_spacing{S(0.5)};  ///< distance between waypoints along the path [m], > 0
  /// Steering PID (kp 1, ki 1 1/s, kd 0.05 s, tau_d 0.05 s); its output
  /// limits are intersected with the model's steering limit.
  typename Pid<S>::Params pid{default_pid()};
  Cruise<S> cruise{};  ///< desired speed, lateral-acceleration limit, goal approach
  ProjectionParams<S> projection{};  ///< settings of the windowed projection onto the path

  /// The default PID of the steering loop: kp 1, ki 1 [1/s], kd 0.05 [s],
  /// derivative filter 0.05 s (tuned on the Gloin scenarios, docs/car-like.md).
  static typename Pid<S>::Params default_pid() noexcept {
    typename Pid<S>::Params p;
    p.kp = S(1.0);
    p.ki = S(1.0);
    p.kd = S(0.05);
    p.tau_d = S(0.05);
    return p;
  }

  /// Field-by-field check: the first field out of its documented range
  /// (static strings: firmware-safe).
  Validation validate() const noexcept {
    return detail::Validator("AckermannPid::Params")
        .nonnegative("k1", k1)
        .nonnegative("k2", k2)
        .that(k1 + k2 > S(0), "k2", k2, "such that k1 + k2 > 0")
        .nonnegative("dead_time", dead_time)
        .positive("waypoint_spacing", waypoint_spacing)
        .sub("pid", pid.validate())
        .sub("cruise", cruise.validate())
        .result();
  }
  /// True when every field is finite and within its documented range (validate().ok()).
  bool valid() const noexcept { return validate().ok(); }
};

/// PID steering on the weighted front and rear axle errors to a waypoint line, with a dead-time prediction (thesis eq. 6.22); Bicycle and BiSteer.
template <class Model>
class AckermannPid : public detail::LawBase<Model, AckermannPidParams<Model>> {
  using Base = detail::LawBase<Model, AckermannPidParams<Model>>;
  using Base::model_, Base::p_, Base::valid_;

 public:
  using typename Base::S, typename Base::Command, typename Base::Output;
  /// The parameters (AckermannPidParams).
  using Params = AckermannPidParams<Model>;
  static_assert(std::is_same<Command, SteerCommand<S>>::value, "pathctl: AckermannPid drives Bicycle<S> and BiSteer<S> models only (eq. 6.22 steers)");

  /// The default PID of the steering loop (AckermannPidParams::default_pid).
  static typename Pid<S>::Params default_pid() noexcept { return Params::default_pid(); }

  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    ProjectionHint<S> hint{};  ///< windowed projection hint
    typename Pid<S>::State pid{};  ///< the steering PID's state
    Index segment{Polyline<S>::npos};  ///< path lookup hint (segment of the last query)
    S s_next{-1};  ///< arc length of wp_n (-1: not yet chosen)
    TurnCheck<S> turn{};  ///< how far the path was checked for turns tighter than the robot can (car-like models)
    /// The waypoint line wp_{n-1} -> wp_n of the last step, kept while wp_n
    /// stays (most steps): s_next it was made for (-1: none) [m], wp_{n-1}
    /// [m], its unit direction [-] and heading [rad].
    S line_s{-1};
    Vec2<S> line_from{};     ///< wp_{n-1} of the kept line [m]
    Vec2<S> line_dir{};      ///< unit direction of the kept line [-]
    S line_heading{0};       ///< heading of the kept line [rad]
  };

  /// A law driving `model` (required: a law without a robot does not
  /// compile) with `params` (default: the documented gains); check valid()
  /// before use.
  explicit AckermannPid(Model model, Params params = Params{}) noexcept
      : Base("AckermannPid", model, params), pid_(steering_pid(model, params.pid)) {}

  /// One control step: the command for `obs` on `path`, updating `st` (const, noexcept, no allocation).
  template <class Path>
  Output operator()(const Observation<S>& obs, const Path& path, State& st) const noexcept {
    const typename Model::State x = model_.make_state(obs.pose, obs.steering);
    static_assert(detail::PathInterface<Path, S>::ok, "pathctl: see the path-interface error above");
    if (const Status pre = this->checked(obs, path); pre != Status::ok) return detail::safe_output(model_, x, pre);
    // Never keep a non-finite state: reset it and report numerical_error.
    if (!(is_finite(st.s_next))) return detail::reset_state<Output>(model_, x, st);
    const Direction dir = path.direction();
    const bool fwd = dir == Direction::forward;
    if (detail::path_changed(st.hint.path, path)) {  // the waypoint memory belongs to another path
      st.s_next = S(-1);
      st.segment = Polyline<S>::npos;
      st.line_s = S(-1);
    }
    const Projection<S> pr = path.project(obs.pose.position(), st.hint, p_.projection);
    Output out;
    detail::fill_errors(out.diag, pr, obs.pose, path.length(), dir);
    if (const Status g = detail::goal_status(model_, p_.cruise.goal, out.diag.remaining, path, obs); g != Status::ok) {
      return detail::end_of_path(model_, x, out, g, path, p_.cruise.goal);
    }
    // A turn ahead tighter than a car-like robot can drive: cut it slowly, or stop before it.
    S to_stop = out.diag.remaining;
    S v_top = model_.max_speed();  // capped while cutting a tight turn
    if (const Status f = detail::turn_limit(model_, path, p_.cruise, out.diag, to_stop, v_top, st.turn); f != Status::ok) {
      return detail::stop_at_goal(model_, x, out, f);
    }
    detail::model_capped(p_.cruise.speed, model_.max_speed(), out.diag);
    const S v = p_.cruise(v_top, to_stop, pr.kappa);
    // Prediction over the dead time with the current steering (flipped
    // frame when reversing: the robot seen backwards moves forwards with
    // curvature minus the real one).
    const S sgn = fwd ? S(1) : S(-1);
    const Pose2<S> drive = detail::driving_pose(obs.pose, dir);
    const S kappa_drive = sgn * model_.curvature(clamp(obs.steering, -model_.limits().max_steer, model_.limits().max_steer));
    const Pose2<S> pred = integrate_twist(drive, Twist2<S>{v, S(0), v * kappa_drive}, p_.dead_time);
    // Leading (driving-frame front) and trailing axles of the prediction.
    const S cp = std::cos(pred.theta), sp = std::sin(pred.theta);  // once for both axles
    const Vec2<S> lead = to_world(pred, cp, sp, Vec2<S>{leading_offset(fwd), S(0)});
    const Vec2<S> trail = to_world(pred, cp, sp, Vec2<S>{trailing_offset(fwd), S(0)});
    // Waypoint line: wp_n is the first waypoint ahead of the projected
    // trailing axle; it never moves backwards.
    const S L = path.length(), h = p_.waypoint_spacing;
    ProjectionHint<S> tmp = st.hint;
    const S s_trail = detail::project_point(path, trail, tmp, p_.projection, 0).s;  // its arc length only
    S s_n = std::min(std::ceil((s_trail + tiny<S>()) / h) * h, L);
    if (s_n < st.s_next) s_n = st.s_next;
    st.s_next = s_n;
    // The line is a function of s_n alone: made again only when wp_n moves.
    if (!(st.line_s == s_n && all_finite(st.line_from.x, st.line_from.y, st.line_dir.x, st.line_dir.y, st.line_heading))) {
      const S s_prev = std::max(s_n - h, S(0));
      const PathPoint<S> a = path.at(s_prev, st.segment);
      const PathPoint<S> b = path.at(s_n, a.segment);
      st.segment = a.segment;
      Vec2<S> dir_line = b.position() - a.position();
      const S len = dir_line.norm();
      if (!(len > tiny<S>())) dir_line = {std::cos(b.theta), std::sin(b.theta)};
      else dir_line = dir_line * (S(1) / len);
      st.line_s = s_n;
      st.line_from = a.position();
      st.line_dir = dir_line;
      st.line_heading = std::atan2(dir_line.y, dir_line.x);
    }
    const Vec2<S> from = st.line_from, dir_line = st.line_dir;
    const S theta_t = st.line_heading;
    auto dist = [&](const Vec2<S>& p) { return dir_line.cross(p - from); };  // positive left
    const S e_f = dist(lead), e_r = dist(trail);
    const S e = -(p_.k1 * e_f + p_.k2 * e_r) + angle_diff(theta_t, pred.theta);  // eq. 6.22
    // PID on e with the derivative on the error (the "measurement" is -e).
    const S phi_drive = pid_.update(e, -e, obs.dt, st.pid);
    if (st.pid.fault) return detail::safe_output(model_, x, Status::numerical_error);  // state was reset
    const S phi = fwd ? phi_drive : -phi_drive;
    out.command = {sgn * v, phi};
    out.diag.v = sgn * v;
    out.diag.omega = sgn * v * model_.curvature(clamp(phi, -model_.limits().max_steer, model_.limits().max_steer));
    out.status = pr.reacquired ? Status::lost : Status::ok;
    detail::finalize(model_, x, out);
    return out;
  }

 private:
  // In the driving frame the leading axle is ahead: the front axle when
  // driving forwards, the rear axle when reversing. Offsets along the
  // driving heading from the reference point [m]: positive ahead of it for the
  // leading axle, behind it (negative) for the trailing one.
  S leading_offset(bool fwd) const noexcept {
    const S L = model_.wheelbase();
    if constexpr (std::is_same<Model, BiSteer<S>>::value) return L / S(2);
    return fwd ? L : S(0);
  }
  S trailing_offset(bool fwd) const noexcept {
    const S L = model_.wheelbase();
    if constexpr (std::is_same<Model, BiSteer<S>>::value) return -L / S(2);
    return fwd ? S(0) : -L;
  }

  static typename Pid<S>::Params steering_pid(const Model& m, typename Pid<S>::Params p) noexcept {
    p.out_min = std::max(p.out_min, -m.limits().max_steer);
    p.out_max = std::min(p.out_max, m.limits().max_steer);
    return p;
  }

  Pid<S> pid_;
};

}  // namespace pathctl
