// SPDX-License-Identifier: MIT
// pathctl::detail - free distance along a circular arc among obstacle
// points: the distance a disc of radius r can travel with constant (v, w)
// from a pose before it touches a point (eqs. 5.7-5.10 give the arc). Shared
// by Dwa and PotentialField.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "pathctl/core/types.hpp"
#include "pathctl/world/obstacle_set.hpp"

namespace pathctl {
namespace detail {

/// The non-empty obstacle cells within reach of one pose, each a run of
/// its points with a circle that holds them, in the pose's frame: what a
/// caller rolling out many arcs from one pose (Dwa) reads instead of the
/// grid. An arc can only touch the points of cells whose circle comes
/// within the disc radius of the arc's full circle (or line) and, for an
/// arc that turns by less than half a turn, lies ahead of the pose: a test
/// of a few products per cell and arc, so most arcs read a few cells or
/// none. Holds up to N cells; `complete` is false when more were within
/// reach (then free_distance_on_arc reads the grid as without it).
template <class S, std::size_t N = 256>
struct NearCells {
  static_assert(N >= 1 && N <= 65535, "NearCells: 1 to 65535 cells");
  /// One non-empty grid cell.
  struct Cell {
    const Vec2<S>* first{nullptr};  ///< its points (world frame [m]), contiguous
    std::size_t count{0};           ///< how many points
    Vec2<S> centre{};               ///< centre of its circle (world frame [m])
    S x{0};                         ///< centre of its circle, ahead of the pose [m]
    S y{0};                         ///< centre of its circle, left of the pose [m]
    S radius{0};                    ///< radius of the circle [m] (half the diagonal of the points' box)
    S near{0};                      ///< centre's distance from the pose less radius: no point of the cell is nearer [m]
  };
  std::array<Cell, N> cells{};  ///< the cells collected, cells[0, size), nearest (by `near`) first
  std::size_t size{0};          ///< how many cells were collected
  bool complete{false};         ///< every cell within reach was collected
  const ObstacleSet<S>* set{nullptr};  ///< the set they were collected from
  Pose2<S> pose{};              ///< the pose they were collected around
  S cos_theta{1};               ///< cos(pose.theta)
  S sin_theta{0};               ///< sin(pose.theta)
  S reach{0};                   ///< half-side of the square around the pose they cover [m]

  /// Collect the non-empty cells of `from` that can hold a point within the
  /// square of half-side `within` [m] around `at`'s position; the value of
  /// `complete`.
  bool collect(const ObstacleSet<S>& from, const Pose2<S>& at, S within) noexcept {
    size = 0;
    complete = is_finite(within) && within >= S(0);
    this->set = &from;
    pose = at;
    reach = within;
    if (!complete) return false;
    cos_theta = std::cos(at.theta);
    sin_theta = std::sin(at.theta);
    const S c = cos_theta, s = sin_theta;
    from.for_each_cell(at.position(), within, [&](const Vec2<S>* first, std::size_t count) {
      if (size == N) {
        complete = false;
        return;
      }
      S x0 = first[0].x, x1 = x0, y0 = first[0].y, y1 = y0;
      for (std::size_t i = 1; i < count; ++i) {
        x0 = std::min(x0, first[i].x);
        x1 = std::max(x1, first[i].x);
        y0 = std::min(y0, first[i].y);
        y1 = std::max(y1, first[i].y);
      }
      Cell& cell = cells[size++];
      cell.first = first;
      cell.count = count;
      cell.centre = {(x0 + x1) / S(2), (y0 + y1) / S(2)};
      const S dx = cell.centre.x - at.x, dy = cell.centre.y - at.y;
      cell.x = c * dx + s * dy;
      cell.y = c * dy - s * dx;
      // sqrt of the squares (hypot only when they overflow): bounds to
      // rounding, which the margins of the arcs cover.
      auto norm = [](S a, S b) {
        const S n2 = a * a + b * b;
        return n2 < std::numeric_limits<S>::max() ? std::sqrt(n2) : std::hypot(a, b);
      };
      cell.radius = norm(x1 - x0, y1 - y0) / S(2);
      cell.near = norm(cell.x, cell.y) - cell.radius;
    });
    // Nearest first (a heap sort: n log n, in place).
    const auto by_near = [](const Cell& a, const Cell& b) { return a.near < b.near; };
    std::make_heap(cells.begin(), cells.begin() + static_cast<std::ptrdiff_t>(size), by_near);
    std::sort_heap(cells.begin(), cells.begin() + static_cast<std::ptrdiff_t>(size), by_near);
    return complete;
  }
};

/// The samples of an arc of free_distance_on_arc (below): the disc
/// radius r it checks [m], its curvature [1/m] and direction (+1 forwards,
/// -1 backwards), the sample spacing [m], the count n of samples and the
/// margin [m] for the rounding of the sampled poses.
template <class S>
struct ArcSamples {
  S r{0};       ///< disc radius of the check [m]
  S kappa{0};   ///< curvature of the arc [1/m]
  S dir{1};     ///< +1 forwards, -1 backwards
  S step{0};    ///< sample spacing [m]
  S margin{0};  ///< rounding margin [m]
  long n{0};    ///< samples j = 1..n at arc length j step
  double per_step{0};  ///< 1 / step [1/m]
  /// Samples j = 1, 2, ... (at most n) after a point whose arc length j step
  /// is strictly less than `free_arc`: those a skip may pass over, or one
  /// fewer (the quotient is a product with 1 / step, which may round it
  /// either way by an ulp: the check takes one off when it rounded up, a
  /// skip one short when it rounded down only queries one sample more).
  long inside(S free_arc) const noexcept {
    if (!(free_arc > step)) return 0L;
    long c = static_cast<long>(std::min(std::floor(static_cast<double>(free_arc) * per_step), static_cast<double>(n)));
    if (S(c) * step >= free_arc) --c;
    return c;
  }
};

/// The sampling of one arc (the rules of free_distance_on_arc below), or
/// its answer when that is decided before any sample (true, in `answer`).
template <class S>
inline bool arc_samples(const Pose2<S>& pose, S here, S v, S w, S radius, S horizon, S step, ArcSamples<S>& a,
                        S& answer) noexcept {
  const S speed = std::abs(v);
  if (!(speed > S(1e-6))) {
    answer = clamp(here - radius, S(0), horizon);
    return true;
  }
  a.r = here < radius ? here - S(1e-3) : radius;
  if (!(a.r > S(0))) {
    answer = S(0);
    return true;
  }
  // No sample of an arc of length horizon is farther than horizon from the
  // start, so when the nearest point is beyond horizon + r the arc is free.
  if (here > horizon + a.r) {
    answer = horizon;
    return true;
  }
  a.kappa = w / speed;
  a.dir = v >= S(0) ? S(1) : S(-1);
  // The sample count is fixed in integers before the loop (at most
  // kMaxArcSamples; callers validate horizon / step far below that).
  constexpr long kMaxArcSamples = 100000;
  if (!(step > S(0)) || !(horizon > S(0))) {
    answer = S(0);
    return true;
  }
  const double wanted = std::floor(static_cast<double>(horizon) / static_cast<double>(step) + 1e-9);
  a.n = wanted >= double(kMaxArcSamples) ? kMaxArcSamples : static_cast<long>(wanted);
  a.step = step;
  a.per_step = 1.0 / static_cast<double>(step);
  // A micrometre (and a relative margin) for the rounding of the sampled
  // poses in the arguments that free samples below.
  a.margin = S(1e-6) + S(64) * std::numeric_limits<S>::epsilon() * (std::abs(pose.x) + std::abs(pose.y) + horizon);
  return false;
}

/// Arc length [m] a disc of radius `radius` can travel from `pose` with
/// constant speed v [m/s] and yaw rate w [rad/s] before it touches a point of
/// `obstacles`, looking `horizon` metres ahead in steps of `step` metres (the
/// last free sample counts; `horizon` is returned when the arc is free). For
/// v = 0 the disc turns on the spot and the distance is its current
/// clearance (so standing still never scores as "free"). A disc that already
/// touches (after grazing between samples) may move along arcs that do not
/// bring it closer than it is: the threshold drops to its current distance.
/// `here` is the obstacles' distance from `pose` [m] (obstacles->distance),
/// which a caller rolling out many arcs from one pose computes once.
/// Samples closer to the start than `here - r` (along the arc, so also in a
/// straight line) cannot touch a point and are not queried, nor are those
/// that a queried sample's distance to the points frees: the result is the
/// same as querying every sample, at a fraction of the cost.
/// `near`, when given, holds the obstacle cells of `obstacles` around this
/// same pose, collected since the set was last changed (NearCells::collect,
/// complete and covering horizon + radius + 1 mm; otherwise the grid is
/// read): only the cells whose circle comes within r of the arc's full
/// circle (and, for less than half a turn, not behind the pose) are read,
/// and those only once a sample can reach them, with the same result.
template <class S, std::size_t N = 256>
inline S free_distance_on_arc(const ObstacleSet<S>* obstacles, const Pose2<S>& pose, S here, S v, S w, S radius,
                              S horizon, S step, const NearCells<S, N>* near = nullptr) noexcept {
  if (obstacles == nullptr || obstacles->empty()) return horizon;
  ArcSamples<S> a;
  S answer = horizon;
  if (arc_samples(pose, here, v, w, radius, horizon, step, a, answer)) return answer;
  const S r = a.r, margin = a.margin;
  const long n = a.n;
  // Every sample within arc length (here - r) of the start is at least r
  // from every point (a chord is no longer than its arc): the first sample
  // that can touch is the first one beyond that (with the margin).
  long k = a.inside(here - r - margin) + 1;
  S travelled = k > 1 ? S(k - 1) * step : S(0);
  const bool use_near = near != nullptr && near->complete && near->set == obstacles && near->pose.x == pose.x &&
                        near->pose.y == pose.y && near->pose.theta == pose.theta &&
                        horizon + radius + S(1e-3) <= near->reach;
  // The pose's cos and sin: the cells' when they serve this pose.
  const S cos_theta = use_near ? near->cos_theta : std::cos(pose.theta);
  const S sin_theta = use_near ? near->sin_theta : std::sin(pose.theta);
  // Exact arc (eqs. 5.8 / 5.10): unit speed along curvature kappa for d metres.
  auto sample = [&](S d) { return integrate_twist(pose, cos_theta, sin_theta, Twist2<S>{a.dir, S(0), a.kappa}, d); };
  // Sample k (at arc length d) is free, and so are those that follow
  // within `clear` less r (a lower bound of its distance to every point a
  // sample can touch): k moves to the last of them.
  auto free_from = [&](S d, S clear) {
    travelled = d;
    const long skip = std::min(a.inside(clear - r - margin), n - k);
    if (skip > 0) {
      k += skip;
      travelled = S(k) * step;
    }
  };
  if (!use_near) {
    // The same argument at every sample queried: its distance to the points
    // frees the samples that follow within that distance less r. Each
    // sample queried is decided by ObstacleSet::probe: any_within's answer
    // (its cells first, stopping at the first point within r), and
    // otherwise its distance to the points looked up no farther than eight
    // steps beyond r, in one look.
    const S reach = r + S(8) * step;
    for (; k <= n; ++k) {
      const S d = S(k) * step;
      S clear = reach;
      if (obstacles->probe(sample(d).position(), r, reach, clear)) return travelled;
      free_from(d, clear);
    }
    return horizon;
  }
  // Over the cells near the pose, nearest first: a sample at arc length d
  // can only touch a cell whose `near` is at most d + r (the chord again),
  // so the cells are admitted as the samples reach them, and of those only
  // the cells whose circle comes within r (and the margin) of the arc's
  // full circle are kept. That circle's centre is (0, dir / kappa) in the
  // pose's frame, its radius R = 1 / |kappa|. For a cell centre (x, y) at
  // distance rho from it, F = |kappa| (x^2 + y^2) - 2 s y (s the sign of
  // dir kappa) is |kappa| (rho^2 - R^2), so its distance |rho - R| from the
  // circle is |F| / (1 + |kappa| rho), with |kappa| rho = |(|kappa| x,
  // |kappa| y - s)| (no cancellation as kappa goes to 0); kappa = 0 gives
  // |F| / 2 = |y|, the distance from the line. A
  // sample is then decided by the points of the cells kept (a cell whose
  // circle is beyond r of it unread); it is free when none are, and its
  // distance to them (to the circles of those unread), or to the cell
  // waiting (its `near` less d: the others are farther), frees the samples
  // that follow.
  const S ak = std::abs(a.kappa), sg = a.dir * a.kappa < S(0) ? S(-1) : S(1);
  // An arc that turns by at most pi (|kappa| horizon <= pi, a margin
  // aside) stays ahead of the pose in its direction of travel (dir x =
  // R sin(|kappa| d) >= 0): cells wholly behind it are passed over too.
  const bool half_turn = ak * horizon <= S(3.1);
  const S eps = std::numeric_limits<S>::epsilon();
  const auto& cells = near->cells;
  // Every sample is within horizon of the pose (a chord again): cells with
  // no point within horizon + r of it (`near` beyond that) are never read,
  // the count ends before the first of them.
  std::size_t count = near->size;
  {
    const S last = horizon + r + margin;
    std::size_t lo = 0, hi = count;
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (cells[mid].near > last) {
        hi = mid;
      } else {
        lo = mid + 1;
      }
    }
    count = lo;
  }
  std::array<std::uint16_t, N> kept;  // kept[0, m) are filled before they are read
  std::size_t next = 0, m = 0;
  S kept_near = std::numeric_limits<S>::max();  // the least `near` of the cells kept
  // Cells are admitted eight steps before a sample can reach them, so a
  // cell waiting frees at least those eight steps (at the first sample only
  // those it can reach: an arc that touches there reads no more).
  const S ahead = S(8) * step;
  for (S look = S(0); k <= n; ++k, look = ahead) {
    const S d = S(k) * step;
    // Cells far from the circle are passed over (no sample touches them);
    // the first that this sample cannot reach yet waits, and its `near`
    // bounds the skip.
    for (; next < count; ++next) {
      const auto& c = cells[next];
      if (c.near - r - margin > d + look) break;
      const S out = c.radius + r + margin;
      if (half_turn && a.dir * c.x < -out) continue;
      const S q2 = c.x * c.x + c.y * c.y;
      const S f = ak * q2 - S(2) * sg * c.y;
      const S kx = ak * c.x, ky = ak * c.y - sg;
      const S lim = out * (S(1) + std::sqrt(kx * kx + ky * ky));
      if (std::abs(f) > lim + S(16) * eps * (ak * q2 + S(2) * std::abs(c.y) + lim)) continue;
      kept[m++] = static_cast<std::uint16_t>(next);
      kept_near = std::min(kept_near, c.near);
    }
    if (m == 0 && next == count) return horizon;
    // No point of the cell waiting (nor of those after it) is within this
    // of the sample.
    const S wait = next < count ? cells[next].near - d : std::numeric_limits<S>::max();
    S clear = std::min(wait, kept_near - d);
    if (clear - r - margin <= S(0)) {
      const Vec2<S> q = sample(d).position();
      const S r2 = r * r;
      S best2 = std::numeric_limits<S>::max(), far2 = best2, far_radius = S(0);
      for (std::size_t j = 0; j < m; ++j) {
        const auto& c = cells[kept[j]];
        // A cell whose circle is beyond r of the sample is not read: its
        // points are at least (distance - radius) away.
        const S ex = c.centre.x - q.x, ey = c.centre.y - q.y, e2 = ex * ex + ey * ey;
        const S reach = c.radius + r + margin;
        if (e2 > reach * reach) {
          far2 = std::min(far2, e2);
          far_radius = std::max(far_radius, c.radius);
          continue;
        }
        for (std::size_t i = 0; i < c.count; ++i) {
          const S dx = c.first[i].x - q.x, dy = c.first[i].y - q.y;
          const S d2 = dx * dx + dy * dy;
          if (d2 <= r2) return travelled;
          best2 = d2 < best2 ? d2 : best2;
        }
      }
      clear = std::min({wait, std::sqrt(best2), std::sqrt(far2) - far_radius - margin});
    }
    free_from(d, clear);
  }
  return horizon;
}

/// As above, the distance from `pose` to the obstacles computed here.
template <class S>
inline S free_distance_on_arc(const ObstacleSet<S>* obstacles, const Pose2<S>& pose, S v, S w, S radius, S horizon,
                              S step) noexcept {
  if (obstacles == nullptr || obstacles->empty()) return horizon;
  return free_distance_on_arc(obstacles, pose, obstacles->distance(pose.position()), v, w, radius, horizon, step);
}

}  // namespace detail
}  // namespace pathctl
