// SPDX-License-Identifier: MIT
// pathctl - LocalPlanner: the local path planner of thesis section 5.3.
//
// Given the robot's pose and speed, a global path and obstacle points, it
// searches a tree of kinematically feasible poses near the global path and
// returns a smooth, collision-free local path.
//
//  * Search (5.3.1): a node is expanded with car-like kinematics into one
//    straight successor and left/right arcs at the steering limit (curvature
//    +-tan(max_steer) / wheelbase), each `step` metres long, the step scaled
//    by speed and update interval. Circular discretisation: a new node is a
//    duplicate when it lies inside the circle of a node of the same level,
//    the radius being the distance between neighbouring successors of one
//    parent. Depth and node limits. Orders: beam (breadth-first keeping the
//    best (max_nodes - 1) / depth nodes of each level, the default),
//    breadth-first, A* (g + h) and greedy (h), h = arc length left along the
//    global path.
//  * Costs (5.3.2), linear in each criterion except the obstacle term: the
//    distance to the global path, its increase over the parent, |curvature|,
//    the change of curvature, and eq. 5.1
//      zeta = cos(alpha) (1 - |cos(beta / 2)|) (exp(k / d_min) - 1),
//    alpha the bearing of the nearest obstacle from the node (counted only in
//    front, |alpha| <= pi/2), beta the bearing of the node's nearest global
//    path point, d_min the footprint's clearance. Constraints: the corridor
//    around the global path, and no obstacle point inside the footprint
//    grown by the static margin and the speed-scaled front margin, checked
//    along every edge.
//  * Restructuring (5.3.3): from the root, one constant-curvature arc to
//    every leaf (the arc tangent to the robot's heading through the leaf),
//    re-scored and checked like tree edges; the best valid arc is the local
//    path (Status::ok), otherwise the best tree path (Status::fallback). No
//    valid successor at all: Status::blocked.
//  * Output: a Polyline in the world or the robot frame, rebuilt in the
//    caller-owned Workspace. After Workspace::reserve() (or the first plan)
//    a replan does not allocate.
// Nothing is fixed for one robot: footprint, wheelbase, steering limit,
// weights and limits are parameters (defaults of the original
// implementation where it had them).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "pathctl/core/angles.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/core/validation.hpp"
#include "pathctl/model/bicycle.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/world/footprint.hpp"
#include "pathctl/world/obstacle_set.hpp"

namespace pathctl {

/// Order in which the local planner expands nodes.
/// Order in which the local planner expands nodes. `beam` is breadth-first
/// with a per-level budget: each level keeps its best (max_nodes - 1) / depth
/// nodes by g + h, so the tree always reaches the full depth within the node
/// limit (see docs/planning.md for the comparison on the chapter-5 oval).
enum class SearchOrder { breadth_first, a_star, greedy, beam };

/// Frame of the local path.
enum class PathFrame { world, robot };

/// Weights and the obstacle gain of the node costs (section 5.3.2).
template <class S>
struct PlannerWeights {
  S distance{S(3.5)};           ///< distance to the global path [1/m]
  S distance_change{S(1.5)};    ///< increase of that distance over the parent [1/m]
  S curvature{S(4.0)};          ///< |curvature| [m]
  S curvature_change{S(3.0)};   ///< |curvature - parent's| [m]
  S obstacle{S(5.0)};           ///< weight of eq. 5.1
  S k_obstacle{S(0.3)};         ///< k of eq. 5.1 [m]
};

/// The local planner of section 5.3. `Model` supplies the scalar type and,
/// for car-like models, the wheelbase and steering limit of the successors.
/// `Obstacles` is any type with the `ObstacleSet<S>` query interface (empty,
/// nearest, point, collides), e.g. a costmap adapter.
template <class Model, class Obstacles = ObstacleSet<typename Model::Scalar>>
class LocalPlanner {
 public:
  /// Scalar type (float or double).
  using S = typename Model::Scalar;

  /// Parameters, immutable once the object is built (defaults and units per field).
  struct Params {
    S update_interval{S(0.15)};  ///< time the step is scaled with [s] (step = |v| x interval)
    S min_step{S(0.3)};          ///< step length bounds [m]
    S max_step{S(1.2)};  ///< upper bound of the step length [m] (<= 100)
    S max_steer{deg_to_rad(S(35))};  ///< steering limit of the successors [rad] (35 deg in the original)
    S wheelbase{S(0.5)};         ///< car-like kinematics of the successors [m] (the model's, if it has one)
    int depth{10};               ///< tree depth
    int max_nodes{400};          ///< node limit
    SearchOrder order{SearchOrder::beam};  ///< see docs/planning.md for the comparison
    S corridor{S(2.5)};          ///< largest distance to the global path [m]
    Footprint<S> footprint{};    ///< robot footprint (reference point = pose)
    S safety{S(0.55)};           ///< static safety margin around the footprint [m] (0.55 in the original)
    S front_margin_per_speed{S(0.2)};  ///< dynamic front margin per m/s [s]
    PlannerWeights<S> weights{};  ///< cost weights of eq. 5.1
    bool restructure{true};  ///< restructure the tree path (sec. 5.3.3)
    /// Curvature cost on |kappa - kappa of the global path| instead of
    /// |kappa| (the thesis): a node that bends with the global path is not
    /// penalised, which removes the corner-cutting bias on tight curves.
    bool curvature_relative{true};
    bool full_length_arcs{true};  ///< arcs as long as straight steps
    bool stop_at_first_leaf{false};  ///< A*/greedy: stop at the first full-depth node popped
    PathFrame frame{PathFrame::world};  ///< frame of the output path
    S sample_spacing{S(0.1)};    ///< spacing of the output path and of edge checks [m]

    /// Field-by-field check: the first field out of its documented range
    /// (static strings: firmware-safe).
    Validation validate() const noexcept {
      return detail::Validator("LocalPlanner::Params")
          .positive("update_interval", update_interval)
          .positive("min_step", min_step)
          // Bounds on the work and memory sized from these (issue 15.4).
          .that(is_finite(max_step) && max_step >= min_step && max_step <= S(100), "max_step", max_step, "in [min_step, 100] m")
          .that(is_finite(max_steer) && max_steer > S(0) && max_steer < pi<S>() / S(2), "max_steer", max_steer, "in (0, pi/2)")
          .positive("wheelbase", wheelbase)
          .that(depth >= 1 && depth <= 64, "depth", depth, "in [1, 64]")
          .that(max_nodes >= 4 && max_nodes <= 100000, "max_nodes", max_nodes, "in [4, 100000]")
          .positive("corridor", corridor)
          .sub("footprint", footprint.validate())
          .nonnegative("safety", safety)
          .nonnegative("front_margin_per_speed", front_margin_per_speed)
          .that(is_finite(sample_spacing) && sample_spacing >= S(1e-3), "sample_spacing", sample_spacing, "finite and >= 1e-3 m")
          .that(S(depth) * max_step / sample_spacing <= S(100000), "sample_spacing", sample_spacing, "at least depth * max_step / 100000")
          .nonnegative("weights.distance", weights.distance)
          .nonnegative("weights.distance_change", weights.distance_change)
          .nonnegative("weights.curvature", weights.curvature)
          .nonnegative("weights.curvature_change", weights.curvature_change)
          .nonnegative("weights.obstacle", weights.obstacle)
          .nonnegative("weights.k_obstacle", weights.k_obstacle)
          .result();
    }
    /// True when every field is finite and within its documented range (validate().ok()).
    bool valid() const noexcept { return validate().ok(); }
  };

  /// A tree node.
  struct Node {
    Pose2<S> pose{};  ///< pose at the end of the edge [m, m, rad]
    S kappa{0};       ///< curvature of the edge from the parent [1/m]
    S g{0};           ///< accumulated cost
    S h{0};           ///< remaining length along the global path [m]
    S d2p{0};         ///< distance to the global path [m]
    S s{0};           ///< arc length of the projection on the global path [m]
    Index segment{0}; ///< its segment (projection hint)
    int parent{-1};  ///< index of the parent node (-1: root)
    int depth{0};  ///< depth in the tree
    bool expanded{false};  ///< successors generated
    bool pruned{false};  ///< dropped from its level by the beam
  };

  /// Caller-owned working memory. reserve() once; replans reuse it.
  struct Workspace {
    std::vector<Node> nodes;  ///< the search tree
    std::vector<int> open;                 ///< binary heap (A*, greedy) or FIFO (BFS)
    std::vector<std::vector<int>> levels;  ///< node indices per depth (duplicate test)
    std::vector<PathSample<S>> samples;    ///< output samples
    std::vector<int> chain;                ///< root-to-leaf node chain
    Polyline<S> path;                      ///< the local path
    Status status{Status::not_found};  ///< status of the last plan
    bool restructured{false};  ///< ws.path is the restructured constant-curvature arc
    bool in_collision{false};  ///< the robot's footprint (with its own margin) already touches an obstacle
    bool goal_blocked{false};  ///< the end pose of the global path is inside an obstacle
    int expanded{0};           ///< nodes expanded in the last plan
    int depth_reached{0};      ///< depth of the emitted leaf

    /// Reserve memory for plans with `p` (the one allocating call; invalid params reserve nothing).
    void reserve(const Params& p) {
      if (!p.valid()) return;  // sizes come from the parameters: only valid (bounded) ones
      // The beam generates up to three candidates per kept node.
      const auto n = static_cast<std::size_t>(p.max_nodes) * (p.order == SearchOrder::beam ? 3 : 1) + 8;
      nodes.reserve(n);
      open.reserve(n);
      levels.resize(static_cast<std::size_t>(p.depth) + 1);
      for (auto& l : levels) l.reserve(n);
      const auto max_samples =
          static_cast<std::size_t>(std::ceil(S(p.depth) * p.max_step / p.sample_spacing)) + 4 +
          static_cast<std::size_t>(p.depth) * 2;
      samples.reserve(max_samples);
      chain.reserve(static_cast<std::size_t>(p.depth) + 2);
      path.reserve(max_samples);
    }
  };

  /// A planner with `p`; the successors use the model's wheelbase and steering limit where it has them.
  explicit LocalPlanner(Params p = Params{}, Model model = Model{}) noexcept : p_(from_model(p, model)) {}

  /// The parameters.
  const Params& params() const noexcept { return p_; }
  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return p_.valid(); }

  /// Plan from `start` (world frame) at `speed` [m/s] along `global` among
  /// `obstacles`; the path is in ws.path. Returns
  ///  - ok: the restructured constant-curvature path;
  ///  - fallback: the best tree path (no valid arc);
  ///  - not_found: the end of the global path is inside an obstacle and
  ///    within the planning horizon; ws.path holds the best partial path,
  ///    which stops short of it (ws.goal_blocked);
  ///  - blocked: no valid motion, or the robot is already in collision
  ///    (ws.in_collision); ws.path is empty - stop;
  ///  - invalid_params, invalid_input (non-finite pose or speed),
  ///    empty_path, degenerate_path (zero-length global path).
  ///
  /// `hint` (optional) is the robot's projection hint on `global`, e.g. the
  /// follower's; it disambiguates paths that pass a place more than once.
  template <class Path>
  Status plan(const Pose2<S>& start, S speed, const Path& global, const Obstacles& obstacles,
              Workspace& ws, const ProjectionHint<S>* hint = nullptr) const noexcept {
    ws.expanded = 0;
    ws.depth_reached = 0;
    ws.restructured = false;
    ws.in_collision = false;
    ws.goal_blocked = false;
    ws.status = run(start, speed, global, obstacles, ws, hint);
    if (ws.status != Status::ok && ws.status != Status::fallback && ws.status != Status::not_found) {
      ws.samples.clear();
      ws.path.rebuild(ws.samples.data(), 0);
    }
    return ws.status;
  }

  /// Length of the planning horizon at `speed`: depth x step [m].
  S horizon(S speed) const noexcept { return S(p_.depth) * step_length(speed); }

 private:
  static Params from_model(Params p, const Model& m) noexcept {
    if constexpr (std::is_same<typename Model::Command, SteerCommand<S>>::value) {
      p.wheelbase = m.wheelbase() * (std::is_same<Model, BiSteer<S>>::value ? S(0.5) : S(1));
      p.max_steer = std::min(p.max_steer, m.limits().max_steer);
    } else {
      (void)m;
    }
    return p;
  }

  S step_length(S speed) const noexcept {
    return clamp(std::abs(speed) * p_.update_interval, p_.min_step, p_.max_step);
  }

  Footprint<S> grown() const noexcept {
    Footprint<S> f = p_.footprint;
    f.margin += p_.safety;
    f.front_margin_per_speed += p_.front_margin_per_speed;
    return f;
  }

  // Samples of an arc of `len` metres at sample_spacing (at least one): the
  // edge checks and the output path, and the size of the plan's table of
  // edge turn terms.
  int samples_on(S len) const noexcept { return std::max(1, static_cast<int>(std::ceil(len / p_.sample_spacing))); }

  // Is the edge from `from` along curvature k for `len` metres free? c and
  // s are cos and sin of from.theta; `terms`, when not null, holds the turn
  // terms of the edge's samples (arc_terms of k len i / n for i = 1..n),
  // which every edge of one expansion shares.
  bool edge_free(const Pose2<S>& from, S c, S s, S k, S len, S speed, const Obstacles& obs,
                 const detail::ArcTerms<S>* terms = nullptr) const noexcept {
    const Footprint<S> f = grown();
    const int n = samples_on(len);
    const Twist2<S> tw{S(1), S(0), k};
    for (int i = 1; i <= n; ++i) {
      const S dt = len * to_scalar<S>(i) / to_scalar<S>(n);
      const Pose2<S> q = integrate_twist(from, c, s, tw, dt,
                                         terms != nullptr ? terms[i - 1] : detail::arc_terms(k * dt));
      if (obs.collides(f, q, speed)) return false;
    }
    return true;
  }
  bool edge_free(const Pose2<S>& from, S k, S len, S speed, const Obstacles& obs) const noexcept {
    return edge_free(from, std::cos(from.theta), std::sin(from.theta), k, len, speed, obs);
  }

  // Projection settings of node scoring: the window only (reacquisition
  // disabled), so every node stays on the pass of the path its parent is on.
  static ProjectionParams<S> corridor_projection() noexcept {
    ProjectionParams<S> p;
    p.reacquire_distance = std::numeric_limits<S>::max();
    return p;
  }

  // Fill projection, heuristic and cost of node `c` (parent `pp`).
  template <class Path>
  void score(Node& c, const Node* pp, S len, S speed, const Path& global, const Obstacles& obs) const noexcept {
    ProjectionHint<S> h;
    h.s = pp ? pp->s : c.s;
    h.segment = pp ? pp->segment : c.segment;
    h.position = pp ? pp->pose.position() : c.pose.position();
    h.valid = true;
    h.path = detail::path_id(global);
    // Windowed projection seeded from the parent, never the global search
    // (issue 22.2): a node 1-2.5 m off the path must not cost a search over
    // the whole global path, so the cost of a plan does not grow with it.
    // The score reads the point, s, distance and curvature only: no Frenet errors.
    const Projection<S> pr = detail::project_point(global, c.pose.position(), h, corridor_projection(), 0);
    c.s = pr.s;
    c.segment = pr.segment;
    c.d2p = pr.distance;
    c.h = std::max(global.length() - pr.s, S(0));
    const auto& w = p_.weights;
    S cost = len;
    cost += w.distance * c.d2p;
    if (pp) cost += w.distance_change * std::max(S(0), c.d2p - pp->d2p);
    cost += w.curvature * std::abs(p_.curvature_relative ? c.kappa - pr.kappa : c.kappa);
    if (pp) cost += w.curvature_change * std::abs(c.kappa - pp->kappa);
    // Eq. 5.1.
    if (w.obstacle > S(0) && !obs.empty()) {
      // The point only: its distance is not used here.
      const std::size_t i = obs.nearest(c.pose.position(), S(5), nullptr);
      if (i != Obstacles::npos) {
        const S ct = std::cos(c.pose.theta), st = std::sin(c.pose.theta);
        const Vec2<S> ob = to_body(c.pose, ct, st, obs.point(i));
        // A point clearly behind (x < 0 beyond the rounding of atan2 at
        // pi / 2) has |alpha| > pi / 2: no term, and no atan2 needed.
        const bool behind = ob.x < S(0) && -ob.x > S(1e-6) * std::abs(ob.y);
        const S alpha = behind ? pi<S>() : std::atan2(ob.y, ob.x);
        if (std::abs(alpha) <= pi<S>() / S(2)) {
          const Vec2<S> pb = to_body(c.pose, ct, st, pr.point);
          const S beta = detail::hypot_compare(pb.x, pb.y, S(1e-6)) > 0 ? std::atan2(pb.y, pb.x) : S(0);
          const S d_min = std::max(grown().signed_distance(c.pose, ct, st, obs.point(i), speed), S(0.05));
          const S e = std::min(w.k_obstacle / d_min, S(20));
          cost += w.obstacle * std::cos(alpha) * (S(1) - std::abs(std::cos(beta / S(2)))) * (std::exp(e) - S(1));
        }
      }
    }
    c.g = (pp ? pp->g : S(0)) + cost;
  }

  S priority(const Node& n) const noexcept {
    switch (p_.order) {
      case SearchOrder::a_star: return n.g + n.h;
      case SearchOrder::greedy: return n.h;
      case SearchOrder::breadth_first:
      case SearchOrder::beam: return S(n.depth);
    }
    return n.g + n.h;
  }

  template <class Path>
  Status run(const Pose2<S>& start, S speed, const Path& global, const Obstacles& obs, Workspace& ws,
             const ProjectionHint<S>* hint) const noexcept {
    if (!p_.valid()) return Status::invalid_params;
    if (!start.is_finite() || !is_finite(speed)) return Status::invalid_input;
    if (global.empty()) return Status::empty_path;
    if (!(global.length() > S(1e-9))) return Status::degenerate_path;
    if (ws.levels.size() < static_cast<std::size_t>(p_.depth) + 1 ||
        ws.nodes.capacity() < static_cast<std::size_t>(p_.max_nodes) * (p_.order == SearchOrder::beam ? 3 : 1) + 8) {
      ws.reserve(p_);  // first use only
    }
    ws.nodes.clear();
    ws.open.clear();
    for (auto& l : ws.levels) l.clear();
    const S len = step_length(speed);
    const S k_max = std::tan(p_.max_steer) / p_.wheelbase;
    // Circular discretisation radius: distance between the straight and the
    // arc successor of one parent.
    const Pose2<S> o{};
    const Pose2<S> a = integrate_twist(o, Twist2<S>{S(1), S(0), S(0)}, len);
    const Pose2<S> b = integrate_twist(o, Twist2<S>{S(1), S(0), k_max}, len);
    const S radius = distance(a.position(), b.position());
    const S dup_radius = radius * S(0.999);
    // The robot itself (its footprint and own margin, no planner safety).
    if (obs.collides(p_.footprint, start, S(0))) {
      ws.in_collision = true;
      return Status::blocked;
    }
    {
      const auto end = global.at(global.length());
      const Pose2<S> goal{end.x, end.y, end.theta};
      ws.goal_blocked = obs.collides(p_.footprint, goal, S(0));
    }

    Node root;
    root.pose = start;
    ProjectionHint<S> h0 = hint ? *hint : ProjectionHint<S>{};
    const Projection<S> pr0 = global.project(start.position(), h0);
    root.s = pr0.s;
    root.segment = pr0.segment;
    score(root, nullptr, S(0), speed, global, obs);
    root.g = S(0);
    ws.nodes.push_back(root);
    ws.levels[0].push_back(0);
    push_open(ws, 0);
    const S kappas[3] = {S(0), k_max, -k_max};
    // Every expansion turns by the same angles: the turn terms of the
    // children (k len) and of the edge samples (k len i / n) are computed
    // once per plan (for edges of at most kEdgeTable samples).
    constexpr int kEdgeTable = 16;
    const int n_edge = samples_on(len);
    const bool tabled = n_edge <= kEdgeTable;
    detail::ArcTerms<S> child_terms[3], edge_terms[3][kEdgeTable];
    for (int ki = 0; ki < 3; ++ki) {
      child_terms[ki] = detail::arc_terms(kappas[ki] * len);
      for (int i = 1; tabled && i <= n_edge; ++i) {
        edge_terms[ki][i - 1] = detail::arc_terms(kappas[ki] * (len * to_scalar<S>(i) / to_scalar<S>(n_edge)));
      }
    }
    int best_leaf = -1;
    S best_leaf_f = std::numeric_limits<S>::max();
    bool any_child = false;
    int truncated_at = -1;  // depth of the node being expanded when the node limit hit
    const bool beam = p_.order == SearchOrder::beam;
    const std::size_t width = static_cast<std::size_t>(std::max(3, (p_.max_nodes - 1) / p_.depth));
    const int node_cap = beam ? p_.max_nodes * 3 : p_.max_nodes;
    int pruned_level = 0;  // beam: levels up to this one are pruned
    while (!ws.open.empty()) {
      const int cur = pop_open(ws);
      Node& cn = ws.nodes[static_cast<std::size_t>(cur)];
      if (beam && cn.depth > pruned_level) {
        // The level of `cur` is complete: keep its best `width` nodes.
        prune_level(ws, cn.depth, width);
        pruned_level = cn.depth;
      }
      if (cn.pruned) continue;
      if (cn.depth >= p_.depth) {
        // A* and greedy stop at the first full-depth node they pop (the
        // goal test); breadth-first explores up to the limits.
        if (p_.order != SearchOrder::breadth_first && p_.stop_at_first_leaf) break;
        continue;
      }
      cn.expanded = true;
      ++ws.expanded;
      const Node parent = cn;  // copy: the vector may not grow (reserved), but keep it simple
      const S pc = std::cos(parent.pose.theta), ps = std::sin(parent.pose.theta);
      for (int ki = 0; ki < 3; ++ki) {
        const S k = kappas[ki];
        if (static_cast<int>(ws.nodes.size()) >= node_cap) break;
        Node c;
        c.pose = integrate_twist(parent.pose, pc, ps, Twist2<S>{S(1), S(0), k}, len, child_terms[ki]);
        c.kappa = k;
        c.parent = cur;
        c.depth = parent.depth + 1;
        // Circular discretisation: duplicates of same-level nodes are dropped.
        bool dup = false;
        for (int j : ws.levels[static_cast<std::size_t>(c.depth)]) {
          const Vec2<S> e = ws.nodes[static_cast<std::size_t>(j)].pose.position() - c.pose.position();
          if (detail::hypot_compare(e.x, e.y, dup_radius) < 0) {
            dup = true;
            break;
          }
        }
        if (dup) continue;
        if (!edge_free(parent.pose, pc, ps, k, len, speed, obs, tabled ? edge_terms[ki] : nullptr)) continue;
        score(c, &parent, len, speed, global, obs);
        if (c.d2p > p_.corridor) continue;
        const int idx = static_cast<int>(ws.nodes.size());
        ws.nodes.push_back(c);
        ws.levels[static_cast<std::size_t>(c.depth)].push_back(idx);
        any_child = true;
        push_open(ws, idx);
      }
      if (static_cast<int>(ws.nodes.size()) >= node_cap) {
        truncated_at = parent.depth;
        break;
      }
    }
    if (!any_child) return Status::blocked;  // nothing can move
    // Leaves: the deepest level reached; best by g + h.
    int deepest = 0;
    for (int d = p_.depth; d >= 0; --d) {
      if (!ws.levels[static_cast<std::size_t>(d)].empty()) {
        deepest = d;
        break;
      }
    }
    // Breadth-first: a level cut by the node limit holds only the children
    // of the first parents (one side of the tree); use the last complete one.
    if ((p_.order == SearchOrder::breadth_first || beam) && truncated_at >= 1 && deepest > truncated_at) {
      deepest = truncated_at;
    }
    if (beam && deepest > pruned_level) prune_level(ws, deepest, width);
    for (int j : ws.levels[static_cast<std::size_t>(deepest)]) {
      const Node& n = ws.nodes[static_cast<std::size_t>(j)];
      if (n.g + n.h < best_leaf_f) {
        best_leaf_f = n.g + n.h;
        best_leaf = j;
      }
    }
    ws.depth_reached = deepest;
    if (ws.goal_blocked && global.length() - root.s <= horizon(speed) + p_.safety + p_.footprint.bounding_radius()) {
      return emit_tree(start, best_leaf, ws) ? Status::not_found : Status::numerical_error;
    }
    // Restructuring: a constant-curvature arc from the root to each leaf.
    if (p_.restructure) {
      S best = std::numeric_limits<S>::max();
      S best_k = S(0), best_len = S(0);
      for (int j : ws.levels[static_cast<std::size_t>(deepest)]) {
        const Node& leaf = ws.nodes[static_cast<std::size_t>(j)];
        S k = S(0), arc_len = S(0);
        if (!arc_to(start, leaf.pose.position(), k, arc_len)) continue;
        if (std::abs(k) > k_max * S(1.0001)) continue;
        if (p_.full_length_arcs) arc_len = S(deepest) * len;
        if (!edge_free(start, k, arc_len, speed, obs)) continue;
        // Re-score along the arc with the same costs, node by node.
        const int steps = std::max(1, static_cast<int>(std::round(arc_len / len)));
        const S seg = arc_len / to_scalar<S>(steps);
        Node prev = ws.nodes[0];
        bool ok = true;
        for (int i = 1; i <= steps && ok; ++i) {
          Node c;
          c.pose = integrate_twist(start, Twist2<S>{S(1), S(0), k}, seg * to_scalar<S>(i));
          c.kappa = k;
          c.depth = i;
          score(c, &prev, seg, speed, global, obs);
          ok = c.d2p <= p_.corridor;
          prev = c;
        }
        if (!ok) continue;
        const S f = prev.g + prev.h;
        if (f < best) {
          best = f;
          best_k = k;
          best_len = arc_len;
        }
      }
      if (best < std::numeric_limits<S>::max()) {
        ws.restructured = true;
        return emit_arc(start, best_k, best_len, ws) ? Status::ok : Status::numerical_error;
      }
    }
    return emit_tree(start, best_leaf, ws) ? Status::fallback : Status::numerical_error;
  }

  // Beam: keep the `width` best nodes (g + h) of level d; mark the others.
  static void prune_level(Workspace& ws, int d, std::size_t width) noexcept {
    auto& lv = ws.levels[static_cast<std::size_t>(d)];
    if (lv.size() <= width) return;
    auto better = [&](int a, int b) {
      const Node& x = ws.nodes[static_cast<std::size_t>(a)];
      const Node& y = ws.nodes[static_cast<std::size_t>(b)];
      return x.g + x.h < y.g + y.h || (x.g + x.h == y.g + y.h && a < b);
    };
    std::nth_element(lv.begin(), lv.begin() + static_cast<std::ptrdiff_t>(width), lv.end(), better);
    for (std::size_t i = width; i < lv.size(); ++i) ws.nodes[static_cast<std::size_t>(lv[i])].pruned = true;
    lv.resize(width);
  }

  // The circle tangent to the start heading through p: curvature and arc
  // length (pure-pursuit geometry). False when p is behind the robot.
  static bool arc_to(const Pose2<S>& start, const Vec2<S>& p, S& k, S& len) noexcept {
    const Vec2<S> b = to_body(start, p);
    const S d2 = b.squared_norm();
    if (!(b.x > S(0)) || !(d2 > S(1e-9))) return false;
    k = S(2) * b.y / d2;
    const S chord = std::sqrt(d2);
    const S half = std::abs(k) * chord / S(2);
    len = std::abs(k) > S(1e-9) ? S(2) * std::asin(std::min(S(1), half)) / std::abs(k) : chord;
    return is_finite(len) && len > S(0);
  }

  void push_sample(Workspace& ws, const Pose2<S>& world, const Pose2<S>& start, S k) const noexcept {
    Pose2<S> q = world;
    if (p_.frame == PathFrame::robot) {
      const Vec2<S> b = to_body(start, world.position());
      q = {b.x, b.y, wrap_angle(world.theta - start.theta)};
    }
    if (ws.samples.size() < ws.samples.capacity()) ws.samples.push_back({q.x, q.y, q.theta, k, S(0)});
  }

  bool emit_arc(const Pose2<S>& start, S k, S len, Workspace& ws) const noexcept {
    ws.samples.clear();
    const int n = samples_on(len);
    for (int i = 0; i <= n; ++i) {
      push_sample(ws, integrate_twist(start, Twist2<S>{S(1), S(0), k}, len * to_scalar<S>(i) / to_scalar<S>(n)), start, k);
    }
    return ws.path.rebuild(ws.samples.data(), ws.samples.size()) == Status::ok;
  }

  bool emit_tree(const Pose2<S>& start, int leaf, Workspace& ws) const noexcept {
    ws.chain.clear();
    for (int j = leaf; j >= 0; j = ws.nodes[static_cast<std::size_t>(j)].parent) {
      if (ws.chain.size() < ws.chain.capacity()) ws.chain.push_back(j);
    }
    std::reverse(ws.chain.begin(), ws.chain.end());
    ws.samples.clear();
    push_sample(ws, start, start, ws.chain.size() > 1 ? ws.nodes[static_cast<std::size_t>(ws.chain[1])].kappa : S(0));
    for (std::size_t i = 1; i < ws.chain.size(); ++i) {
      const Node& a = ws.nodes[static_cast<std::size_t>(ws.chain[i - 1])];
      const Node& b = ws.nodes[static_cast<std::size_t>(ws.chain[i])];
      const S len = distance(a.pose.position(), b.pose.position());
      // The edge is an arc of curvature b.kappa; its length follows from the chord.
      const S half = std::abs(b.kappa) * len / S(2);
      const S arc = std::abs(b.kappa) > S(1e-9) ? S(2) * std::asin(std::min(S(1), half)) / std::abs(b.kappa) : len;
      const int n = samples_on(arc);
      for (int k = 1; k <= n; ++k) {
        push_sample(ws, integrate_twist(a.pose, Twist2<S>{S(1), S(0), b.kappa}, arc * to_scalar<S>(k) / to_scalar<S>(n)),
                    start, b.kappa);
      }
    }
    return ws.path.rebuild(ws.samples.data(), ws.samples.size()) == Status::ok;
  }

  // Open list: a binary min-heap on priority (A*, greedy) or a FIFO (BFS,
  // priority = depth, ties in insertion order) kept as a heap of
  // (priority, index) via the index order.
  void push_open(Workspace& ws, int idx) const noexcept {
    ws.open.push_back(idx);
    auto cmp = [&](int x, int y) {
      const S px = priority(ws.nodes[static_cast<std::size_t>(x)]), py = priority(ws.nodes[static_cast<std::size_t>(y)]);
      return px > py || (px == py && x > y);
    };
    std::push_heap(ws.open.begin(), ws.open.end(), cmp);
  }
  int pop_open(Workspace& ws) const noexcept {
    auto cmp = [&](int x, int y) {
      const S px = priority(ws.nodes[static_cast<std::size_t>(x)]), py = priority(ws.nodes[static_cast<std::size_t>(y)]);
      return px > py || (px == py && x > y);
    };
    std::pop_heap(ws.open.begin(), ws.open.end(), cmp);
    const int idx = ws.open.back();
    ws.open.pop_back();
    return idx;
  }

  Params p_;
};

}  // namespace pathctl
