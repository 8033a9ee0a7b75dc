// SPDX-License-Identifier: MIT
// pathctl - global planning on an occupancy grid (thesis section 6.3.1):
// KinematicAStar<S> (over world/occupancy_grid.hpp), an A* search whose nodes are expanded with Ackermann
// motion primitives (arcs of a few curvatures up to 1 / min_turn_radius),
// with a closed set over (x, y, heading) cells and the Euclidean distance to
// the goal as an admissible heuristic (every primitive costs at least its
// length, and no path is shorter than the straight line). The result is a
// list of drivable sub-paths (more than one only when reversing is allowed),
// each sampled with its exact heading and curvature.
//
// Collision test: a pose is free when the clearance of its cell is at least
// robot_radius + sqrt(2) x resolution; the sqrt(2) x resolution covers the
// position inside the cell and the extent of the occupied cell, so every
// point within robot_radius of the pose is outside every occupied cell.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "pathctl/core/angles.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/core/validation.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/world/occupancy_grid.hpp"

namespace pathctl {

/// Result of a global search.
template <class S>
struct GridPlan {
  std::vector<Polyline<S>> paths;  ///< sub-paths in driving order (direction in each)
  S length{0};                     ///< total path length [m]
  S cost{0};                       ///< search cost of the path
  int expansions{0};               ///< nodes expanded
};

/// Kinematic A* over an OccupancyGrid (section 6.3.1).
template <class S>
class KinematicAStar {
 public:
  /// Parameters, immutable once the object is built (defaults and units per field).
  struct Params {
    S step{S(0.5)};             ///< length of one motion primitive [m]
    S min_turn_radius{S(1.0)};  ///< Ackermann turning radius [m]; primitives reach 1 / this curvature
    int curvatures_per_side{2}; ///< primitives per side (evenly spaced up to the limit) besides the straight one
    int heading_bins{72};       ///< heading cells of the closed set (72: 5 deg)
    S state_cell{S(0.25)};      ///< position cell of the closed set [m]
    S robot_radius{S(0.4)};     ///< radius of the disc that must stay clear [m]
    S steer_cost{S(0.1)};       ///< extra cost per metre at full curvature (fraction of the length)
    S switch_cost{S(0.2)};      ///< cost of changing the curvature between primitives [m]
    bool allow_reverse{false};  ///< also expand reverse primitives
    S reverse_factor{S(2.0)};   ///< cost factor of reverse driving (>= 1)
    S cusp_cost{S(2.0)};        ///< cost of a change of driving direction [m]
    S goal_tolerance{S(0.3)};   ///< reaching the goal position within this [m]
    S goal_heading_tolerance{pi<S>()};  ///< ... and its heading within this [rad] (pi: any heading)
    int max_expansions{200000}; ///< search budget
    S sample_spacing{S(0.1)};   ///< collision-check and output spacing [m]

    /// Field-by-field check: the first field out of its documented range
    /// (static strings: firmware-safe).
    Validation validate() const noexcept {
      return detail::Validator("KinematicAStar::Params")
          .positive("step", step)
          .positive("min_turn_radius", min_turn_radius)
          .that(curvatures_per_side >= 1 && curvatures_per_side <= 8, "curvatures_per_side", curvatures_per_side, "in [1, 8]")
          .that(heading_bins >= 8 && heading_bins <= 720, "heading_bins", heading_bins, "in [8, 720]")
          .positive("state_cell", state_cell)
          .nonnegative("robot_radius", robot_radius)
          .nonnegative("steer_cost", steer_cost)
          .nonnegative("switch_cost", switch_cost)
          .that(is_finite(reverse_factor) && reverse_factor >= S(1), "reverse_factor", reverse_factor, "finite and >= 1")
          .nonnegative("cusp_cost", cusp_cost)
          .positive("goal_tolerance", goal_tolerance)
          .positive("goal_heading_tolerance", goal_heading_tolerance)
          .that(max_expansions > 0, "max_expansions", max_expansions, "> 0")
          .positive("sample_spacing", sample_spacing)
          .result();
    }
    /// True when every field is finite and within its documented range (validate().ok()).
    bool valid() const noexcept { return validate().ok(); }
  };

  /// A planner with the given parameters (check valid()).
  explicit KinematicAStar(Params p = Params{}) noexcept : p_(p) {}
  /// The parameters.
  const Params& params() const noexcept { return p_; }
  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return p_.valid(); }

  /// True when a disc of robot_radius at p is clear of occupied cells.
  bool free(const OccupancyGrid<S>& grid, const Vec2<S>& p) const noexcept {
    return grid.clearance(p) >= p_.robot_radius + std::sqrt(S(2)) * grid.resolution();
  }

  /// Plan from `start` to `goal` (world frame). The grid's clearance map is
  /// used (computed here if stale, hence the non-const grid). Errors with a
  /// message: invalid_params, invalid_input (non-finite or off-grid start or
  /// goal), blocked (the start or the goal is inside an inflated obstacle),
  /// not_found (no path within the budget).
  Result<GridPlan<S>> plan(OccupancyGrid<S>& grid, const Pose2<S>& start, const Pose2<S>& goal) const {
    if (!p_.valid()) return make_error(Status::invalid_params, "KinematicAStar: invalid parameters");
    if (grid.empty()) return make_error(Status::invalid_params, "KinematicAStar: empty grid");
    if (!start.is_finite() || !goal.is_finite()) {
      return make_error(Status::invalid_input, "KinematicAStar: start or goal pose is not finite");
    }
    int ix = 0, iy = 0;
    if (!grid.cell_of(start.position(), ix, iy)) return make_error(Status::invalid_input, "KinematicAStar: start is outside the grid");
    if (!grid.cell_of(goal.position(), ix, iy)) return make_error(Status::invalid_input, "KinematicAStar: goal is outside the grid");
    if (!grid.clearance_valid()) grid.update_clearance();
    if (!free(grid, start.position())) {
      return make_error(Status::blocked, "KinematicAStar: the start is inside an obstacle inflated by the robot radius");
    }
    if (!free(grid, goal.position())) {
      return make_error(Status::blocked, "KinematicAStar: the goal is inside an obstacle inflated by the robot radius");
    }
    return search(grid, start, goal);
  }

 private:
  struct Node {
    Pose2<S> pose{};
    S g{0}, f{0};
    S kappa{0};
    int parent{-1};
    bool reverse{false};
  };

  std::uint64_t key(const OccupancyGrid<S>& grid, const Pose2<S>& q, bool reverse) const noexcept {
    const auto cx = static_cast<std::int64_t>(std::floor((q.x - grid.origin().x) / p_.state_cell));
    const auto cy = static_cast<std::int64_t>(std::floor((q.y - grid.origin().y) / p_.state_cell));
    const S t = wrap_angle(q.theta) + pi<S>();
    auto hb = static_cast<std::int64_t>(std::floor(t / (S(2) * pi<S>()) * S(p_.heading_bins)));
    hb = std::min<std::int64_t>(std::max<std::int64_t>(hb, 0), p_.heading_bins - 1);
    return (static_cast<std::uint64_t>(cx & 0xFFFFFF) << 40) | (static_cast<std::uint64_t>(cy & 0xFFFFFF) << 16) |
           (static_cast<std::uint64_t>(hb) << 1) | (reverse ? 1u : 0u);
  }

  S heuristic(const Pose2<S>& q, const Pose2<S>& goal) const noexcept {
    return std::max(S(0), distance(q.position(), goal.position()) - p_.goal_tolerance);
  }

  bool at_goal(const Pose2<S>& q, const Pose2<S>& goal) const noexcept {
    return distance(q.position(), goal.position()) <= p_.goal_tolerance &&
           std::abs(wrap_angle(q.theta - goal.theta)) <= p_.goal_heading_tolerance;
  }

  // Pose after driving `len` along curvature k (reverse: backwards, k is the
  // curvature in the direction of travel).
  static Pose2<S> drive(const Pose2<S>& from, S k, S len, bool reverse) noexcept {
    if (!reverse) return integrate_twist(from, Twist2<S>{S(1), S(0), k}, len);
    const Pose2<S> flipped{from.x, from.y, wrap_angle(from.theta + pi<S>())};
    const Pose2<S> q = integrate_twist(flipped, Twist2<S>{S(1), S(0), k}, len);
    return {q.x, q.y, wrap_angle(q.theta + pi<S>())};
  }

  bool primitive_free(const OccupancyGrid<S>& grid, const Pose2<S>& from, S k, bool reverse) const noexcept {
    const int n = std::max(1, static_cast<int>(std::ceil(p_.step / p_.sample_spacing)));
    for (int i = 1; i <= n; ++i) {
      if (!free(grid, drive(from, k, p_.step * S(i) / S(n), reverse).position())) return false;
    }
    return true;
  }

  Result<GridPlan<S>> search(const OccupancyGrid<S>& grid, const Pose2<S>& start, const Pose2<S>& goal) const {
    const S k_max = S(1) / p_.min_turn_radius;
    std::vector<S> curv;
    curv.push_back(S(0));
    for (int i = 1; i <= p_.curvatures_per_side; ++i) {
      const S k = k_max * S(i) / S(p_.curvatures_per_side);
      curv.push_back(k);
      curv.push_back(-k);
    }
    std::vector<Node> nodes;
    nodes.reserve(4096);
    std::unordered_map<std::uint64_t, int> best;  // closed/open state -> node
    best.reserve(8192);
    std::vector<std::pair<S, int>> open;
    auto cmp = [](const std::pair<S, int>& a, const std::pair<S, int>& b) { return a.first > b.first; };
    std::vector<char> closed;
    Node root;
    root.pose = start;
    root.f = heuristic(start, goal);
    nodes.push_back(root);
    closed.push_back(0);
    best[key(grid, start, false)] = 0;
    open.push_back({root.f, 0});
    int expansions = 0;
    int found = -1;
    while (!open.empty()) {
      std::pop_heap(open.begin(), open.end(), cmp);
      const int cur = open.back().second;
      const S fcur = open.back().first;
      open.pop_back();
      if (closed[static_cast<std::size_t>(cur)] || fcur > nodes[static_cast<std::size_t>(cur)].f) continue;
      closed[static_cast<std::size_t>(cur)] = 1;
      const Node n = nodes[static_cast<std::size_t>(cur)];
      if (at_goal(n.pose, goal)) {
        found = cur;
        break;
      }
      if (++expansions > p_.max_expansions) break;
      for (int dir = 0; dir < (p_.allow_reverse ? 2 : 1); ++dir) {
        const bool rev = dir == 1;
        for (S k : curv) {
          if (!primitive_free(grid, n.pose, k, rev)) continue;
          Node c;
          c.pose = drive(n.pose, k, p_.step, rev);
          c.kappa = k;
          c.reverse = rev;
          c.parent = cur;
          S cost = p_.step * (S(1) + p_.steer_cost * std::abs(k) / k_max);
          if (rev) cost *= p_.reverse_factor;
          if (cur != 0 && std::abs(k - n.kappa) > S(1e-9)) cost += p_.switch_cost;
          if (cur != 0 && rev != n.reverse) cost += p_.cusp_cost;
          c.g = n.g + cost;
          c.f = c.g + heuristic(c.pose, goal);
          const std::uint64_t kk = key(grid, c.pose, rev);
          auto it = best.find(kk);
          if (it != best.end()) {
            Node& old = nodes[static_cast<std::size_t>(it->second)];
            if (closed[static_cast<std::size_t>(it->second)] || old.g <= c.g) continue;
            // A better way into an open state: replace it (the stale heap
            // entry is skipped by its f).
            old = c;
            open.push_back({c.f, it->second});
            std::push_heap(open.begin(), open.end(), cmp);
            continue;
          }
          const int idx = static_cast<int>(nodes.size());
          nodes.push_back(c);
          closed.push_back(0);
          best.emplace(kk, idx);
          open.push_back({c.f, idx});
          std::push_heap(open.begin(), open.end(), cmp);
        }
      }
    }
    if (found < 0) {
      return make_error(Status::not_found, expansions > p_.max_expansions
                                               ? "KinematicAStar: no path within " + std::to_string(p_.max_expansions) + " expansions"
                                               : std::string("KinematicAStar: the goal is not reachable"));
    }
    return extract(nodes, found, expansions);
  }

  Result<GridPlan<S>> extract(const std::vector<Node>& nodes, int leaf, int expansions) const {
    std::vector<int> chain;
    for (int j = leaf; j >= 0; j = nodes[static_cast<std::size_t>(j)].parent) chain.push_back(j);
    std::reverse(chain.begin(), chain.end());
    GridPlan<S> plan;
    plan.cost = nodes[static_cast<std::size_t>(leaf)].g;
    plan.expansions = expansions;
    if (chain.size() < 2) {
      return make_error(Status::goal_reached, "KinematicAStar: the start is already within the goal tolerance");
    }
    const int n = std::max(1, static_cast<int>(std::ceil(p_.step / p_.sample_spacing)));
    std::vector<PathSample<S>> samples;
    bool reverse = nodes[static_cast<std::size_t>(chain[1])].reverse;
    auto travel = [](const Pose2<S>& q, bool rev) { return rev ? wrap_angle(q.theta + pi<S>()) : q.theta; };
    auto flush = [&](bool rev) -> Status {
      PolylineOptions<S> po;
      po.direction = rev ? Direction::reverse : Direction::forward;
      auto r = Polyline<S>::create_from_samples(samples, po);
      if (!r) return r.error().code;
      plan.length += r.value().length();
      plan.paths.push_back(std::move(r).value());
      return Status::ok;
    };
    {
      const Node& a = nodes[static_cast<std::size_t>(chain[0])];
      const Node& b = nodes[static_cast<std::size_t>(chain[1])];
      samples.push_back({a.pose.x, a.pose.y, travel(a.pose, reverse), b.kappa, S(0)});
    }
    for (std::size_t i = 1; i < chain.size(); ++i) {
      const Node& a = nodes[static_cast<std::size_t>(chain[i - 1])];
      const Node& b = nodes[static_cast<std::size_t>(chain[i])];
      if (b.reverse != reverse) {
        const Status st = flush(reverse);
        if (st != Status::ok) return make_error(st, "KinematicAStar: could not build a sub-path");
        reverse = b.reverse;
        samples.clear();
        samples.push_back({a.pose.x, a.pose.y, travel(a.pose, reverse), b.kappa, S(0)});
      } else if (!samples.empty()) {
        samples.back().kappa = (samples.back().kappa + b.kappa) / S(2);  // joint: mean curvature
      }
      for (int k = 1; k <= n; ++k) {
        const Pose2<S> q = drive(a.pose, b.kappa, p_.step * S(k) / S(n), b.reverse);
        samples.push_back({q.x, q.y, travel(q, b.reverse), b.kappa, S(0)});
      }
    }
    const Status st = flush(reverse);
    if (st != Status::ok) return make_error(st, "KinematicAStar: could not build a sub-path");
    return plan;
  }

  Params p_;
};

}  // namespace pathctl
