// SPDX-License-Identifier: MIT
// pathctl - curvature queries of any path type: the curvature (or its
// derivative) at an arc length, and the curvature sum of eq. 3.6.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "pathctl/core/scalar.hpp"

namespace pathctl {
namespace detail {

/// Most samples a curvature sum evaluates. Beyond it the samples are spread
/// evenly over the look-ahead and the sum is scaled by (samples wanted /
/// samples taken), so the cost is bounded whatever the look-ahead and the
/// spacing (a 1e17 m path, a 1e-9 m spacing); a scaled sum beyond the
/// scalar's range is its largest finite value.
constexpr Index kMaxCurvatureSamples = 4096;

/// Which interpolated field path_curvature reads.
enum class CurvatureField { kappa, dkappa };

/// The curvature kappa [1/m] or its derivative dkappa [1/m^2] (F) at arc
/// length s of any path type: through its curvature_at / curvature_rate_at
/// (s, segment) when it has them (BasicPolyline: the value at() returns,
/// without the heading and position), else through at(s, segment).
/// `segment` is the lookup's hint and is updated to the segment found;
/// pass 0 as the last argument (it selects this overload when it exists).
template <CurvatureField F, class Path, class S>
inline auto path_curvature(const Path& path, S s, Index& segment, int) noexcept
    -> decltype(path.curvature_at(s, segment) + path.curvature_rate_at(s, segment)) {
  return F == CurvatureField::kappa ? path.curvature_at(s, segment) : path.curvature_rate_at(s, segment);
}
/// Fallback of path_curvature for path types with at() only.
template <CurvatureField F, class Path, class S>
inline S path_curvature(const Path& path, S s, Index& segment, long) noexcept {
  const auto q = path.at(s, segment);
  segment = q.segment;
  return F == CurvatureField::kappa ? q.kappa : q.dkappa;
}

/// Sum of |kappa| sampled every `spacing` metres over [s0, s0 + lookahead]
/// (clipped to the path), the discrete curvature measure of eq. 3.6. The
/// sample count is computed in integers before the loop starts. Works on any
/// path type with length() and at(s, hint).
template <class Path, class S>
inline S curvature_sum(const Path& path, S s0, S lookahead, S spacing, Index hint) noexcept {
  if (path.empty() || !all_finite(s0, lookahead, spacing) || !(spacing > S(0)) || !(lookahead > S(0))) {
    return S(0);
  }
  const S a = clamp(s0, S(0), path.length());
  const S b = std::min(a + lookahead, path.length());
  const double span = static_cast<double>(b - a) / static_cast<double>(spacing);
  // Samples at a, a + spacing, ... up to b, with a rounding allowance of the
  // scalar's precision (0.5 / 0.1 is 4.99999992 in float).
  const double eps = 64.0 * static_cast<double>(std::numeric_limits<S>::epsilon());
  const double wanted = std::floor(span + eps * (span + 1.0)) + 1.0;
  // Every sample wanted, or kMaxCurvatureSamples spread evenly (wanted may
  // be inf for a denormal spacing: never converted to an integer then).
  const bool all_samples = wanted <= static_cast<double>(kMaxCurvatureSamples);
  const Index n = all_samples ? static_cast<Index>(wanted) : kMaxCurvatureSamples;
  const S step = all_samples ? spacing : (b - a) / S(n - 1);
  S sum = S(0);
  Index h = hint;
  for (Index k = 0; k < n; ++k) {
    sum += std::abs(path_curvature<CurvatureField::kappa>(path, a + S(k) * step, h, 0));
  }
  if (all_samples || sum == S(0)) {
    return sum;
  }
  // Scaled to the samples wanted; a count beyond any scalar (a denormal
  // spacing) gives the largest finite sum, never inf or 0 x inf.
  const double scaled = static_cast<double>(sum) * (wanted / static_cast<double>(n));
  return static_cast<S>(std::min(scaled, static_cast<double>(std::numeric_limits<S>::max())));
}

}  // namespace detail
}  // namespace pathctl
