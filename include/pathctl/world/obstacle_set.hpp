// SPDX-License-Identifier: MIT
// pathctl - ObstacleSet: obstacle points (a laser scan, or a point cloud
// flattened to 2-D) with a uniform-grid spatial index for nearest-obstacle,
// radius and footprint queries.
//
// Usage per cycle: clear(), add() every point, build(). reserve() allocates
// once; after that a rebuild never allocates: points beyond the reserved
// capacity are dropped and counted (overflow()), and the grid grows its cell
// size instead of its cell count when the points spread out. Non-finite
// points are rejected and counted. Moving obstacles are new points each
// cycle.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "pathctl/core/scalar.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/world/footprint.hpp"

namespace pathctl {

/// Obstacle points [m] in the world frame with a uniform grid index: nearest-point, radius and footprint queries; rebuilt in place without allocation.
template <class S>
class ObstacleSet {
 public:
  /// An empty set; call reserve() before use in a control loop.
  ObstacleSet() = default;

  /// Allocate for up to `max_points` points and `max_cells` grid cells;
  /// `cell_size` [m] is the preferred cell edge (grown when needed).
  void reserve(std::size_t max_points, std::size_t max_cells = 4096, S cell_size = S(0.25)) {
    pts_.reserve(max_points);
    order_.resize(max_points);
    sorted_.resize(max_points);
    cell_of_.resize(max_points);
    max_cells_ = std::max<std::size_t>(max_cells, 1);
    start_.resize(max_cells_ + 1);
    // (nx + 1) (ny + 1) <= 2 max_cells + 2 whenever nx ny <= max_cells.
    sat_.resize(2 * max_cells_ + 2);
    cell_pref_ = cell_size > S(0) && is_finite(cell_size) ? cell_size : S(0.25);
    capacity_ = max_points;
  }

  /// Remove all points (keeps the memory).
  void clear() noexcept {
    pts_.clear();
    dropped_ = rejected_ = 0;
    built_ = false;
  }

  /// Add a point [m]; false when it is non-finite or the capacity is full.
  bool add(const Vec2<S>& p) noexcept {
    if (!all_finite(p.x, p.y)) {
      ++rejected_;
      return false;
    }
    if (pts_.size() >= capacity_) {
      ++dropped_;
      return false;
    }
    pts_.push_back(p);  // within the reserved capacity: no allocation
    built_ = false;
    return true;
  }

  /// Build the index over the points added since clear().
  void build() noexcept {
    built_ = true;
    const std::size_t n = pts_.size();
    if (n == 0) {
      nx_ = ny_ = 0;
      return;
    }
    S xmin = pts_[0].x, xmax = xmin, ymin = pts_[0].y, ymax = ymin;
    for (const auto& p : pts_) {
      xmin = std::min(xmin, p.x);
      xmax = std::max(xmax, p.x);
      ymin = std::min(ymin, p.y);
      ymax = std::max(ymax, p.y);
    }
    // Grid size in floating point first: points spread over more than the
    // integer range (or the scalar's) must not overflow the cell counts.
    const S ex = xmax - xmin, ey = ymax - ymin;
    cell_ = cell_pref_;
    if (!(is_finite(ex) && is_finite(ey))) {
      cell_ = std::numeric_limits<S>::max();
      nx_ = ny_ = 1;
    } else {
      for (;;) {
        const S fx = std::floor(ex / cell_) + S(1), fy = std::floor(ey / cell_) + S(1);
        if (fx * fy <= S(max_cells_)) {
          nx_ = static_cast<std::size_t>(fx);
          ny_ = static_cast<std::size_t>(fy);
          break;
        }
        cell_ *= S(2);
        if (!is_finite(cell_)) {
          cell_ = std::numeric_limits<S>::max();
          nx_ = ny_ = 1;
          break;
        }
      }
    }
    x0_ = xmin;
    y0_ = ymin;
    const std::size_t cells = nx_ * ny_;
    std::fill(start_.begin(), start_.begin() + static_cast<std::ptrdiff_t>(cells + 1), std::size_t(0));
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t c = cell_index(pts_[i]);
      cell_of_[i] = c;
      ++start_[c + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    // Counting sort into order_ (start_ shifted back afterwards).
    for (std::size_t i = 0; i < n; ++i) order_[start_[cell_of_[i]]++] = i;
    // The points in cell order too, so that a cell's points are read from
    // contiguous memory (order_ maps them back to their indices).
    for (std::size_t k = 0; k < n; ++k) sorted_[k] = pts_[order_[k]];
    for (std::size_t c = cells; c > 0; --c) start_[c] = start_[c - 1];
    start_[0] = 0;
    // Summed-area table of the cell counts: sat_[y (nx + 1) + x] is the
    // number of points in the cells [0, x) x [0, y), so that any rectangle
    // of cells is known to be empty from four reads.
    const std::size_t w = nx_ + 1;
    std::fill(sat_.begin(), sat_.begin() + static_cast<std::ptrdiff_t>(w), std::size_t(0));
    for (std::size_t iy = 0; iy < ny_; ++iy) {
      std::size_t row = 0;
      sat_[(iy + 1) * w] = 0;
      for (std::size_t ix = 0; ix < nx_; ++ix) {
        const std::size_t c = iy * nx_ + ix;
        row += start_[c + 1] - start_[c];
        sat_[(iy + 1) * w + ix + 1] = sat_[iy * w + ix + 1] + row;
      }
    }
  }

  /// Number of points.
  std::size_t size() const noexcept { return pts_.size(); }
  /// True when there is no point.
  bool empty() const noexcept { return pts_.empty(); }
  /// Point i [m].
  const Vec2<S>& point(std::size_t i) const noexcept { return pts_[i]; }
  /// Points dropped because the capacity was full (since clear()).
  std::size_t overflow() const noexcept { return dropped_; }
  /// Non-finite points rejected (since clear()).
  std::size_t rejected() const noexcept { return rejected_; }
  /// Cell edge in use [m].
  S cell_size() const noexcept { return cell_; }

  /// Nearest point to q within `max_range` [m]: its index, or npos. The
  /// search visits rings of cells outwards, starting at the first ring that
  /// touches the grid, and stops once the ring is farther than the best
  /// distance, past the grid's far side, or beyond max_range; the part of a
  /// ring outside the grid costs nothing. So the cells visited are at most
  /// (2 ceil(max_range / cell) + 3)^2 and at most the grid's cells.
  /// Squared distances that overflow still compare (a point 2e200 m away is
  /// found). `cells_visited` (optional) receives the number of cells looked at.
  std::size_t nearest(const Vec2<S>& q, S max_range = std::numeric_limits<S>::max(),
                      S* distance_out = nullptr, std::size_t* cells_visited = nullptr) const noexcept {
    constexpr S big = std::numeric_limits<S>::max();
    std::size_t best = npos;
    std::size_t visited = 0;
    if (cells_visited) *cells_visited = 0;
    if (distance_out) *distance_out = big;
    if (!built_ || pts_.empty() || !all_finite(q.x, q.y) || !(max_range >= S(0))) return npos;
    // Squared distances are clamped to max() so that an overflow still
    // compares; the reported distance is recomputed with hypot.
    S best_d2 = max_range * max_range;
    if (!(best_d2 < big)) best_d2 = big;
    const long cx = cell_coord(q.x, x0_), cy = cell_coord(q.y, y0_);
    const long gx = static_cast<long>(nx_) - 1, gy = static_cast<long>(ny_) - 1;
    // Start at the first ring that touches the grid; stop past its far side
    // and past the range (rings beyond ceil(range / cell) + 1 are farther).
    const long r0 = std::max({0L, -cx, cx - gx, -cy, cy - gy});
    long r1 = std::max({cx, gx - cx, cy, gy - cy, r0});
    const S range_rings = max_range / cell_;
    if (range_rings < S(1e9)) r1 = std::min(r1, static_cast<long>(std::ceil(range_rings)) + 1);
    auto consider_point = [&](std::size_t i, const Vec2<S>& p) {
      const S d2 = std::min((p - q).squared_norm(), big);
      if (d2 < best_d2 || (best == npos && d2 <= best_d2)) {
        best_d2 = d2;
        best = i;
      }
    };
    // A cell is searched only when its box is nearer than the best so far.
    auto consider_cell = [&](long ix, long iy) {
      const std::size_t cell = static_cast<std::size_t>(iy) * nx_ + static_cast<std::size_t>(ix);
      if (start_[cell] == start_[cell + 1]) return;
      const S ax = x0_ + S(ix) * cell_, ay = y0_ + S(iy) * cell_;
      const S dx = std::max({ax - q.x, q.x - (ax + cell_), S(0)});
      const S dy = std::max({ay - q.y, q.y - (ay + cell_), S(0)});
      const S box2 = std::min(dx * dx + dy * dy, big);
      ++visited;
      if (box2 < best_d2 || (best == npos && box2 <= best_d2)) visit_cell(ix, iy, consider_point);
    };
    for (long r = r0; r <= r1; ++r) {
      // Cells of ring r are at least (r - 1) cell edges from q.
      const S ring_min = S(std::max(0L, r - 1)) * cell_;
      if (best != npos && std::min(ring_min * ring_min, big) > best_d2) break;
      if (r == 0) {
        consider_cell(cx, cy);
        continue;
      }
      // Only the part of the ring inside the grid is visited: a row or
      // column outside the grid is skipped whole.
      const long xa = std::max(cx - r, 0L), xb = std::min(cx + r, gx);
      const long ya = std::max(cy - r + 1, 0L), yb = std::min(cy + r - 1, gy);
      // A side of the ring without points (the summed-area table says so in
      // four reads) is skipped whole: only empty cells are passed over, so
      // the cells searched, and their order, are those of a full visit.
      const bool bottom = cy - r >= 0 && count_in(xa, xb, cy - r, cy - r) != 0;
      const bool top = cy + r <= gy && count_in(xa, xb, cy + r, cy + r) != 0;
      const bool left = cx - r >= 0 && count_in(cx - r, cx - r, ya, yb) != 0;
      const bool right = cx + r <= gx && count_in(cx + r, cx + r, ya, yb) != 0;
      if (bottom || top) {
        for (long ix = xa; ix <= xb; ++ix) {
          if (bottom) consider_cell(ix, cy - r);
          if (top) consider_cell(ix, cy + r);
        }
      }
      if (left || right) {
        for (long iy = ya; iy <= yb; ++iy) {
          if (left) consider_cell(cx - r, iy);
          if (right) consider_cell(cx + r, iy);
        }
      }
    }
    if (cells_visited) *cells_visited = visited;
    if (distance_out && best != npos) *distance_out = (pts_[best] - q).norm();
    return best;
  }

  /// Distance from q to the nearest point [m] (max() when there is none).
  S distance(const Vec2<S>& q) const noexcept {
    S d = std::numeric_limits<S>::max();
    (void)nearest(q, std::numeric_limits<S>::max(), &d);
    return d;
  }

  /// Call f(index) for every point within radius r of q.
  template <class F>
  void for_each_within(const Vec2<S>& q, S r, F f) const noexcept {
    for_each_point_within(q, r, [&](std::size_t i, const Vec2<S>&) { f(i); });
  }

  /// Call f(first, count) once for every non-empty grid cell that can hold
  /// a point within the square of half-side r [m] around q (the cells that
  /// any_within(q, r) reads, row by row): `first` points to the cell's
  /// `count` points, contiguous (the cell-ordered copy; valid until the set
  /// is changed or rebuilt). A caller that runs many queries near one
  /// place (Dwa's rollouts from one pose) collects them once.
  template <class F>
  void for_each_cell(const Vec2<S>& q, S r, F f) const noexcept {
    if (!built_ || pts_.empty() || !all_finite(q.x, q.y, r) || r < S(0)) return;
    const CellRange cr = cells_around(q, r);
    if (count_in(cr.x0, cr.x1, cr.y0, cr.y1) == 0) return;
    for (long iy = cr.y0; iy <= cr.y1; ++iy) {
      if (count_in(cr.x0, cr.x1, iy, iy) == 0) continue;
      const std::size_t row = static_cast<std::size_t>(iy) * nx_;
      for (long ix = cr.x0; ix <= cr.x1; ++ix) {
        const std::size_t c = row + static_cast<std::size_t>(ix);
        if (start_[c + 1] > start_[c]) f(sorted_.data() + start_[c], start_[c + 1] - start_[c]);
      }
    }
  }

  /// True when any point lies within radius r of q.
  bool any_within(const Vec2<S>& q, S r) const noexcept {
    if (!built_ || pts_.empty() || !all_finite(q.x, q.y, r) || r < S(0)) return false;
    // As for_each_within, but stops at the first point found.
    const CellRange cr = cells_around(q, r);
    if (count_in(cr.x0, cr.x1, cr.y0, cr.y1) == 0) return false;
    const S r2 = r * r;
    for (long iy = cr.y0; iy <= cr.y1; ++iy) {
      if (count_in(cr.x0, cr.x1, iy, iy) == 0) continue;
      for (long ix = cr.x0; ix <= cr.x1; ++ix) {
        const std::size_t c = static_cast<std::size_t>(iy) * nx_ + static_cast<std::size_t>(ix);
        for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) {
          if ((sorted_[k] - q).squared_norm() <= r2) return true;
        }
      }
    }
    return false;
  }

  /// One look at the points within `reach` [m] of q (reach >= r): true
  /// when a point lies within r [m] of q (the answer of any_within(q, r),
  /// stopping at the first one found); otherwise `clear` receives the
  /// distance to the nearest point within reach, or reach when there is
  /// none (a lower bound of the true distance, to rounding). A row of cells
  /// is one contiguous run of the cell-ordered points, read in one loop;
  /// the cells within r are read first, and the look ends at the first
  /// point within r.
  bool probe(const Vec2<S>& q, S r, S reach, S& clear) const noexcept {
    clear = reach;
    if (!built_ || pts_.empty() || !all_finite(q.x, q.y, r, reach) || r < S(0) || reach < r) return false;
    const CellRange cr = cells_around(q, reach);
    if (count_in(cr.x0, cr.x1, cr.y0, cr.y1) == 0) return false;
    const S r2 = r * r;
    S best2 = reach * reach;
    // The smallest squared distance over the points of cells [x0, x1] of
    // row iy (one contiguous run; max() for none).
    auto run = [&](long iy, long x0, long x1) {
      S m = std::numeric_limits<S>::max();
      if (x0 > x1) return m;
      const std::size_t row = static_cast<std::size_t>(iy) * nx_;
      const std::size_t k1 = start_[row + static_cast<std::size_t>(x1) + 1];
      for (std::size_t k = start_[row + static_cast<std::size_t>(x0)]; k < k1; ++k) {
        const S dx = sorted_[k].x - q.x, dy = sorted_[k].y - q.y;
        const S d2 = dx * dx + dy * dy;
        m = d2 < m ? d2 : m;
      }
      return m;
    };
    // First the cells any_within(q, r) reads, ending at the first point
    // within r; then the rest of the reach square for the distance only.
    const CellRange ci = cells_around(q, r);
    const bool inner = ci.x0 <= ci.x1 && ci.y0 <= ci.y1;
    if (inner) {
      for (long iy = ci.y0; iy <= ci.y1; ++iy) {
        const std::size_t row = static_cast<std::size_t>(iy) * nx_;
        const std::size_t k1 = start_[row + static_cast<std::size_t>(ci.x1) + 1];
        for (std::size_t k = start_[row + static_cast<std::size_t>(ci.x0)]; k < k1; ++k) {
          const S dx = sorted_[k].x - q.x, dy = sorted_[k].y - q.y;
          const S d2 = dx * dx + dy * dy;
          if (d2 <= r2) return true;
          best2 = d2 < best2 ? d2 : best2;
        }
      }
    }
    for (long iy = cr.y0; iy <= cr.y1; ++iy) {
      if (inner && iy >= ci.y0 && iy <= ci.y1) {
        best2 = std::min({best2, run(iy, cr.x0, ci.x0 - 1), run(iy, ci.x1 + 1, cr.x1)});
      } else {
        best2 = std::min(best2, run(iy, cr.x0, cr.x1));
      }
    }
    clear = std::min(std::sqrt(best2), reach);
    return false;
  }

  /// Smallest signed distance from the footprint at `pose` (speed-scaled
  /// front margin at `speed`) to the points [m]: negative inside. Points
  /// farther than `horizon` [m] beyond the footprint's bounding radius are
  /// not considered (then max() is returned).
  S clearance(const Footprint<S>& fp, const Pose2<S>& pose, S speed = S(0), S horizon = S(2)) const noexcept {
    S best = std::numeric_limits<S>::max();
    const auto b = fp.bounds(speed);
    const S reach = std::max({std::hypot(b[0], b[2]), std::hypot(b[1], b[3]), std::hypot(b[0], b[3]),
                              std::hypot(b[1], b[2])});
    const S c = std::cos(pose.theta), s = std::sin(pose.theta);
    for_each_point_within(pose.position(), reach + horizon, [&](std::size_t, const Vec2<S>& p) {
      best = std::min(best, fp.signed_distance(pose, c, s, p, speed));
    });
    return best;
  }

  /// True when a point lies inside (or on) the footprint at `pose`.
  /// Cost grows with the number of cells the rectangle covers, not with the
  /// number of points: a non-empty cell entirely inside the rectangle is a
  /// hit without looking at its points, and only cells on the rectangle's
  /// outline are searched point by point (stopping at the first hit).
  bool collides(const Footprint<S>& fp, const Pose2<S>& pose, S speed = S(0)) const noexcept {
    if (!built_ || pts_.empty() || !pose.is_finite()) return false;
    const auto b = fp.bounds(speed);
    const S c = std::cos(pose.theta), s = std::sin(pose.theta);
    // Rectangle centre and half sizes in the world / body frame.
    const S bx = (b[0] + b[1]) / S(2), by = (b[2] + b[3]) / S(2);
    const S hx = (b[1] - b[0]) / S(2), hy = (b[3] - b[2]) / S(2);
    const Vec2<S> ctr{pose.x + c * bx - s * by, pose.y + s * bx + c * by};
    const S ex = std::abs(c) * hx + std::abs(s) * hy, ey = std::abs(s) * hx + std::abs(c) * hy;  // AABB half sizes
    auto inside = [&](const Vec2<S>& p) {
      const S dx = p.x - ctr.x, dy = p.y - ctr.y;
      return std::abs(c * dx + s * dy) <= hx && std::abs(-s * dx + c * dy) <= hy;
    };
    const long x0 = std::max(0L, cell_coord(ctr.x - ex, x0_)), x1 = std::min(static_cast<long>(nx_) - 1, cell_coord(ctr.x + ex, x0_));
    const long y0 = std::max(0L, cell_coord(ctr.y - ey, y0_)), y1 = std::min(static_cast<long>(ny_) - 1, cell_coord(ctr.y + ey, y0_));
    if (count_in(x0, x1, y0, y1) == 0) return false;
    // A cell of the bounding box that the rotated rectangle does not reach
    // (separated along one of the rectangle's axes by more than the
    // rounding of the coordinates) holds no point inside it: skipped.
    const S half = cell_ / S(2), ext = half * (std::abs(c) + std::abs(s));
    const S tol = S(64) * std::numeric_limits<S>::epsilon() *
                  (std::abs(ctr.x) + std::abs(ctr.y) + std::abs(x0_) + std::abs(y0_) + hx + hy + cell_ * S(nx_ + ny_));
    for (long iy = y0; iy <= y1; ++iy) {
      if (count_in(x0, x1, iy, iy) == 0) continue;
      for (long ix = x0; ix <= x1; ++ix) {
        const std::size_t cell = static_cast<std::size_t>(iy) * nx_ + static_cast<std::size_t>(ix);
        if (start_[cell] == start_[cell + 1]) continue;
        const S ax = x0_ + S(ix) * cell_, ay = y0_ + S(iy) * cell_;
        {
          const S dx = ax + half - ctr.x, dy = ay + half - ctr.y;
          if (std::abs(c * dx + s * dy) > hx + ext + tol || std::abs(-s * dx + c * dy) > hy + ext + tol) continue;
        }
        const int corners_in = int(inside({ax, ay})) + int(inside({ax + cell_, ay})) + int(inside({ax, ay + cell_})) +
                               int(inside({ax + cell_, ay + cell_}));
        if (corners_in == 4) return true;  // the rectangle is convex: the whole cell is inside
        for (std::size_t k = start_[cell]; k < start_[cell + 1]; ++k) {
          if (inside(sorted_[k])) return true;
        }
      }
    }
    return false;
  }

  static constexpr std::size_t npos = static_cast<std::size_t>(-1);  ///< "no index"

 private:
  // Call f(index, point) for every point within radius r of q.
  template <class F>
  void for_each_point_within(const Vec2<S>& q, S r, F&& f) const noexcept {
    const S r2 = r * r;
    for_each_cell(q, r, [&](const Vec2<S>* first, std::size_t count) {
      const std::size_t k0 = static_cast<std::size_t>(first - sorted_.data());
      for (std::size_t k = k0; k < k0 + count; ++k) {
        if ((sorted_[k] - q).squared_norm() <= r2) f(order_[k], sorted_[k]);
      }
    });
  }

  // Cells that can hold a point within r of q, clipped to the grid (so a
  // loop over them is bounded by the grid whatever r is).
  struct CellRange {
    long x0, x1, y0, y1;
  };
  CellRange cells_around(const Vec2<S>& q, S r) const noexcept {
    return {std::max(cell_coord(q.x - r, x0_), 0L), std::min(cell_coord(q.x + r, x0_), static_cast<long>(nx_) - 1),
            std::max(cell_coord(q.y - r, y0_), 0L), std::min(cell_coord(q.y + r, y0_), static_cast<long>(ny_) - 1)};
  }

  // Points in the cells [x0, x1] x [y0, y1] (inclusive, within the grid;
  // an empty range holds none), from the summed-area table.
  std::size_t count_in(long x0, long x1, long y0, long y1) const noexcept {
    if (x0 > x1 || y0 > y1) return 0;
    const std::size_t w = nx_ + 1;
    const std::size_t a = static_cast<std::size_t>(x0), b = static_cast<std::size_t>(x1) + 1;
    const std::size_t lo = static_cast<std::size_t>(y0) * w, hi = (static_cast<std::size_t>(y1) + 1) * w;
    return sat_[hi + b] - sat_[hi + a] - sat_[lo + b] + sat_[lo + a];
  }

  long cell_coord(S v, S origin) const noexcept {
    const S c = std::floor((v - origin) / cell_);
    if (!(c == c)) return 1000000000L;  // NaN (inf - inf): far outside, never cast
    return c > S(1e9) ? 1000000000L : (c < S(-1e9) ? -1000000000L : static_cast<long>(c));
  }
  std::size_t cell_index(const Vec2<S>& p) const noexcept {
    const long ix = std::min(static_cast<long>(nx_) - 1, std::max(0L, cell_coord(p.x, x0_)));
    const long iy = std::min(static_cast<long>(ny_) - 1, std::max(0L, cell_coord(p.y, y0_)));
    return static_cast<std::size_t>(iy) * nx_ + static_cast<std::size_t>(ix);
  }
  template <class F>
  void visit_cell(long ix, long iy, F&& f) const noexcept {
    if (ix < 0 || iy < 0 || ix >= static_cast<long>(nx_) || iy >= static_cast<long>(ny_)) return;
    const std::size_t c = static_cast<std::size_t>(iy) * nx_ + static_cast<std::size_t>(ix);
    for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) f(order_[k], sorted_[k]);
  }

  std::vector<Vec2<S>> pts_, sorted_;
  std::vector<std::size_t> order_, cell_of_, start_, sat_;
  std::size_t capacity_{0}, max_cells_{1}, nx_{0}, ny_{0};
  std::size_t dropped_{0}, rejected_{0};
  S cell_pref_{S(0.25)}, cell_{S(0.25)}, x0_{0}, y0_{0};
  bool built_{false};
};

}  // namespace pathctl
