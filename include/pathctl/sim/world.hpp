// SPDX-License-Identifier: MIT
// pathctl::sim - static obstacles of simulated worlds: circles and oriented
// boxes, their clearance to a robot footprint, the nearest-obstacle
// observation and a simulated 2-D scan of their outlines.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "pathctl/core/contract.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/world/footprint.hpp"

namespace pathctl {
namespace sim {

/// A static obstacle: a circle (radius > 0) or an oriented box.
template <class S>
struct Obstacle {
  /// Obstacle shapes.
  enum class Kind {
    circle,  ///< a disc
    box      ///< a rotated rectangle
  };
  Kind kind{Kind::circle};  ///< shape of the obstacle
  Vec2<S> center{};    ///< centre [m]
  S radius{0};         ///< circle radius [m]
  S half_x{0};         ///< box half length along its own x [m]
  S half_y{0};         ///< box half width along its own y [m]
  S angle{0};          ///< box orientation [rad]

  /// A circle of radius r [m] at c [m].
  static Obstacle circle(Vec2<S> c, S r) { return {Kind::circle, c, r, S(0), S(0), S(0)}; }
  /// A box [m] centred at c, turned by angle [rad].
  static Obstacle box(Vec2<S> c, S length, S width, S angle = S(0)) {
    return {Kind::box, c, S(0), length / S(2), width / S(2), angle};
  }

  /// Box corners, counter-clockwise.
  std::array<Vec2<S>, 4> corners() const {
    const Pose2<S> p{center.x, center.y, angle};
    return {to_world(p, Vec2<S>{-half_x, -half_y}), to_world(p, Vec2<S>{half_x, -half_y}),
            to_world(p, Vec2<S>{half_x, half_y}), to_world(p, Vec2<S>{-half_x, half_y})};
  }

  /// Closest point of the obstacle's outline or interior to p [m].
  Vec2<S> closest_point(const Vec2<S>& p) const {
    if (kind == Kind::circle) {
      const Vec2<S> d = p - center;
      const S n = d.norm();
      return n > radius ? center + d * (radius / n) : p;
    }
    const Pose2<S> f{center.x, center.y, angle};
    const Vec2<S> q = to_body(f, p);
    return to_world(f, Vec2<S>{clamp(q.x, -half_x, half_x), clamp(q.y, -half_y, half_y)});
  }

  /// Distance from p to the obstacle (0 inside) [m].
  S distance_to(const Vec2<S>& p) const { return distance(p, closest_point(p)); }

  /// Clearance between a robot footprint at `pose` and the obstacle [m];
  /// 0 or less means contact.
  S clearance(const Footprint<S>& fp, const Pose2<S>& pose) const {
    if (kind == Kind::circle) return fp.signed_distance(pose, center) - radius;
    return polygon_distance(fp.corners(pose), corners());
  }
};

/// Nearest obstacle seen from `pose`: range from the reference point to the
/// closest obstacle point and its bearing in the body frame. Only obstacles
/// within `max_range` [m] count.
template <class S>
ObstacleObservation<S> nearest_obstacle(const std::vector<Obstacle<S>>& obstacles, const Pose2<S>& pose,
                                        S max_range = std::numeric_limits<S>::max()) {
  ObstacleObservation<S> o;
  S best = max_range;
  for (const auto& ob : obstacles) {
    const Vec2<S> c = ob.closest_point(pose.position());
    const S d = distance(c, pose.position());
    if (d < best) {
      best = d;
      const Vec2<S> b = to_body(pose, c);
      o.valid = true;
      o.range = d;
      o.bearing = std::atan2(b.y, b.x);
    }
  }
  return o;
}

/// Points on the obstacle outlines every `spacing` metres that lie within
/// `range` of `from` (a simple stand-in for a 2-D laser scan, world frame).
template <class S>
void scan_points(const std::vector<Obstacle<S>>& obstacles, const Vec2<S>& from, S range, S spacing,
                 std::vector<Vec2<S>>& out) {
  out.clear();
  for (const auto& ob : obstacles) {
    if (ob.distance_to(from) > range) continue;
    if (ob.kind == Obstacle<S>::Kind::circle) {
      const int n = std::max(8, static_cast<int>(std::ceil(S(2) * pi<S>() * ob.radius / spacing)));
      for (int i = 0; i < n; ++i) {
        const S a = S(2) * pi<S>() * to_scalar<S>(i) / to_scalar<S>(n);
        const Vec2<S> p = ob.center + Vec2<S>{std::cos(a), std::sin(a)} * ob.radius;
        if (distance(p, from) <= range) out.push_back(p);
      }
    } else {
      const auto c = ob.corners();
      for (std::size_t e = 0; e < 4; ++e) {
        const Vec2<S> a = c[e], b = c[(e + 1) % 4];
        const int n = std::max(1, static_cast<int>(std::ceil(distance(a, b) / spacing)));
        for (int i = 0; i < n; ++i) {
          const Vec2<S> p = a + (b - a) * (to_scalar<S>(i) / to_scalar<S>(n));
          if (distance(p, from) <= range) out.push_back(p);
        }
      }
    }
  }
}

}  // namespace sim
}  // namespace pathctl
