// SPDX-License-Identifier: MIT
// pathctl - planar geometry value types.
//
// Frames: world frame x/y with heading theta counter-clockwise from +x; body
// frame x forward, y left. Units: metres, radians, seconds.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "pathctl/core/angles.hpp"
#include "pathctl/core/scalar.hpp"

namespace pathctl {

/// A 2-D vector or point [m].
template <class S>
struct Vec2 {
  S x{0};  ///< x component [m]
  S y{0};  ///< y component [m]

  constexpr Vec2() noexcept = default;
  /// The vector (x_, y_) [m].
  constexpr Vec2(S x_, S y_) noexcept : x(x_), y(y_) {}

  /// Sum.
  constexpr Vec2 operator+(const Vec2& o) const noexcept { return {x + o.x, y + o.y}; }
  /// Difference.
  constexpr Vec2 operator-(const Vec2& o) const noexcept { return {x - o.x, y - o.y}; }
  /// Scaled by k.
  constexpr Vec2 operator*(S k) const noexcept { return {x * k, y * k}; }
  /// Negated.
  constexpr Vec2 operator-() const noexcept { return {-x, -y}; }
  /// Add o in place.
  Vec2& operator+=(const Vec2& o) noexcept {
    x += o.x;
    y += o.y;
    return *this;
  }
  /// Dot product.
  constexpr S dot(const Vec2& o) const noexcept { return x * o.x + y * o.y; }
  /// z component of the 3-D cross product (positive when o is left of this).
  constexpr S cross(const Vec2& o) const noexcept { return x * o.y - y * o.x; }
  /// Squared Euclidean norm [m^2].
  constexpr S squared_norm() const noexcept { return x * x + y * y; }
  /// Euclidean norm [m].
  S norm() const noexcept { return std::hypot(x, y); }
};

/// Distance between two points [m].
template <class S>
inline S distance(const Vec2<S>& a, const Vec2<S>& b) noexcept {
  return (a - b).norm();
}

/// A planar pose in the world frame: position [m] and heading [rad].
template <class S>
struct Pose2 {
  S x{0};      ///< x position [m]
  S y{0};      ///< y position [m]
  S theta{0};  ///< heading, counter-clockwise from world +x [rad]

  /// Position as a vector [m].
  constexpr Vec2<S> position() const noexcept { return {x, y}; }
  /// True when every component is finite.
  bool is_finite() const noexcept { return all_finite(x, y, theta); }
};

/// A planar body twist: velocities expressed in the body frame.
template <class S>
struct Twist2 {
  S vx{0};     ///< forward velocity [m/s]
  S vy{0};     ///< lateral velocity, positive to the left [m/s]
  S omega{0};  ///< yaw rate, counter-clockwise positive [rad/s]

  /// True when every component is finite.
  bool is_finite() const noexcept { return all_finite(vx, vy, omega); }
};

/// Express a world point in the body frame of pose p, given c = cos(p.theta)
/// and s = sin(p.theta) (a caller with many points computes them once).
template <class S>
inline Vec2<S> to_body(const Pose2<S>& p, S c, S s, const Vec2<S>& world) noexcept {
  const S dx = world.x - p.x, dy = world.y - p.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

/// Express a world point in the body frame of pose p.
template <class S>
inline Vec2<S> to_body(const Pose2<S>& p, const Vec2<S>& world) noexcept {
  return to_body(p, std::cos(p.theta), std::sin(p.theta), world);
}

/// Express a body-frame point of pose p in the world frame, given
/// c = cos(p.theta) and s = sin(p.theta) (for several points of one pose).
template <class S>
inline Vec2<S> to_world(const Pose2<S>& p, S c, S s, const Vec2<S>& body) noexcept {
  return {p.x + c * body.x - s * body.y, p.y + s * body.x + c * body.y};
}

/// Express a body-frame point of pose p in the world frame.
template <class S>
inline Vec2<S> to_world(const Pose2<S>& p, const Vec2<S>& body) noexcept {
  return to_world(p, std::cos(p.theta), std::sin(p.theta), body);
}

/// Rotate a vector by the angle whose cosine is c and sine is s.
template <class S>
inline Vec2<S> rotate(const Vec2<S>& v, S c, S s) noexcept {
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

/// Rotate a vector by angle a [rad].
template <class S>
inline Vec2<S> rotate(const Vec2<S>& v, S a) noexcept {
  return rotate(v, std::cos(a), std::sin(a));
}

namespace detail {

/// The turn terms of integrate_twist for a turn a = omega dt [rad]:
/// sin(a) / a and (1 - cos(a)) / a (series expansions for small |a|, so
/// that the result is exact to rounding and has no 0/0). A caller that
/// integrates many poses by the same turn (a planner's edges) computes them
/// once.
template <class S>
struct ArcTerms {
  S sa_over_a{1};     ///< sin(a) / a [-]
  S one_minus_ca{0};  ///< (1 - cos(a)) / a [-]
};

/// ArcTerms of the turn a [rad].
template <class S>
inline ArcTerms<S> arc_terms(S a) noexcept {
  ArcTerms<S> k;
  if (std::abs(a) < (sizeof(S) == 4 ? S(1e-2) : S(1e-4))) {
    const S a2 = a * a;
    k.sa_over_a = S(1) - a2 / S(6) + a2 * a2 / S(120);
    k.one_minus_ca = a * (S(0.5) - a2 / S(24) + a2 * a2 / S(720));
  } else {
    k.sa_over_a = std::sin(a) / a;
    k.one_minus_ca = (S(1) - std::cos(a)) / a;
  }
  return k;
}

}  // namespace detail

/// The pose reached by moving with a constant body twist for dt seconds [s],
/// given cos_theta = cos(p.theta), sin_theta = sin(p.theta) and the turn
/// terms k = detail::arc_terms(t.omega * dt).
template <class S>
inline Pose2<S> integrate_twist(const Pose2<S>& p, S cos_theta, S sin_theta, const Twist2<S>& t, S dt,
                                const detail::ArcTerms<S>& k) noexcept {
  // Displacement in the body frame at the start of the interval.
  const S dx_b = dt * (t.vx * k.sa_over_a - t.vy * k.one_minus_ca);
  const S dy_b = dt * (t.vx * k.one_minus_ca + t.vy * k.sa_over_a);
  const Vec2<S> w = rotate(Vec2<S>{dx_b, dy_b}, cos_theta, sin_theta);
  return {p.x + w.x, p.y + w.y, wrap_angle(p.theta + t.omega * dt)};
}

/// The pose reached by moving with a constant body twist for dt seconds: the
/// exact SE(2) exponential (a circular arc, a straight line when omega = 0).
/// Small |omega dt| uses series expansions so that the result is exact to
/// rounding and has no 0/0. cos_theta and sin_theta are cos(p.theta) and
/// sin(p.theta), which a caller rolling out many arcs from one pose computes
/// once.
template <class S>
inline Pose2<S> integrate_twist(const Pose2<S>& p, S cos_theta, S sin_theta, const Twist2<S>& t, S dt) noexcept {
  return integrate_twist(p, cos_theta, sin_theta, t, dt, detail::arc_terms(t.omega * dt));
}

/// The pose reached by moving with a constant body twist for dt seconds [s]
/// (the overload above with the pose's own cos and sin).
template <class S>
inline Pose2<S> integrate_twist(const Pose2<S>& p, const Twist2<S>& t, S dt) noexcept {
  return integrate_twist(p, std::cos(p.theta), std::sin(p.theta), t, dt);
}

/// Which way the robot drives along a path: with its nose along the path
/// tangent (forward) or against it (reverse).
enum class Direction { forward, reverse };

/// +1 for forward, -1 for reverse.
template <class S>
constexpr S direction_sign(Direction d) noexcept {
  return d == Direction::forward ? S(1) : S(-1);
}

namespace detail {

// hypot(dx, dy) compared with r: -1 below, +1 above, 0 equal or not
// ordered (NaN), the answer of comparing std::hypot with r. Decided from the
// squares whenever they are clear of their rounding (relative 8 eps of r^2:
// the squares' error is at most 3 eps, hypot's 1 ulp), so hypot is only
// called within that band or outside the squares' normal range.
template <class S>
inline int hypot_compare(S dx, S dy, S r) noexcept {
  constexpr S eps = std::numeric_limits<S>::epsilon();
  const S d2 = dx * dx + dy * dy, r2 = r * r;
  if (r > S(0) && r2 >= std::numeric_limits<S>::min() / eps && r2 <= std::numeric_limits<S>::max() / S(2)) {
    if (d2 < r2 * (S(1) - S(8) * eps)) return -1;
    if (d2 > r2 * (S(1) + S(8) * eps)) return 1;
  }
  const S h = std::hypot(dx, dy);
  return h < r ? -1 : (h > r ? 1 : 0);
}

template <class P, class = void>
struct has_path_id : std::false_type {};
template <class P>
struct has_path_id<P, std::void_t<decltype(std::declval<const P&>().id())>> : std::true_type {};

/// The identity of a path (Polyline::id()), or 0 for path types without one.
template <class Path>
inline std::uint64_t path_id(const Path& path) noexcept {
  if constexpr (has_path_id<Path>::value) {
    return static_cast<std::uint64_t>(path.id());
  } else {
    (void)path;
    return 0;
  }
}

/// True when state remembered for the path with identity `remembered` is
/// stale on `path` (both identities known and different).
template <class Path>
inline bool path_changed(std::uint64_t remembered, const Path& path) noexcept {
  const std::uint64_t now = path_id(path);
  return remembered != 0 && now != 0 && remembered != now;
}

}  // namespace detail

}  // namespace pathctl
