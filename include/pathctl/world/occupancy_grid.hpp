// SPDX-License-Identifier: MIT
// pathctl - OccupancyGrid: a 2D occupancy grid with an exact Euclidean
// clearance map (thesis section 6.3.1 plans on it). Part of the robot's view
// of the world, with ObstacleSet and Footprint; the global planners in plan/
// search over it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"

namespace pathctl {

/// A 2D occupancy grid: cell (ix, iy) covers [origin + i * resolution,
/// origin + (i + 1) * resolution) on each axis. Cells outside count as
/// occupied. update_clearance() computes, for every cell, the Euclidean
/// distance [m] from its centre to the nearest occupied cell centre.
template <class S>
class OccupancyGrid {
 public:
  OccupancyGrid() = default;

  /// A free grid of width x height cells of `resolution` [m] with its lower
  /// left corner at `origin` [m]. Errors on non-positive sizes or more than
  /// 2^26 cells.
  static Result<OccupancyGrid> create(int width, int height, S resolution, Vec2<S> origin = {}) {
    if (width <= 0 || height <= 0 || static_cast<long long>(width) * height > (1LL << 26)) {
      return make_error(Status::invalid_params, "OccupancyGrid: width and height must be positive (at most 2^26 cells)");
    }
    if (!(is_finite(resolution) && resolution > S(0)) || !all_finite(origin.x, origin.y)) {
      return make_error(Status::invalid_params, "OccupancyGrid: resolution must be positive and finite, origin finite");
    }
    OccupancyGrid g;
    g.w_ = width;
    g.h_ = height;
    g.res_ = resolution;
    g.origin_ = origin;
    g.occ_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
    g.clear_.assign(g.occ_.size(), std::numeric_limits<S>::max());
    return g;
  }

  /// Cells along x.
  int width() const noexcept { return w_; }
  /// Cells along y.
  int height() const noexcept { return h_; }
  /// Cell size [m].
  S resolution() const noexcept { return res_; }
  /// World position of the corner of cell (0, 0) [m].
  Vec2<S> origin() const noexcept { return origin_; }
  /// True for a grid without cells.
  bool empty() const noexcept { return occ_.empty(); }

  /// Cell of point p [m]; false outside the grid or for non-finite p.
  bool cell_of(const Vec2<S>& p, int& ix, int& iy) const noexcept {
    if (!all_finite(p.x, p.y) || empty()) return false;
    const S fx = std::floor((p.x - origin_.x) / res_), fy = std::floor((p.y - origin_.y) / res_);
    if (!(fx >= S(0) && fy >= S(0) && fx < S(w_) && fy < S(h_))) return false;
    ix = static_cast<int>(fx);
    iy = static_cast<int>(fy);
    return true;
  }
  /// Centre of cell (ix, iy) [m].
  Vec2<S> center(int ix, int iy) const noexcept {
    return {origin_.x + (S(ix) + S(0.5)) * res_, origin_.y + (S(iy) + S(0.5)) * res_};
  }
  /// Occupancy of a cell; outside the grid: occupied.
  bool occupied(int ix, int iy) const noexcept {
    return !(ix >= 0 && iy >= 0 && ix < w_ && iy < h_) || occ_[index(ix, iy)] != 0;
  }
  /// Free every cell and move the grid to `origin` [m] (keeps its memory).
  void reset(Vec2<S> origin) noexcept {
    std::fill(occ_.begin(), occ_.end(), std::uint8_t(0));
    if (all_finite(origin.x, origin.y)) origin_ = origin;
    clearance_valid_ = false;
  }
  /// Set one cell (ignored outside). Invalidates the clearance map.
  void set(int ix, int iy, bool occupied) noexcept {
    if (ix >= 0 && iy >= 0 && ix < w_ && iy < h_) {
      occ_[index(ix, iy)] = occupied ? 1 : 0;
      clearance_valid_ = false;
    }
  }
  /// Mark the cell holding point p [m] occupied; false if p is outside or not finite.
  bool mark(const Vec2<S>& p) noexcept {
    int ix = 0, iy = 0;
    if (!cell_of(p, ix, iy)) return false;
    set(ix, iy, true);
    return true;
  }
  /// Mark every cell whose centre lies in the rectangle of half sizes hx, hy
  /// [m] centred at c, rotated by yaw [rad].
  void mark_box(const Vec2<S>& c, S hx, S hy, S yaw = S(0)) noexcept {
    const S r = std::hypot(hx, hy) + res_;
    const Pose2<S> frame{c.x, c.y, yaw};
    for (int iy = 0; iy < h_; ++iy) {
      for (int ix = 0; ix < w_; ++ix) {
        const Vec2<S> q = center(ix, iy);
        if (std::abs(q.x - c.x) > r || std::abs(q.y - c.y) > r) continue;
        const Vec2<S> b = to_body(frame, q);
        if (std::abs(b.x) <= hx && std::abs(b.y) <= hy) set(ix, iy, true);
      }
    }
  }

  /// Recompute the clearance map (exact Euclidean distance transform, two
  /// separable passes of the lower envelope of parabolas). O(cells).
  void update_clearance() {
    const S inf = S(1e20);
    std::vector<S> f(static_cast<std::size_t>(std::max(w_, h_))), d(f.size());
    std::vector<int> v(f.size());
    std::vector<S> z(f.size() + 1);
    std::vector<S> tmp(occ_.size());
    // Columns (along y), then rows (along x), in squared cell units.
    for (int ix = 0; ix < w_; ++ix) {
      for (int iy = 0; iy < h_; ++iy) f[static_cast<std::size_t>(iy)] = occ_[index(ix, iy)] ? S(0) : inf;
      edt_1d(f, h_, d, v, z);
      for (int iy = 0; iy < h_; ++iy) tmp[index(ix, iy)] = d[static_cast<std::size_t>(iy)];
    }
    for (int iy = 0; iy < h_; ++iy) {
      for (int ix = 0; ix < w_; ++ix) f[static_cast<std::size_t>(ix)] = tmp[index(ix, iy)];
      edt_1d(f, w_, d, v, z);
      for (int ix = 0; ix < w_; ++ix) {
        const S sq = d[static_cast<std::size_t>(ix)];
        clear_[index(ix, iy)] = sq >= inf / S(2) ? std::numeric_limits<S>::max() : std::sqrt(sq) * res_;
      }
    }
    clearance_valid_ = true;
  }
  /// False after a change until update_clearance().
  bool clearance_valid() const noexcept { return clearance_valid_; }
  /// Clearance of the cell holding p [m] (0 outside the grid).
  S clearance(const Vec2<S>& p) const noexcept {
    int ix = 0, iy = 0;
    if (!cell_of(p, ix, iy)) return S(0);
    return clear_[index(ix, iy)];
  }
  /// Clearance of cell (ix, iy) [m] (0 outside).
  S clearance(int ix, int iy) const noexcept {
    if (!(ix >= 0 && iy >= 0 && ix < w_ && iy < h_)) return S(0);
    return clear_[index(ix, iy)];
  }

 private:
  std::size_t index(int ix, int iy) const noexcept {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(ix);
  }

  // 1D squared distance transform of f[0..n) (Felzenszwalb & Huttenlocher):
  // d[q] = min_p (q - p)^2 + f[p], via the lower envelope of the parabolas.
  static void edt_1d(const std::vector<S>& f, int n, std::vector<S>& d, std::vector<int>& v, std::vector<S>& z) {
    const S big = std::numeric_limits<S>::max();
    int k = -1;
    for (int q = 0; q < n; ++q) {
      if (f[static_cast<std::size_t>(q)] >= S(1e19)) continue;  // no parabola from an infinite cell
      S s = -big;
      while (k >= 0) {
        const int p = v[static_cast<std::size_t>(k)];
        s = ((f[static_cast<std::size_t>(q)] + S(q) * S(q)) - (f[static_cast<std::size_t>(p)] + S(p) * S(p))) /
            (S(2) * S(q - p));
        if (s <= z[static_cast<std::size_t>(k)]) {
          --k;
        } else {
          break;
        }
      }
      ++k;
      v[static_cast<std::size_t>(k)] = q;
      z[static_cast<std::size_t>(k)] = k == 0 ? -big : s;
      z[static_cast<std::size_t>(k) + 1] = big;
    }
    if (k < 0) {
      for (int q = 0; q < n; ++q) d[static_cast<std::size_t>(q)] = S(1e20);
      return;
    }
    int j = 0;
    for (int q = 0; q < n; ++q) {
      while (z[static_cast<std::size_t>(j) + 1] < S(q)) ++j;
      const int p = v[static_cast<std::size_t>(j)];
      d[static_cast<std::size_t>(q)] = S(q - p) * S(q - p) + f[static_cast<std::size_t>(p)];
    }
  }

  int w_{0}, h_{0};
  S res_{S(0.1)};
  Vec2<S> origin_{};
  std::vector<std::uint8_t> occ_;
  std::vector<S> clear_;
  bool clearance_valid_{false};
};

}  // namespace pathctl
