// SPDX-License-Identifier: MIT
// pathctl - the obstacle speed factor of eq. 5.2: c_o = exp(-(k_o / d) cos a),
// d the distance and a the bearing of the nearest obstacle. It shrinks the
// speed as an obstacle ahead gets closer and weighs obstacles to the side
// less. Obstacles behind (cos a < 0) would make c_o > 1 and raise the speed;
// as in the original implementation the bearing weight is max(0, cos a), so
// 0 < c_o <= 1, and only obstacles within `range` count.
#pragma once

#include <algorithm>
#include <cmath>

#include "pathctl/core/contract.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/validation.hpp"

namespace pathctl {

/// Parameters of the obstacle factor.
template <class S>
struct ObstacleFactor {
  S k_o{S(0.3)};     ///< gain [m] (0.3 in the original implementation)
  S range{S(2.0)};   ///< obstacles farther than this are ignored [m]

  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return validate().ok(); }
  /// Field-by-field check: the first field out of its documented range.
  Validation validate() const noexcept {
    return detail::Validator("ObstacleFactor").nonnegative("k_o", k_o).positive("range", range).result();
  }

  /// Factor in (0, 1] for the nearest obstacle (1 when there is none).
  S operator()(const ObstacleObservation<S>& o) const noexcept {
    if (!o.valid || !all_finite(o.range, o.bearing) || o.range > range) return S(1);
    const S d = std::max(o.range, S(1e-3));
    const S w = std::max(S(0), std::cos(o.bearing));
    return std::exp(-k_o * w / d);  // eq. 5.2
  }
};

}  // namespace pathctl
