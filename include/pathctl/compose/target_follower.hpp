// SPDX-License-Identifier: MIT
// pathctl - TargetFollower: the person-following system of thesis chapter 5
// as a composition of the library's parts (Figure 5.2):
//
//   target pose --> KinematicAStar on a grid around the robot (global path
//   robot -> target, replanned every global_period) --> PlannedFollower =
//   LocalPlanner (5 Hz) + HbzFollow (eq. 5.3-5.4 with the obstacle factor
//   eq. 5.2 and the desired following distance) --> tread speeds.
//
// The observation's obstacle points are the scan; points within
// `target_exclusion` of the target belong to the person and are dropped
// (a tracker labels them in a real system). When A* finds no path (start
// boxed in, target unreachable in the window) the global path is the
// straight line to the target and the step's status is `fallback`; the
// local planner still keeps the robot clear of obstacles. Without a valid
// target the robot follows the last global path to its end and stops there.
//
// Memory: the grid, the filtered scan and the local planner's workspace are
// in State and reused; the global A* search itself allocates (it runs at
// 1 Hz, not in the 50 Hz loop).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "pathctl/core/contract.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/control/hbz_follow.hpp"
#include "pathctl/plan/grid_planner.hpp"
#include "pathctl/plan/local_planner.hpp"
#include "pathctl/world/obstacle_set.hpp"
#include "pathctl/compose/planned_follower.hpp"

namespace pathctl {

/// The chapter 5 person follower: kinematic A* to a moving target, the local planner around obstacles and HbzFollow at a desired distance.
template <class Model, class Follower = HbzFollow<Model>, class Planner = LocalPlanner<Model>>
class TargetFollower {
 public:
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  /// The local planner + follower composition used inside.
  using Inner = PlannedFollower<Planner, Follower>;
  /// Result of one step: command, status, diagnostics.
  using Output = typename Inner::Output;

  /// Parameters, immutable once the object is built (defaults and units per field).
  struct Params {
    S global_period{S(1.0)};       ///< A* replanning period [s]
    S window{S(30)};               ///< side of the square grid around the robot [m]
    S resolution{S(0.2)};          ///< grid cell [m]
    S target_exclusion{S(0.8)};    ///< scan points this close to the target are the target [m]
    typename KinematicAStar<S>::Params astar{};  ///< global search (robot_radius: half the robot width is a good value)
    typename Inner::Params planned{};            ///< local replanning and goal handling
    std::size_t max_points{20000}; ///< capacity of the filtered scan

    /// Field-by-field check: the first field out of its documented range
    /// (static strings: firmware-safe).
    Validation validate() const noexcept {
      return detail::Validator("TargetFollower::Params")
          .positive("global_period", global_period)
          .positive("resolution", resolution)
          .that(is_finite(window) && window > S(2) * resolution, "window", window, "greater than 2 resolution")
          .that(window / resolution <= S(4000), "window", window, "at most 4000 resolution")
          .nonnegative("target_exclusion", target_exclusion)
          .sub("astar", astar.validate())
          .sub("planned", planned.validate())
          .result();
    }
    /// True when every field is finite and within its documented range (validate().ok()).
    bool valid() const noexcept { return validate().ok(); }
  };

  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    typename Inner::State inner{};  ///< state of the inner composition
    OccupancyGrid<S> grid{};  ///< occupancy grid of the global planner
    ObstacleSet<S> scan{};          ///< scan without the target's points
    Polyline<S> global{};           ///< current global path
    std::vector<PathSample<S>> line;  ///< straight fallback samples
    S since_global{0};  ///< time since the last global plan [s]
    bool have_global{false};  ///< a global path exists
    Status global_status{Status::not_found};  ///< last A* result (ok, or why it fell back)
    int global_plans{0};  ///< global plans so far
    int global_fallbacks{0};  ///< global plans that fell back to the straight line
  };

  /// Compose the local planner and the follower with `p`.
  TargetFollower(Planner planner, Follower follower, Params p = Params{})
      : inner_(std::move(planner), std::move(follower), following(p.planned)), p_(p) {}

  /// The parameters.
  const Params& params() const noexcept { return p_; }
  /// The inner local planner + follower.
  const Inner& inner() const noexcept { return inner_; }
  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return p_.valid() && inner_.valid(); }

  /// One control step. Status: the inner controller's (ok, fallback,
  /// blocked, goal_reached at the last global path's end when the target
  /// is lost), fallback while the global path is the straight line,
  /// invalid_params / invalid_input with a stop.
  Output operator()(const Observation<S>& obs, State& st) const {
    if (!valid()) return inner_.stop_command(obs, Status::invalid_params);
    if (detail::check_observation(obs) != Status::ok ||
        detail::check_magnitudes(obs, inner_.follower().model()) != Status::ok) {
      return inner_.stop_command(obs, Status::invalid_input);
    }
    const bool target = obs.target.valid && obs.target.pose.is_finite() && is_finite(obs.target.speed);
    filter_scan(obs, target, st);
    st.since_global += obs.dt;
    if (target && (!st.have_global || st.since_global >= p_.global_period)) plan_global(obs, st);
    if (!st.have_global) return inner_.stop_command(obs, target ? Status::not_found : Status::ok);
    Observation<S> o = obs;
    o.obstacles = &st.scan;
    Output out = inner_(o, st.global, st.inner);
    if (out.status == Status::ok && st.global_status != Status::ok) out.status = Status::fallback;
    return out;
  }

  /// The same step in the controller contract of sim::run; `path` is not
  /// used (the global path is planned to the target).
  template <class Path>
  Output operator()(const Observation<S>& obs, const Path& /*path*/, State& st) const {
    return (*this)(obs, st);
  }

 private:
  static typename Inner::Params following(typename Inner::Params p) noexcept {
    p.stop_at_blocked_goal = false;  // the goal is the person, often next to others
    return p;
  }

  void filter_scan(const Observation<S>& obs, bool target, State& st) const {
    if (st.scan.size() == 0 && st.line.capacity() == 0) {
      st.scan.reserve(p_.max_points);
      st.line.reserve(256);
    }
    st.scan.clear();
    if (obs.obstacles) {
      const ObstacleSet<S>& in = *obs.obstacles;
      const S r2 = p_.target_exclusion * p_.target_exclusion;
      for (std::size_t i = 0; i < in.size(); ++i) {
        const Vec2<S>& q = in.point(i);
        if (target && (q - obs.target.pose.position()).squared_norm() <= r2) continue;
        st.scan.add(q);
      }
    }
    st.scan.build();
  }

  void plan_global(const Observation<S>& obs, State& st) const {
    st.since_global = S(0);
    ++st.global_plans;
    const int cells = static_cast<int>(std::ceil(p_.window / p_.resolution));
    const Vec2<S> origin{obs.pose.x - p_.window / S(2), obs.pose.y - p_.window / S(2)};
    if (st.grid.width() != cells) {
      st.grid = OccupancyGrid<S>::create(cells, cells, p_.resolution, origin).value();
    } else {
      st.grid.reset(origin);
    }
    for (std::size_t i = 0; i < st.scan.size(); ++i) st.grid.mark(st.scan.point(i));
    st.grid.update_clearance();
    Pose2<S> goal = obs.target.pose;
    // A target outside the window: aim at the window's edge towards it.
    const Vec2<S> d = goal.position() - obs.pose.position();
    const S reach = p_.window / S(2) - S(2) * p_.resolution;
    if (std::abs(d.x) > reach || std::abs(d.y) > reach) {
      const S f = reach / std::max(std::abs(d.x), std::abs(d.y));
      goal = {obs.pose.x + d.x * f, obs.pose.y + d.y * f, goal.theta};
    }
    const KinematicAStar<S> astar(p_.astar);
    auto r = astar.plan(st.grid, obs.pose, goal);
    if (r && !r.value().paths.empty() && r.value().paths.front().direction() == Direction::forward) {
      st.global = std::move(r.value().paths.front());
      st.global_status = Status::ok;
    } else {
      st.global_status = r ? Status::fallback : r.error().code;
      ++st.global_fallbacks;
      // Straight line to the target.
      st.line.clear();
      const S len = distance(obs.pose.position(), goal.position());
      if (!(len > S(0.05))) {
        st.have_global = false;
        return;
      }
      const S th = std::atan2(d.y, d.x);
      const int n = std::max(2, static_cast<int>(std::ceil(len / S(0.1))));
      for (int i = 0; i <= n; ++i) {
        const S s = len * S(i) / S(n);
        st.line.push_back({obs.pose.x + s * std::cos(th), obs.pose.y + s * std::sin(th), th, S(0), S(0)});
      }
      auto p = Polyline<S>::create_from_samples(st.line);
      if (!p) {
        st.have_global = false;
        return;
      }
      st.global = std::move(p).value();
    }
    st.have_global = true;
    st.inner.path_changed();
  }

  Inner inner_;
  Params p_;
};

}  // namespace pathctl
