// SPDX-License-Identifier: MIT
// pathctl - the outcome of building a path in place (BasicPolyline's
// assign, assign_samples and generate): a status, a static message and the
// offending input, firmware-safe; and the size limit of generated paths.
#pragma once

#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"

namespace pathctl {

/// Outcome of building a path in place: a status, a static message and the
/// index of the offending input. Allocates nothing (firmware-safe).
struct BuildStatus {
  Status status{Status::ok};  ///< Status::ok or why the build failed
  const char* message{""};    ///< static text saying what was wrong ("" when ok)
  Index index{static_cast<Index>(-1)};  ///< offending waypoint/sample, or Index(-1) when none
  /// True when the build succeeded.
  constexpr bool ok() const noexcept { return status == Status::ok; }
  /// True when the build succeeded.
  constexpr explicit operator bool() const noexcept { return ok(); }
};

namespace detail {

/// Most samples a generated path (shapes::, smooth_path) may have; a larger
/// request (length / spacing) fails with Status::invalid_params before any
/// count is converted to an integer or any memory is sized from it.
constexpr double kMaxGeneratedSamples = 2e6;

/// The static message for a failed path build.
inline const char* build_message(Status st) noexcept {
  switch (st) {
    case Status::ok: return "";
    case Status::empty_path: return "no waypoints given";
    case Status::invalid_params: return "PolylineOptions::min_spacing must be finite";
    case Status::capacity_exceeded: return "more points than the path's fixed capacity";
    case Status::degenerate_path: return "fewer than two distinct points (all within min_spacing of their predecessor)";
    case Status::invalid_input:
      return "the waypoints' geometry overflows: a segment length, the arc length or a curvature is not finite "
             "(coordinates too large or too close together)";
    default: return "the path could not be built";
  }
}

}  // namespace detail
}  // namespace pathctl
