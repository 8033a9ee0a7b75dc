// SPDX-License-Identifier: MIT
// pathctl::detail - free distance along a circular arc among obstacle
// points: the distance a disc of radius r can travel with constant (v, w)
// from a pose before it touches a point (eqs. 5.7-5.10 give the arc). Shared
// by Dwa and PotentialField.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "pathctl/core/types.hpp"
#include "pathctl/world/obstacle_set.hpp"

namespace pathctl {
namespace detail {

/// Arc length [m] a disc of radius `radius` can travel from `pose` with
/// constant speed v [m/s] and yaw rate w [rad/s] before it touches a point of
/// `obstacles`, looking `horizon` metres ahead in steps of `step` metres (the
/// last free sample counts; `horizon` is returned when the arc is free). For
/// v = 0 the disc turns on the spot and the distance is its current
/// clearance (so standing still never scores as "free"). A disc that already
/// touches (after grazing between samples) may move along arcs that do not
/// bring it closer than it is: the threshold drops to its current distance.
/// `here` is the obstacles' distance from `pose` [m] (obstacles->distance),
/// which a caller rolling out many arcs from one pose computes once.
/// Samples closer to the start than `here - r` (along the arc, so also in a
/// straight line) cannot touch a point and are not queried: the result is
/// the same as querying every sample, at a fraction of the cost.
template <class S>
inline S free_distance_on_arc(const ObstacleSet<S>* obstacles, const Pose2<S>& pose, S here, S v, S w, S radius,
                              S horizon, S step) noexcept {
  if (obstacles == nullptr || obstacles->empty()) return horizon;
  const S speed = std::abs(v);
  if (!(speed > S(1e-6))) return clamp(here - radius, S(0), horizon);
  const S r = here < radius ? here - S(1e-3) : radius;
  if (!(r > S(0))) return S(0);
  // No sample of an arc of length horizon is farther than horizon from the
  // start, so when the nearest point is beyond horizon + r the arc is free.
  if (here > horizon + r) return horizon;
  const S kappa = w / speed;
  const S dir = v >= S(0) ? S(1) : S(-1);
  // The sample count is fixed in integers before the loop (at most
  // kMaxArcSamples; callers validate horizon / step far below that).
  constexpr long kMaxArcSamples = 100000;
  if (!(step > S(0)) || !(horizon > S(0))) return S(0);
  const double wanted = std::floor(static_cast<double>(horizon) / static_cast<double>(step) + 1e-9);
  const long n = wanted >= double(kMaxArcSamples) ? kMaxArcSamples : static_cast<long>(wanted);
  // Every sample within arc length (here - r) of the start is at least r
  // from every point (a chord is no longer than its arc): the first sample
  // that can touch is the first one beyond that, with a margin of a
  // micrometre (and a relative one) for the rounding of the sampled poses.
  const S margin = S(1e-6) + S(64) * std::numeric_limits<S>::epsilon() * (std::abs(pose.x) + std::abs(pose.y) + horizon);
  // Samples j = 1, 2, ... (at most n) after a point whose arc length j step
  // is strictly less than `free_arc`: those a skip may pass over.
  auto inside = [&](S free_arc) {
    if (!(free_arc > step)) return 0L;
    long c = static_cast<long>(std::min(std::floor(static_cast<double>(free_arc) / static_cast<double>(step)),
                                        static_cast<double>(n)));
    if (S(c) * step >= free_arc) --c;
    return c;
  };
  long k = inside(here - r - margin) + 1;
  S travelled = k > 1 ? S(k - 1) * step : S(0);
  // The same argument at every sample queried: its distance to the points
  // (looked up no farther than eight steps beyond r) frees the samples that
  // follow within that distance less r. Each sample queried is decided by
  // ObstacleSet::probe: any_within's answer (its cells first, stopping at
  // the first point within r), and otherwise that distance, in one look.
  const S reach = r + S(8) * step;
  const S cos_theta = std::cos(pose.theta), sin_theta = std::sin(pose.theta);
  for (; k <= n; ++k) {
    const S d = S(k) * step;
    // Exact arc (eqs. 5.8 / 5.10): unit speed along curvature kappa for d metres.
    const Pose2<S> p = integrate_twist(pose, cos_theta, sin_theta, Twist2<S>{dir, S(0), kappa}, d);
    S clear = reach;
    if (obstacles->probe(p.position(), r, reach, clear)) return travelled;
    travelled = d;
    const long skip = std::min(inside(clear - r - margin), n - k);
    if (skip > 0) {
      k += skip;
      travelled = S(k) * step;
    }
  }
  return horizon;
}

/// As above, the distance from `pose` to the obstacles computed here.
template <class S>
inline S free_distance_on_arc(const ObstacleSet<S>* obstacles, const Pose2<S>& pose, S v, S w, S radius, S horizon,
                              S step) noexcept {
  if (obstacles == nullptr || obstacles->empty()) return horizon;
  return free_distance_on_arc(obstacles, pose, obstacles->distance(pose.position()), v, w, radius, horizon, step);
}

}  // namespace detail
}  // namespace pathctl
