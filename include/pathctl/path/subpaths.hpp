// SPDX-License-Identifier: MIT
// pathctl - splitting a path with cusps into forward and reverse sub-paths.
//
// A cusp is a waypoint where the direction of travel reverses (the turn
// between consecutive segments exceeds `cusp_angle`). The robot stops there
// and continues in the other driving direction, so every piece between cusps
// becomes its own Polyline carrying its Direction.
#pragma once

#include <cmath>
#include <vector>

#include "pathctl/core/angles.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/path/polyline.hpp"

namespace pathctl {

/// Split `waypoints` [m] at cusps into sub-paths with alternating driving
/// directions, the first driven in `first`. A turn between consecutive
/// segments larger than `cusp_angle` [rad] (default 100 deg) is a cusp.
/// Consecutive duplicates are dropped first. Each returned path has at
/// least two points; fewer than two distinct points overall is an error.
template <class S>
Result<std::vector<Polyline<S>>> split_at_cusps(const std::vector<Vec2<S>>& waypoints,
                                                Direction first = Direction::forward,
                                                S cusp_angle = deg_to_rad(S(100)),
                                                const PolylineOptions<S>& options = {}) {
  if (!(is_finite(cusp_angle) && cusp_angle > S(0) && cusp_angle <= pi<S>())) {
    return make_error(Status::invalid_params, "split_at_cusps: cusp_angle must be in (0, pi] rad");
  }
  if (!is_finite(options.min_spacing)) {
    return make_error(Status::invalid_params, "split_at_cusps: PolylineOptions::min_spacing must be finite");
  }
  std::vector<Vec2<S>> pts;
  pts.reserve(waypoints.size());
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const auto& w = waypoints[i];
    if (!all_finite(w.x, w.y)) {
      return make_error(Status::invalid_input,
                        "split_at_cusps: waypoint " + std::to_string(i) + " is not finite");
    }
    if (!pts.empty() && (w - pts.back()).squared_norm() <= sq(options.min_spacing)) {
      continue;
    }
    pts.push_back(w);
  }
  if (pts.size() < 2) {
    return make_error(waypoints.empty() ? Status::empty_path : Status::degenerate_path,
                      "split_at_cusps: fewer than two distinct waypoints");
  }
  std::vector<Polyline<S>> out;
  Direction dir = first;
  std::vector<Vec2<S>> piece{pts[0], pts[1]};
  auto flush = [&]() -> Error {
    PolylineOptions<S> o = options;
    o.direction = dir;
    auto r = Polyline<S>::create(piece, o);
    if (!r) {
      return r.error();
    }
    out.push_back(std::move(r).value());
    return Error{Status::ok, {}};
  };
  for (std::size_t i = 2; i < pts.size(); ++i) {
    const Vec2<S> d0 = pts[i - 1] - pts[i - 2];
    const Vec2<S> d1 = pts[i] - pts[i - 1];
    const S turn = std::abs(std::atan2(d0.cross(d1), d0.dot(d1)));
    if (turn > cusp_angle) {
      Error e = flush();
      if (e.code != Status::ok) {
        return e;
      }
      dir = dir == Direction::forward ? Direction::reverse : Direction::forward;
      piece.assign({pts[i - 1], pts[i]});
    } else {
      piece.push_back(pts[i]);
    }
  }
  Error e = flush();
  if (e.code != Status::ok) {
    return e;
  }
  return out;
}

}  // namespace pathctl
