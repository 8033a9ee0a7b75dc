// SPDX-License-Identifier: MIT
// pathctl::sim - the adversarial courses (issue 13, section 4): paths and
// starts that the thesis's scenarios do not contain and on which outside
// users found defects: crossings, overlaid laps, near-closed loops, a path
// that runs back beside itself, extreme vertex densities, raw noisy or
// zig-zag waypoints, bad starts, cusps and a turn tighter than a car can
// drive. docs/simulation.md ("Adversarial scenarios") gives each one's
// rationale; examples/adversarial.cpp runs every controller through them.
// Simulation code (allocates).
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "pathctl/path/shapes.hpp"
#include "pathctl/path/subpaths.hpp"
#include "pathctl/sim/scenarios.hpp"

namespace pathctl {
namespace sim {
namespace scenarios {
namespace detail {

// The pose on `path` at arc length s [m], shifted `lateral` [m] to the left
// and turned by `turn` [rad].
template <class S>
Pose2<S> pose_on(const Polyline<S>& path, S s, S lateral = S(0), S turn = S(0)) {
  const PathPoint<S> q = path.at(s);
  return {q.x - lateral * std::sin(q.theta), q.y + lateral * std::cos(q.theta), wrap_angle(q.theta + turn)};
}

// A keyhole ("light bulb") turn: `straight` [m] east, a right arc of angle
// b, a left arc of pi + 2 b and a right arc of b (all of radius `radius`),
// and `straight` back west; b is chosen so that the return leg runs `gap`
// [m] beside the outgoing one.
template <class S>
Result<Polyline<S>> keyhole(S straight, S radius, S gap, S spacing) {
  auto build = [&](S b) {
    shapes::Builder<S> bl(spacing);
    bl.straight(straight).arc(radius, -b).arc(radius, pi<S>() + S(2) * b).arc(radius, -b).straight(straight);
    return bl;
  };
  S lo = S(0), hi = pi<S>() / S(2);
  for (int i = 0; i < 60; ++i) {  // the return leg's offset falls from 2 radius as b grows
    const S mid = S(0.5) * (lo + hi);
    if (build(mid).pose().y > gap) lo = mid;
    else hi = mid;
  }
  return Polyline<S>::create_from_samples(build(S(0.5) * (lo + hi)).samples());
}

// The vertices of `path` repeated `times` times (overlaid laps of the same
// waypoints).
template <class S>
Result<Polyline<S>> repeated(const Polyline<S>& path, int times) {
  std::vector<Vec2<S>> wp;
  for (int k = 0; k < times; ++k) {
    for (Index i = (k == 0 ? 0 : 1); i < path.size(); ++i) {
      const PathPoint<S> q = path.vertex(i);
      wp.push_back({q.x, q.y});
    }
  }
  return Polyline<S>::create(wp);
}

// `path` sampled every `spacing` [m] with Gaussian noise of `sigma` [m] on
// each coordinate (seeded): unsmoothed GNSS-like waypoints.
template <class S>
Result<Polyline<S>> noisy(const Polyline<S>& path, S spacing, S sigma, unsigned seed) {
  std::mt19937 g(seed);
  std::normal_distribution<double> n(0.0, double(sigma));
  std::vector<Vec2<S>> wp;
  for (S s = S(0); s <= path.length(); s += spacing) {
    const PathPoint<S> q = path.at(s);
    wp.push_back({q.x + S(n(g)), q.y + S(n(g))});
  }
  return Polyline<S>::create(wp);
}

}  // namespace detail

/// Every adversarial scenario for `robot` (plant and controller model) with
/// `footprint`: reference actuation (lag 0.1 s, one-period delay, 50 Hz),
/// no noise; the time limit is 60 s plus 2.5 s per metre of route. Names
/// (the `name` of each Scenario, in this order):
///  - figure8_60m_5laps, figure8_22m_5laps: Bernoulli lemniscates, five
///    laps; the start is the crossing.
///  - oval_overlaid_5x: the waypoints of one oval lap (8 m straights,
///    radius 3 m) repeated five times in one path.
///  - near_closed_loop: a 76 m circle whose start and end are 2.2 m apart,
///    sampled every 2 cm.
///  - pushed_near_closed_loop: the same loop with a localisation jump: the
///    measured pose 3 m behind the true one (beside the path's end) for
///    1.5 s from t = 2 s.
///  - runs_back_beside: 20 m out, a keyhole turn (radius 2 m), 20 m back
///    0.5 m beside the outgoing leg.
///  - sine_110m_1e3, sine_110m_1e5, sine_110m_1e6: the same gentle sine
///    (about 110 m) with about 1e3, 1e5 and 1e6 vertices.
///  - noisy_waypoints_1km: a 1 km rounded rectangle as raw waypoints every
///    1 m with 3 cm Gaussian noise (not smoothed).
///  - zigzag_90deg: raw waypoints with five 90-degree corners.
///  - start_off_path_5m, start_backwards, start_beyond_end,
///    start_near_end_of_loop: bad starts (5 m left of an oval, facing
///    against it, 3 m past the end of a line and 1.5 m aside, 1 m before
///    the end of a closed oval).
///  - cusps: forward, reverse, forward (split_at_cusps of raw waypoints).
///  - u_turn_0.4m: a U-turn of radius 0.4 m, tighter than the car-like
///    robots can turn (their minimum radius is wheelbase / tan(max_steer)).
template <class Model>
std::vector<Scenario<Model>> adversarial(const Model& robot, const Footprint<typename Model::Scalar>& footprint) {
  using S = typename Model::Scalar;
  std::vector<Scenario<Model>> out;
  auto add = [&](const char* name, const char* description, std::vector<Polyline<S>> route, Pose2<S> start) {
    if (route.empty() || route.front().empty()) return;  // cannot happen with these shapes; never a broken scenario
    Scenario<Model> sc = detail::any_robot("", robot, footprint, S(0.1), 1);
    sc.name = name;
    sc.description = description;
    sc.route = std::move(route);
    sc.start = start;
    sc.max_time = S(60) + S(2.5) * sc.length();
    out.push_back(std::move(sc));
  };
  auto one = [](Result<Polyline<S>> r) { return detail::one(std::move(r)); };
  auto start_of = [](const std::vector<Polyline<S>>& r) {
    return r.empty() || r.front().empty() ? Pose2<S>{} : detail::pose_on(r.front(), S(0));
  };
  shapes::ShapeOptions<S> fine;
  fine.spacing = S(0.02);

  {
    auto r = one(shapes::lemniscate<S>(S(60), 5));
    const Pose2<S> q = start_of(r);
    add("figure8_60m_5laps", "lemniscate, 60 m laps, 5 laps; the start is the crossing", std::move(r), q);
  }
  {
    auto r = one(shapes::lemniscate<S>(S(22.15), 5));
    const Pose2<S> q = start_of(r);
    add("figure8_22m_5laps", "lemniscate, 22.15 m laps, 5 laps; the start is the crossing", std::move(r), q);
  }
  const Polyline<S> oval = shapes::oval<S>(S(8), S(3)).value();
  {
    auto r = one(detail::repeated(oval, 5));
    add("oval_overlaid_5x", "one oval lap's waypoints repeated 5 times", std::move(r), detail::pose_on(oval, S(0)));
  }
  {
    const S gap = S(2.2), len = S(76);
    const S radius = (len + gap) / (S(2) * pi<S>());
    auto r = one(shapes::arc<S>(radius, len / radius, fine));
    const Pose2<S> q = start_of(r);
    add("near_closed_loop", "76 m circle, start and end 2.2 m apart, 2 cm spacing", std::move(r), q);
  }
  {
    // Issue 39.1: a localisation jump of 3 m backwards for 1.5 s, 2 s into
    // the near-closed loop, puts the measured pose beside the path's end
    // (2.2 m behind its start), nearer to it than to the window: the
    // progress must keep its place (ProjectionParams::keep_place), not
    // jump 70 m ahead.
    const S gap = S(2.2), len = S(76);
    const S radius = (len + gap) / (S(2) * pi<S>());
    auto r = one(shapes::arc<S>(radius, len / radius, fine));
    const Pose2<S> q = start_of(r);
    add("pushed_near_closed_loop", "the near-closed loop, measured pose 3 m back for 1.5 s at t = 2 s", std::move(r), q);
    if (!out.empty() && out.back().name == std::string("pushed_near_closed_loop")) {
      const Pose2<S> back{-S(3) * std::cos(q.theta), -S(3) * std::sin(q.theta), S(0)};
      out.back().plant.jumps.push_back(PoseJump<S>{S(2), S(1.5), back});
    }
  }
  {
    auto r = one(detail::keyhole(S(20), S(2), S(0.5), S(0.05)));
    const Pose2<S> q = start_of(r);
    add("runs_back_beside", "20 m out, keyhole turn, 20 m back 0.5 m beside", std::move(r), q);
  }
  for (const auto& [name, n] : {std::pair<const char*, double>{"sine_110m_1e3", 1e3},
                                std::pair<const char*, double>{"sine_110m_1e5", 1e5},
                                std::pair<const char*, double>{"sine_110m_1e6", 1e6}}) {
    shapes::ShapeOptions<S> o;
    o.spacing = S(110.0 / n);
    auto r = one(shapes::sine<S>(S(1), S(22), S(105), o));
    const Pose2<S> q = start_of(r);
    add(name, "the same gentle sine (about 110 m) at this many vertices", std::move(r), q);
  }
  {
    const Polyline<S> block = shapes::rounded_rectangle<S>(S(300), S(200), S(20)).value();
    auto r = one(detail::noisy(block, S(1), S(0.03), 13u));
    const Pose2<S> q = start_of(r);
    add("noisy_waypoints_1km", "1 km route, raw waypoints every 1 m, 3 cm noise", std::move(r), q);
  }
  {
    const std::vector<Vec2<S>> wp{{0, 0}, {8, 0}, {8, 8}, {16, 8}, {16, 0}, {24, 0}, {24, 8}};
    auto r = one(Polyline<S>::create(wp));
    add("zigzag_90deg", "raw waypoints, 90-degree corners", std::move(r), Pose2<S>{S(0), S(0), S(0)});
  }
  add("start_off_path_5m", "oval, start 5 m left of it", one(shapes::oval<S>(S(8), S(3))),
      detail::pose_on(oval, S(2), S(5)));
  add("start_backwards", "oval, start facing against it", one(shapes::oval<S>(S(8), S(3))),
      detail::pose_on(oval, S(1), S(0), pi<S>()));
  {
    auto r = one(shapes::line<S>(S(20)));
    add("start_beyond_end", "20 m line, start 3 m past its end and 1.5 m aside", std::move(r),
        Pose2<S>{S(23), S(1.5), S(0)});
  }
  add("start_near_end_of_loop", "closed oval, start 1 m before its end", one(shapes::oval<S>(S(8), S(3))),
      detail::pose_on(oval, oval.length() - S(1)));
  {
    const std::vector<Vec2<S>> wp{{0, 0}, {4, 0}, {8, 0}, {6, 0.5}, {4, 1.0}, {2, 1.5}, {5, 1.8}, {8, 2.1}, {12, 2.4}};
    auto r = split_at_cusps<S>(wp).value();
    add("cusps", "forward, reverse, forward (raw waypoints)", std::move(r), Pose2<S>{S(0), S(0), S(0)});
  }
  {
    auto r = one(shapes::u_curve<S>(S(6), S(0.4)));
    const Pose2<S> q = start_of(r);
    add("u_turn_0.4m", "U-turn of radius 0.4 m (tighter than a car turns)", std::move(r), q);
  }
  return out;
}

}  // namespace scenarios
}  // namespace sim
}  // namespace pathctl
