// SPDX-License-Identifier: MIT
// pathctl::detail - the geometry a polyline computes from its vertices:
// heading, curvature (Menger, re-located for uneven spacing) and its
// derivative, and the fingerprint that is the path's identity.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "pathctl/core/angles.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/detail/projection_index.hpp"

namespace pathctl {
namespace detail {

/// Heading [rad], curvature [1/m] and d kappa / ds [1/m^2] of the n >= 2
/// vertices `v` from their positions and the segments `seg` between them
/// (arc lengths already set): the chord directions split each turn in
/// proportion to the chord lengths, the Menger curvature is re-located to
/// where it is second-order accurate, dkappa from the quadratic through
/// three neighbours.
template <class S>
inline void vertex_geometry(PathVertex<S>* v, const PathSegment<S>* seg, Index n) noexcept {
  auto seg_heading = [&](Index i) { return std::atan2(seg[i].uy, seg[i].ux); };
  v[0].theta = seg_heading(0);
  v[n - 1].theta = seg_heading(n - 2);
  for (Index i = 1; i + 1 < n; ++i) {
    const S h0 = seg[i - 1].len, h1 = seg[i].len;
    const S t0 = seg_heading(i - 1);
    const S turn = angle_diff(seg_heading(i), t0);
    // On a circle the chord direction is the tangent at the arc midpoint,
    // so the vertex tangent splits the turn in proportion to the chords.
    v[i].theta = wrap_angle(t0 + turn * h0 / (h0 + h1));
    // Menger curvature: 2 * cross(b - a, c - b) / (|ab| |bc| |ca|).
    const S ax = v[i - 1].x, ay = v[i - 1].y, bx = v[i].x, by = v[i].y;
    const S cx = v[i + 1].x, cy = v[i + 1].y;
    const S cr = (bx - ax) * (cy - by) - (by - ay) * (cx - bx);
    const S ac = std::hypot(cx - ax, cy - ay);
    const S denom = h0 * h1 * ac;
    v[i].kappa = denom > S(0) ? S(2) * cr / denom : S(0);
  }
  // The Menger circle through vertices at s_i - h0, s_i, s_i + h1 has the
  // curvature of the curve at s_i + (h1 - h0) / 3 (to second order), which
  // matters when the spacing is uneven and the curvature varies. Re-locate
  // each estimate there and interpolate back to the vertices.
  if (n > 4) {
    // located(i) for interior i; the interpolation at vertex i reads the
    // original estimates k[a], k[a + 1] with a in {i - 1, i}, so the
    // estimate of i - 1 is kept before it is overwritten (no scratch array).
    auto located = [&](Index i) { return v[i].s + (seg[i].len - seg[i - 1].len) / S(3); };
    S k_prev = v[0].kappa;  // original estimate of vertex i - 1
    for (Index i = 1; i + 1 < n; ++i) {
      const S k_i = v[i].kappa;  // original estimate of vertex i
      Index a = v[i].s >= located(i) ? i : i - 1;
      if (a < 1) a = 1;
      if (a + 2 > n - 1) a = n - 3;
      const S span = located(a + 1) - located(a);
      if (span > S(0)) {
        const S ka = a == i ? k_i : k_prev;
        const S kb = a == i ? v[i + 1].kappa : k_i;
        const S t = (v[i].s - located(a)) / span;
        v[i].kappa = ka + t * (kb - ka);
      }
      k_prev = k_i;
    }
  }
  if (n > 2) {
    v[0].kappa = v[1].kappa;
    v[n - 1].kappa = v[n - 2].kappa;
  } else {
    v[0].kappa = v[1].kappa = S(0);
  }
  // dkappa/ds: derivative of the quadratic through three neighbours (exact
  // for quadratic kappa(s), valid for uneven spacing); one-sided at ends.
  for (Index i = 0; i < n; ++i) {
    if (i == 0) {
      v[i].dkappa = (v[1].kappa - v[0].kappa) / seg[0].len;
    } else if (i + 1 == n) {
      v[i].dkappa = (v[i].kappa - v[i - 1].kappa) / seg[i - 1].len;
    } else {
      const S h0 = seg[i - 1].len, h1 = seg[i].len;
      const S d0 = (v[i].kappa - v[i - 1].kappa) / h0;
      const S d1 = (v[i + 1].kappa - v[i].kappa) / h1;
      v[i].dkappa = (d0 * h1 + d1 * h0) / (h0 + h1);
    }
  }
}

/// FNV-1a style mix of the bit patterns of the n >= 1 vertices' positions
/// and the driving direction (never 0).
template <class S>
inline std::uint64_t path_fingerprint(const PathVertex<S>* v, Index n, Direction direction) noexcept {
  std::uint64_t h = 1469598103934665603ULL ^ static_cast<std::uint64_t>(n);
  auto mix = [&h](S value) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof(S));
    h = (h ^ bits) * 1099511628211ULL;
    h ^= h >> 29;
  };
  for (const PathVertex<S>* a = v; a != v + n; ++a) {
    mix(a->x);
    mix(a->y);
  }
  h = (h ^ static_cast<std::uint64_t>(direction == Direction::forward ? 1 : 2)) * 1099511628211ULL;
  return h == 0 ? 1 : h;
}

}  // namespace detail
}  // namespace pathctl
