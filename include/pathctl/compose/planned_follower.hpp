// SPDX-License-Identifier: MIT
// pathctl - PlannedFollower: a local planner and a path follower composed
// into one controller (thesis section 5.2: global path -> local planner ->
// path-following control).
//
// Every `replan_period` seconds (and whenever there is no plan) the planner
// plans from the measured pose along the global path among the
// observation's obstacle points; the follower then follows the local path.
// The controller reports the progress along the *global* path and returns
// goal_reached at its end, blocked (with a stop) when the planner finds no
// valid motion, and fallback while it drives a non-restructured tree path.
// The planner's workspace is allocated by reserve(state), or else by the
// first call whatever its outcome (even one rejected for bad input), so no
// later step allocates. A global path with another identity
// (Polyline::id()) than the one planned on triggers a replan.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>

#include "pathctl/core/contract.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/plan/local_planner.hpp"
#include "pathctl/world/obstacle_set.hpp"
#include "pathctl/speed/goal.hpp"

namespace pathctl {

/// A local planner and a path follower as one controller (thesis sec. 5.2): replans a local path around obstacles, follows it, reports progress on the global path.
template <class Planner, class Follower>
class PlannedFollower {
 public:
  /// Scalar type (float or double).
  using S = typename Follower::S;
  /// Result of one step: command, status, diagnostics.
  using Output = typename Follower::Output;

  /// Parameters, immutable once the object is built (defaults and units per field).
  struct Params {
    S replan_period{S(0.2)};  ///< [s] (5 Hz)
    /// End of the global path (GoalApproach::at_end); its lateral_tolerance
    /// is 2 m here (an end point next to an obstacle is passed at a margin).
    GoalApproach<S> goal{default_goal()};
    /// A goal inside an obstacle within the planning horizon (planner status
    /// not_found) stops the robot; false: drive the partial path that stops
    /// short of it (target following, where the goal is a person).
    bool stop_at_blocked_goal{true};
    ProjectionParams<S> projection{};  ///< settings of the windowed projection onto the path
    /// Field-by-field check: the first field out of its documented range
    /// (static strings: firmware-safe).
    Validation validate() const noexcept {
      return detail::Validator("PlannedFollower::Params")
          .positive("replan_period", replan_period)
          .sub("goal", goal.validate())
          .result();
    }
    /// True when every field is finite and within its documented range (validate().ok()).
    bool valid() const noexcept { return validate().ok(); }
    /// The default goal: GoalApproach with lateral_tolerance 2 m.
    static GoalApproach<S> default_goal() noexcept {
      GoalApproach<S> g;
      g.lateral_tolerance = S(2);
      return g;
    }
  };

  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    typename Planner::Workspace ws{};  ///< the planner's working memory (reserve())
    typename Follower::State follower{};  ///< the follower's state on the local path
    ProjectionHint<S> global{};  ///< projection hint on the global path
    S since_plan{0};  ///< time since the last replan [s]
    bool have_plan{false};  ///< a local path is being followed
    Status plan_status{Status::not_found};  ///< status of the last replan
    int replans{0};  ///< replans so far
    bool reserved{false};  ///< the workspace has its capacity (reserve())
    bool aligning{false};  ///< turning in place to face the direction of travel before the first plan (robots that can)

    /// Call when the global path was replaced: forget its projection and
    /// replan at the next step (the workspace is kept).
    void path_changed() noexcept {
      global = ProjectionHint<S>{};
      have_plan = false;
    }
  };

  /// Compose `planner` and `follower` with `params`.
  PlannedFollower(Planner planner, Follower follower, Params params = Params{})
      : planner_(std::move(planner)), follower_(std::move(follower)), p_(params) {}

  /// The planner.
  const Planner& planner() const noexcept { return planner_; }
  /// The follower.
  const Follower& follower() const noexcept { return follower_; }
  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return planner_.valid() && follower_.valid() && p_.valid(); }

  /// Give `st` the planner's working memory: the one call that allocates.
  /// operator() calls it itself on its first call if it was not called.
  void reserve(State& st) const {
    st.ws.reserve(planner_.params());
    st.reserved = true;
  }

  /// One step: replan when due, follow the local path, report progress on `global`.
  template <class Path>
  Output operator()(const Observation<S>& obs, const Path& global, State& st) const noexcept {
    if (!st.reserved && planner_.valid()) reserve(st);  // first call only, before any check
    const Status pre = detail::precheck(valid(), obs, global, follower_.model());
    if (pre != Status::ok) return stop_command(obs, pre);
    if (detail::path_changed(st.global.path, global)) st.have_plan = false;  // planned on another path
    const Projection<S> gp = global.project(obs.pose.position(), st.global, p_.projection);
    const S remaining = std::max(global.length() - gp.s, S(0));
    if (const Status g = detail::goal_status(follower_.model(), p_.goal, remaining, global, obs); g != Status::ok) {
      Output out = stop_command(obs, g);
      detail::fill_errors(out.diag, gp, obs.pose, global.length(), global.direction());
      const auto& m = follower_.model();
      detail::end_of_path(m, m.make_state(obs.pose, is_finite(obs.steering) ? obs.steering : S(0)), out, g, global,
                          p_.goal);
      return checked(obs, out);
    }
    // A robot that can turn in place and starts facing against the
    // direction of travel (more than 90 degrees off) first turns to face it
    // (until within 45 degrees; Status::fallback): the local planner's
    // forward arcs would otherwise all lead backwards along the path, and
    // the robot would follow the path the wrong way round. Only before the
    // first plan: later, a heading far from the projection's tangent is the
    // robot cutting a tight turn.
    if constexpr (!detail::has_turning_limit<std::decay_t<decltype(follower_.model())>>::value) {
      const S ref = global.direction() == Direction::forward ? gp.theta : gp.theta + pi<S>();
      const S off = angle_diff(ref, obs.pose.theta);
      if (st.replans == 0 && std::abs(off) > pi<S>() / S(2)) st.aligning = true;
      if (std::abs(off) < pi<S>() / S(4)) st.aligning = false;
      if (st.aligning) {
        const auto& m = follower_.model();
        const auto x = m.make_state(obs.pose, is_finite(obs.steering) ? obs.steering : S(0));
        Output out = stop_command(obs, Status::fallback);
        detail::fill_errors(out.diag, gp, obs.pose, global.length(), global.direction());
        out.command = m.saturate(m.from_body(S(0), clamp(S(2) * off, -m.max_omega(), m.max_omega()), x), x);
        const Twist2<S> tw = m.body_twist(x, out.command);
        out.diag.v = tw.vx;
        out.diag.omega = tw.omega;
        out.status = Status::fallback;
        st.have_plan = false;  // plan afresh once facing the way
        return checked(obs, out);
      }
    }
    st.since_plan += obs.dt;
    if (!st.have_plan || st.since_plan >= p_.replan_period) {
      const ObstacleSet<S>& obstacles = obs.obstacles ? *obs.obstacles : none_;
      const S speed = std::hypot(obs.twist.vx, obs.twist.vy);
      st.plan_status = planner_.plan(obs.pose, speed, global, obstacles, st.ws, &st.global);
      ++st.replans;
      st.since_plan = S(0);
      if (st.plan_status == Status::not_found && !p_.stop_at_blocked_goal) st.plan_status = Status::fallback;
      if (st.plan_status == Status::ok || st.plan_status == Status::fallback) {
        st.have_plan = true;
        st.follower = typename Follower::State{};
      } else {
        st.have_plan = false;
      }
    }
    if (!st.have_plan) {
      Output out = stop_command(obs, st.plan_status == Status::blocked ? Status::blocked : st.plan_status);
      detail::fill_errors(out.diag, gp, obs.pose, global.length(), global.direction());
      return checked(obs, out);
    }
    Output out = follower_(obs, st.ws.path, st.follower);
    if (out.status == Status::goal_reached) {
      // The local path ran out before a replan: plan again next step.
      st.have_plan = false;
      out.status = Status::ok;
    }
    // Progress is measured on the global path.
    const S v = out.diag.v, w = out.diag.omega, lyap = out.diag.lyapunov;
    const bool has = out.diag.has_lyapunov;
    detail::fill_errors(out.diag, gp, obs.pose, global.length(), global.direction());
    out.diag.v = v;
    out.diag.omega = w;
    out.diag.lyapunov = lyap;
    out.diag.has_lyapunov = has;
    if (out.status == Status::ok && st.plan_status == Status::fallback) out.status = Status::fallback;
    // The progress is the global projection's: when it re-acquired (the
    // robot far from its pass), the step says so.
    if (gp.reacquired && (out.status == Status::ok || out.status == Status::fallback)) out.status = Status::lost;
    return checked(obs, out);
  }

  /// A stop command of the follower's model at the observed pose, with status s.
  Output stop_command(const Observation<S>& obs, Status s) const noexcept {
    const auto& m = follower_.model();
    return detail::safe_output_as<Output>(m, m.make_state(obs.pose, is_finite(obs.steering) ? obs.steering : S(0)), s);
  }

 private:
  // The contract's last check on every return: errors against the global
  // path can overflow for a finite but absurd pose (1e307 m away); the
  // step then reports numerical_error with the stop command.
  Output checked(const Observation<S>& obs, const Output& out) const noexcept {
    if (detail::diagnostics_finite(out.diag) && detail::command_finite(out.command)) return out;
    return stop_command(obs, Status::numerical_error);
  }

  Planner planner_;
  Follower follower_;
  Params p_;
  ObstacleSet<S> none_{};  ///< used when the observation has no obstacle points
};

}  // namespace pathctl
