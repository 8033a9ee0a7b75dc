// SPDX-License-Identifier: MIT
// pathctl - rectangular robot footprint with safety margins (section 5.3.2):
// the robot's dimensions, a static safety area around it, and a dynamic
// front margin that grows with speed.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/core/validation.hpp"

namespace pathctl {

/// A rectangle in the body frame of the model's reference point.
template <class S>
struct Footprint {
  S length{S(0.7)};        ///< robot length along body x [m], > 0
  S width{S(0.6)};         ///< robot width along body y [m], > 0
  S center_offset{S(0)};   ///< body-x position of the rectangle centre [m] (e.g. L/2 for a rear-axle reference)
  S margin{S(0)};          ///< static safety margin on every side [m], >= 0
  S front_margin_per_speed{S(0)};  ///< extra front margin per m/s of speed [s], >= 0

  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return validate().ok(); }
  /// Field-by-field check: the first field out of its documented range.
  Validation validate() const noexcept {
    return detail::Validator("Footprint")
        .positive("length", length)
        .positive("width", width)
        .finite("center_offset", center_offset)
        .nonnegative("margin", margin)
        .nonnegative("front_margin_per_speed", front_margin_per_speed)
        .result();
  }

  /// Body-frame bounds {x_min, x_max, y_min, y_max} at speed |v| [m/s].
  std::array<S, 4> bounds(S speed = S(0)) const noexcept {
    const S front = margin + front_margin_per_speed * std::abs(speed);
    return {center_offset - length / S(2) - margin, center_offset + length / S(2) + front,
            -width / S(2) - margin, width / S(2) + margin};
  }

  /// The four corners in the world frame for the robot at `pose`
  /// (counter-clockwise, starting rear right).
  std::array<Vec2<S>, 4> corners(const Pose2<S>& pose, S speed = S(0)) const noexcept {
    const auto b = bounds(speed);
    return {to_world(pose, Vec2<S>{b[0], b[2]}), to_world(pose, Vec2<S>{b[1], b[2]}),
            to_world(pose, Vec2<S>{b[1], b[3]}), to_world(pose, Vec2<S>{b[0], b[3]})};
  }

  /// Signed distance from world point `p` to the footprint at `pose` [m]:
  /// positive outside, negative inside (penetration depth).
  S signed_distance(const Pose2<S>& pose, const Vec2<S>& p, S speed = S(0)) const noexcept {
    return signed_distance(pose, std::cos(pose.theta), std::sin(pose.theta), p, speed);
  }

  /// As above, given c = cos(pose.theta) and s = sin(pose.theta) (a caller
  /// measuring many points from one pose computes them once) [m].
  S signed_distance(const Pose2<S>& pose, S c, S s, const Vec2<S>& p, S speed = S(0)) const noexcept {
    const auto b = bounds(speed);
    const Vec2<S> q = to_body(pose, c, s, p);
    const S cx = (b[0] + b[1]) / S(2), cy = (b[2] + b[3]) / S(2);
    const S hx = (b[1] - b[0]) / S(2), hy = (b[3] - b[2]) / S(2);
    const S dx = std::abs(q.x - cx) - hx, dy = std::abs(q.y - cy) - hy;
    // hypot(x, 0) is x exactly: the call is only needed beyond a corner.
    const S ox = std::max(dx, S(0)), oy = std::max(dy, S(0));
    const S outside = ox == S(0) || oy == S(0) ? ox + oy : std::hypot(ox, oy);
    const S inside = std::min(std::max(dx, dy), S(0));
    return outside + inside;
  }

  /// Radius of the smallest circle around the reference point that contains
  /// the footprint (without the speed margin) [m].
  S bounding_radius() const noexcept {
    const auto b = bounds();
    return std::max(std::hypot(b[0], b[2]), std::hypot(b[1], b[3]));
  }
};

namespace detail {

// Distance from p to segment ab.
template <class S>
inline S point_segment_distance(const Vec2<S>& p, const Vec2<S>& a, const Vec2<S>& b) noexcept {
  const Vec2<S> ab = b - a;
  const S l2 = ab.squared_norm();
  const S t = l2 > S(0) ? clamp((p - a).dot(ab) / l2, S(0), S(1)) : S(0);
  return distance(p, a + ab * t);
}

template <class S>
inline bool segments_intersect(const Vec2<S>& a, const Vec2<S>& b, const Vec2<S>& c, const Vec2<S>& d) noexcept {
  const S d1 = (b - a).cross(c - a), d2 = (b - a).cross(d - a);
  const S d3 = (d - c).cross(a - c), d4 = (d - c).cross(b - c);
  return ((d1 > S(0)) != (d2 > S(0))) && ((d3 > S(0)) != (d4 > S(0)));
}

// True when p is inside the convex polygon with counter-clockwise vertices.
template <class S, std::size_t N>
inline bool inside_convex(const std::array<Vec2<S>, N>& poly, const Vec2<S>& p) noexcept {
  for (std::size_t i = 0; i < N; ++i) {
    if ((poly[(i + 1) % N] - poly[i]).cross(p - poly[i]) < S(0)) return false;
  }
  return true;
}

}  // namespace detail

/// Distance between two convex counter-clockwise polygons [m]; 0 when they
/// touch or overlap.
template <class S, std::size_t N, std::size_t M>
inline S polygon_distance(const std::array<Vec2<S>, N>& a, const std::array<Vec2<S>, M>& b) noexcept {
  for (std::size_t i = 0; i < N; ++i) {
    if (detail::inside_convex(b, a[i])) return S(0);
  }
  for (std::size_t j = 0; j < M; ++j) {
    if (detail::inside_convex(a, b[j])) return S(0);
  }
  S best = std::numeric_limits<S>::max();
  for (std::size_t i = 0; i < N; ++i) {
    for (std::size_t j = 0; j < M; ++j) {
      if (detail::segments_intersect(a[i], a[(i + 1) % N], b[j], b[(j + 1) % M])) return S(0);
      best = std::min(best, detail::point_segment_distance(a[i], b[j], b[(j + 1) % M]));
      best = std::min(best, detail::point_segment_distance(b[j], a[i], a[(i + 1) % N]));
    }
  }
  return best;
}

}  // namespace pathctl
