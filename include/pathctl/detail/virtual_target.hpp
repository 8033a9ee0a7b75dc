// SPDX-License-Identifier: MIT
// pathctl::detail - the virtual target of the HBZ family and SLPINL
// (thesis sec. 4.3: the errors are taken at an arc length s that the law
// advances with s' of eq. 4.15), shared by Hbz, HbzDynamic, HbzFollow and
// Slpinl.
#pragma once

#include <algorithm>
#include <cmath>

#include "pathctl/core/angles.hpp"
#include "pathctl/core/contract.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/path/polyline.hpp"

namespace pathctl {
namespace detail {

/// Errors of a pose in the path frame at arc length s (virtual target):
/// x_e, y_e, th_e against the direction of travel.
template <class S>
struct TargetErrors {
  PathPoint<S> p;
  S x_e, y_e, th_e;
};

template <class S, class Path>
inline TargetErrors<S> errors_at(const Path& path, S s, Index& hint, const Pose2<S>& drive_pose) noexcept {
  TargetErrors<S> e;
  e.p = path.at(s, hint);
  hint = e.p.segment;
  const S c = std::cos(e.p.theta), sn = std::sin(e.p.theta);
  const S dx = drive_pose.x - e.p.x, dy = drive_pose.y - e.p.y;
  e.x_e = c * dx + sn * dy;
  e.y_e = -sn * dx + c * dy;
  e.th_e = angle_diff(drive_pose.theta, e.p.theta);
  return e;
}

/// The virtual target of the HBZ and SLPINL laws: arc length s, owned by
/// the controller state. It starts at the robot's projection and restarts
/// there when the robot is farther than `reset_distance` from it (start far
/// away, a localization jump: re-projected from the target's place, with
/// the projection's rules for a jump) or when the state is used on a path
/// with another identity (Polyline::id()).
template <class S>
struct VirtualTarget {
  bool initialized{false};
  S s{0};                            ///< arc length [m]
  Index segment{Polyline<S>::npos};  ///< lookup hint
  ProjectionHint<S> hint{};          ///< for (re-)initialisation
  std::uint64_t on_path{0};          ///< identity of the path s belongs to (0: none yet)

  /// Errors of `drive` (the pose in the driving frame) at s; `reacquired`
  /// tells whether s was restarted.
  template <class Path>
  TargetErrors<S> errors(const Path& path, const Pose2<S>& measured, const Pose2<S>& drive,
                         const ProjectionParams<S>& proj, S reset_distance, bool& reacquired) noexcept {
    reacquired = false;
    if (initialized && path_changed(on_path, path)) {
      // A state reused on another path: s, the lookup hint and the
      // projection hint belong to the old one (issue 15.8).
      initialized = false;
      segment = Polyline<S>::npos;
      hint = ProjectionHint<S>{};
    }
    if (!initialized) {
      s = project_point(path, measured.position(), hint, proj, 0).s;
      initialized = true;
      on_path = path_id(path);
    }
    s = clamp(s, S(0), path.length());
    TargetErrors<S> e = errors_at(path, s, segment, drive);
    // Squared: a hypot less per step (the poses are finite, checked by
    // every law's precheck; a square that overflows is +inf, beyond too).
    if (e.x_e * e.x_e + e.y_e * e.y_e > reset_distance * reset_distance) {
      // Restart at the robot's projection. One that would skip more than
      // jump_reach of path ahead (a localisation jump beside another pass
      // of the path, issue 39.1) is redone from the target's place, where
      // the projection's rules for a jump apply (ProjectionParams::
      // keep_place: far ahead only when the robot has left its part of the
      // path). A restart behind the target (it ran ahead of a robot that
      // was pushed back or started off the path) only drives path again.
      const S s_old = s;
      hint = {};
      s = project_point(path, measured.position(), hint, proj, 0).s;
      if (proj.keep_place && s > s_old + std::max(proj.jump_reach, S(0))) {
        hint = hint_for(path, s_old, 0);
        s = project_point(path, measured.position(), hint, proj, 0).s;
      }
      segment = Polyline<S>::npos;
      e = errors_at(path, s, segment, drive);
      reacquired = true;
    }
    return e;
  }
  /// Advance by s' dt, never beyond the end.
  template <class Path>
  void advance(const Path& path, S s_dot, S dt) noexcept {
    s = std::min(s + s_dot * dt, path.length());
  }
};

/// Diagnostics of a virtual-target law: s [m], the errors at s, the path
/// curvature there [1/m], the length left (L - s - x_e, never negative) [m]
/// and whether s was restarted. Returns the length left [m].
template <class S, class Path>
inline S fill_target_diag(Diagnostics<S>& d, const Path& path, S s, const TargetErrors<S>& e,
                          bool reacquired) noexcept {
  d.s = s;
  d.x_e = e.x_e;
  d.y_e = e.y_e;
  d.theta_e = e.th_e;
  d.kappa = e.p.kappa;
  d.remaining = std::max(path.length() - s - e.x_e, S(0));
  d.has_lyapunov = true;
  d.reacquired = reacquired;
  return d.remaining;
}

}  // namespace detail
}  // namespace pathctl
