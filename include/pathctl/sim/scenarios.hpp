// SPDX-License-Identifier: MIT
// pathctl::sim - the thesis's experiments as named, parameterised scenarios.
//
// Each scenario fixes a route, a world, the true robot (plant) and the model
// the controller is given. Robot dimensions, limits and lags are documented
// next to each robot with their source or the reason for the choice.
#pragma once

#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "pathctl/model/presets.hpp"
#include "pathctl/model/bicycle.hpp"
#include "pathctl/model/omni.hpp"
#include "pathctl/model/skid_steer.hpp"
#include "pathctl/path/shapes.hpp"
#include "pathctl/world/footprint.hpp"
#include "pathctl/sim/plant.hpp"
#include "pathctl/sim/runner.hpp"
#include "pathctl/sim/world.hpp"

namespace pathctl {
namespace sim {

/// A complete experiment setting for robots of type Model.
template <class Model>
struct Scenario {
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  std::string name;                 ///< short identifier
  std::string description;          ///< what it reproduces
  std::vector<Polyline<S>> route;   ///< sub-paths in driving order
  S lap_length{0};                  ///< one lap [m] (0 if not a lap path)
  std::vector<Obstacle<S>> obstacles;  ///< obstacles of the world
  PlantParams<Model> plant{};       ///< the true robot
  Model nominal{};                  ///< the model the controller is told
  Pose2<S> start{};                 ///< initial true pose
  Footprint<S> footprint{};         ///< for clearance and collisions
  S rate_hz{S(50)};                 ///< control rate [Hz]
  S max_time{S(600)};               ///< time limit [s]
  S max_omega{S(1.5)};              ///< angular-rate limit given to controllers [rad/s]
  Vec2<S> look_at{};                ///< look-at point for omni heading control (U-curve)
  /// HBZ heading gain zeta for this robot. The thesis kept gamma 8, zeta 40,
  /// sigma 1 on the Summit XL and "varied" them on the RMP 440; with the
  /// reference lag, zeta 40 oscillates on the RMP 440 above ~5 m/s, zeta 20
  /// does not (docs/skid-steer.md).
  S hbz_zeta{S(40)};

  /// Total route length [m].
  S length() const {
    S l = S(0);
    for (const auto& p : route) l += p.length();
    return l;
  }
  /// The plant at the start pose.
  Result<Plant<Model>> make_plant() const {
    return Plant<Model>::create(plant, plant.truth.make_state(start), S(1) / rate_hz);
  }
  /// Runner configuration for this scenario.
  RunConfig<S> run_config() const {
    RunConfig<S> c;
    c.max_time = max_time;
    c.lap_length = lap_length;
    c.obstacles = obstacles;
    c.footprint = footprint;
    return c;
  }
};

namespace robots {

// The named robots live in pathctl/model/presets.hpp (firmware-safe); the
// simulator's scenarios use them under these names.
using presets::arnie;
using presets::gloin;
using presets::rmp440;
using presets::summit_xl;

/// The Summit XL's footprint: 0.72 m x 0.61 m (manufacturer's outer dimensions).
template <class S>
Footprint<S> summit_xl_footprint() {
  Footprint<S> f;
  f.length = S(0.72);
  f.width = S(0.61);
  return f;
}
/// The RMP 440's footprint: 1.12 m x 0.76 m (manufacturer's outer dimensions).
template <class S>
Footprint<S> rmp440_footprint() {
  Footprint<S> f;
  f.length = S(1.12);
  f.width = S(0.76);
  return f;
}
/// Gloin's footprint: 0.5 m x 0.32 m, centred 0.18 m ahead of the rear axle
/// when the rear axle is the reference point.
template <class S>
Footprint<S> gloin_footprint(bool rear_axle_reference) {
  Footprint<S> f;
  f.length = S(0.5);
  f.width = S(0.32);
  f.center_offset = rear_axle_reference ? S(0.18) : S(0);
  return f;
}
/// Arnie's footprint: 0.5 m x 0.5 m.
template <class S>
Footprint<S> arnie_footprint() {
  Footprint<S> f;
  f.length = S(0.5);
  f.width = S(0.5);
  return f;
}

}  // namespace robots

namespace scenarios {

/// The reference conditions other issues quote targets in.
struct Reference {
  static constexpr double rate_hz = 50.0;        ///< control rate [Hz]
  static constexpr int delay_periods = 1;        ///< command delay
  static constexpr double tread_lag = 0.15;      ///< tread lag tau [s]
  static constexpr double summit_tread_limit = 3.0;  ///< V_m Summit XL [m/s]
  static constexpr double rmp_tread_limit = 8.0;     ///< V_m RMP 440 [m/s]
  static constexpr double max_omega = 1.5;       ///< controller angular-rate limit [rad/s]
  static constexpr double lemniscate_lap = 22.15;  ///< lemniscate of Bernoulli lap [m]
  static constexpr int lemniscate_laps = 5;  ///< laps of the lemniscate scenario
};

namespace detail {
template <class S>
std::vector<Polyline<S>> one(Result<Polyline<S>> r) {
  std::vector<Polyline<S>> v;
  if (r) v.push_back(std::move(r).value());
  return v;
}
template <class Model>
PlantParams<Model> skid_plant(const Model& truth, typename Model::Scalar lag) {
  PlantParams<Model> p;
  p.truth = truth;
  p.with_lag(lag);
  p.delay_periods = Reference::delay_periods;
  p.substeps = 10;
  return p;
}
/// A scenario named `prefix` + the model's name, with `robot` as plant and
/// controller model, lag `tau` [s] on every actuator channel and a delay of
/// `delay` control periods.
template <class Model>
Scenario<Model> any_robot(const char* prefix, const Model& robot, const Footprint<typename Model::Scalar>& footprint,
                          typename Model::Scalar tau, int delay) {
  Scenario<Model> sc;
  sc.name = std::string(prefix) + Model::name;
  sc.plant.truth = robot;
  sc.plant.tau.fill(tau);
  sc.plant.delay_periods = delay;
  sc.nominal = robot;
  sc.footprint = footprint;
  return sc;
}
}  // namespace detail

/// The reference configuration: Summit XL on grass (plant and controller),
/// 50 Hz, one-period delay, tread lag 0.15 s, tread limit 3 m/s, angular-rate
/// limit 1.5 rad/s, no noise, five laps of the 22.15 m lemniscate. Plant
/// and controller terrains can be changed for mismatch experiments.
template <class S>
Scenario<SkidSteer<S>> reference(const IcrParams<S>& plant_terrain = IcrParams<S>::grass(),
                                 const IcrParams<S>& controller_terrain = IcrParams<S>::grass()) {
  Scenario<SkidSteer<S>> sc;
  sc.name = "reference";
  sc.description = "Summit XL, lemniscate 5 x 22.15 m, 50 Hz, delay 1, lag 0.15 s, V_m 3 m/s";
  sc.lap_length = S(Reference::lemniscate_lap);
  sc.route = detail::one(shapes::lemniscate<S>(sc.lap_length, Reference::lemniscate_laps));
  sc.plant = detail::skid_plant(robots::summit_xl(plant_terrain), S(Reference::tread_lag));
  sc.nominal = robots::summit_xl(controller_terrain);
  sc.footprint = robots::summit_xl_footprint<S>();
  sc.start = {S(0), S(0), -pi<S>() / S(4)};
  sc.max_omega = S(Reference::max_omega);
  return sc;
}

/// Summit XL on the 159.83 m grass field (Figure 4.8): a rounded rectangle
/// 50 m x 31.2 m with 1.5 m corners ("long segments and abrupt curves"; the
/// side lengths are chosen to give the thesis's length), one lap.
template <class S>
Scenario<SkidSteer<S>> summit_field(const IcrParams<S>& plant_terrain = IcrParams<S>::grass(),
                                    const IcrParams<S>& controller_terrain = IcrParams<S>::grass()) {
  Scenario<SkidSteer<S>> sc = reference(plant_terrain, controller_terrain);
  sc.name = "summit_field";
  sc.description = "Summit XL, 159.83 m rounded rectangle (50 x 31.2 m, r 1.5 m)";
  sc.lap_length = S(0);
  sc.route = detail::one(shapes::rounded_rectangle<S>(S(50), S(31.2), S(1.5), 1));
  sc.start = {S(0), S(0), S(0)};
  return sc;
}

/// Summit XL on the 110.77 m five-lap lemniscate (vinyl and macadam,
/// Figures 4.11-4.14), with small localization noise (1 cm, 0.3 deg; chosen)
/// and, optionally, the 88 cm localization jump seen on macadam (Figure
/// 4.13e), lasting 1 s.
template <class S>
Scenario<SkidSteer<S>> summit_lemniscate(const IcrParams<S>& plant_terrain, const IcrParams<S>& controller_terrain,
                                         bool localization_jump = false) {
  Scenario<SkidSteer<S>> sc = reference(plant_terrain, controller_terrain);
  sc.name = "summit_lemniscate";
  sc.description = "Summit XL, lemniscate 5 x 22.154 m (110.77 m)";
  sc.lap_length = S(110.77) / S(5);
  sc.route = detail::one(shapes::lemniscate<S>(sc.lap_length, 5));
  sc.plant.pose_sigma_xy = S(0.01);
  sc.plant.pose_sigma_theta = deg_to_rad(S(0.3));
  if (localization_jump) {
    sc.plant.jumps.push_back({S(20), S(1), Pose2<S>{S(0.62), S(0.62), S(0)}});  // 0.88 m
  }
  return sc;
}

/// Segway RMP 440 on grass/dirt (Figures 4.17-4.22): 98.65 m, three laps of
/// an oval (straights 7.02 m, radius 3 m; chosen to give the length) or a
/// lemniscate (3 x 32.88 m). Reference conditions: tread lag 0.15 s,
/// one-period delay, V_m 8 m/s.
template <class S>
Scenario<SkidSteer<S>> rmp440(bool lemniscate) {
  Scenario<SkidSteer<S>> sc;
  sc.name = lemniscate ? "rmp440_lemniscate" : "rmp440_oval";
  sc.description = lemniscate ? "Segway RMP 440, lemniscate 3 x 32.88 m (98.65 m)"
                              : "Segway RMP 440, oval 3 x 32.88 m (98.65 m)";
  sc.lap_length = S(98.65) / S(3);
  const S radius = S(3);
  const S straight = (sc.lap_length - S(2) * pi<S>() * radius) / S(2);
  sc.route = lemniscate ? detail::one(shapes::lemniscate<S>(sc.lap_length, 3))
                        : detail::one(shapes::oval<S>(straight, radius, 3));
  sc.plant = detail::skid_plant(robots::rmp440<S>(), S(Reference::tread_lag));
  sc.nominal = robots::rmp440<S>();
  sc.footprint = robots::rmp440_footprint<S>();
  sc.start = lemniscate ? Pose2<S>{S(0), S(0), -pi<S>() / S(4)} : Pose2<S>{S(0), S(0), S(0)};
  sc.max_omega = S(Reference::max_omega);
  sc.hbz_zeta = S(20);
  return sc;
}

/// Segway RMP 440 on the 400.14 m lemniscate on uneven ground (Figures
/// 4.24-4.26): three laps of 133.38 m (the lap count is not given; three as
/// in the other RMP 440 runs), for speeds up to 6 m/s.
template <class S>
Scenario<SkidSteer<S>> rmp440_large() {
  Scenario<SkidSteer<S>> sc = rmp440<S>(true);
  sc.name = "rmp440_large_lemniscate";
  sc.description = "Segway RMP 440, lemniscate 3 x 133.38 m (400.14 m)";
  sc.lap_length = S(400.14) / S(3);
  sc.route = detail::one(shapes::lemniscate<S>(sc.lap_length, 3));
  return sc;
}

/// The chapter 3 U-curve with an obstacle planted next to the curve
/// (Figures 3.2, 3.6, 3.7). The thesis gives no dimensions: straights of
/// 4 m, a half circle of radius 1.2 m, a 0.3 m box 0.6 m outside the curve
/// 45 deg past the apex, its inner face 0.45 m from the path (hit when the
/// robot swings out by more than 0.45 m minus its half extent: about 0.2 m
/// for Arnie facing the box, 0.29 m for Gloin).
/// Actuators, chosen to be "slow, with a certain delay" as the thesis says of
/// Gloin: speed lag 0.3 s, steering lag 0.3 s, steering rate 0.8 rad/s,
/// two-period delay; Arnie's wheels lag 0.15 s with a one-period delay.
template <class Model>
Scenario<Model> u_curve(const Model& robot, const Footprint<typename Model::Scalar>& footprint) {
  using S = typename Model::Scalar;
  Scenario<Model> sc = detail::any_robot("u_curve_", robot, footprint, S(0.15), 1);
  sc.description = "U-curve (4 m straights, r 1.2 m) with an obstacle outside the apex";
  const S straight = S(4), radius = S(1.2);
  sc.route = detail::one(shapes::u_curve<S>(straight, radius));
  // On the exit side of the half circle (45 deg past the apex), where a
  // robot that runs wide with lagging actuators swings out.
  const S a = pi<S>() / S(4);
  const Vec2<S> centre{straight, radius}, normal{std::cos(a), std::sin(a)};
  sc.obstacles.push_back(Obstacle<S>::box(centre + normal * (radius + S(0.6)), S(0.3), S(0.3), a));
  sc.look_at = sc.obstacles.back().center;
  if constexpr (std::is_same<typename Model::Command, SteerCommand<S>>::value) {
    typename Model::Limits l = robot.limits();
    l.max_steer_rate = std::min(l.max_steer_rate, S(0.8));
    sc.plant.truth = Model(robot.params(), l);
    sc.plant.tau.fill(S(0.3));
    sc.plant.delay_periods = 2;
  }
  sc.start = {S(0), S(0), S(0)};
  sc.max_time = S(120);
  return sc;
}

/// Any robot on the reference lemniscate (22.15 m per lap, `laps` laps)
/// with a 0.1 s lag on every actuator channel and a one-period delay: the
/// common ground for comparing laws across kinematic types.
template <class Model>
Scenario<Model> lemniscate(const Model& robot, const Footprint<typename Model::Scalar>& footprint, int laps = 2) {
  using S = typename Model::Scalar;
  Scenario<Model> sc = detail::any_robot("lemniscate_", robot, footprint, S(0.1), 1);
  sc.description = "lemniscate 22.15 m per lap, lag 0.1 s, delay 1";
  sc.lap_length = S(Reference::lemniscate_lap);
  sc.route = detail::one(shapes::lemniscate<S>(sc.lap_length, laps));
  sc.start = {S(0), S(0), -pi<S>() / S(4)};
  return sc;
}

/// Any robot on a sine path y = 1.5 sin(2 pi x / 12) over 36 m (three
/// periods, minimum radius of curvature 2.4 m), lag 0.1 s on speed and
/// steering, one-period delay.
template <class Model>
Scenario<Model> sine(const Model& robot, const Footprint<typename Model::Scalar>& footprint) {
  using S = typename Model::Scalar;
  Scenario<Model> sc = detail::any_robot("sine_", robot, footprint, S(0.1), 1);
  sc.description = "sine 1.5 m x 12 m, three periods";
  sc.route = detail::one(shapes::sine<S>(S(1.5), S(12), S(36)));
  sc.start = {S(0), S(0), sc.route.empty() ? S(0) : sc.route.front().front().theta};
  return sc;
}

/// The chapter 5 obstacle experiment (Figure 5.10): a 99.15 m three-lap oval
/// (straights 5.53 m, radius 3.5 m; chosen to give the length) with three
/// 0.5 m cardboard boxes on the path, Summit XL on grass, desired 2.5 m/s.
template <class S>
Scenario<SkidSteer<S>> chapter5_oval() {
  Scenario<SkidSteer<S>> sc = reference<S>();
  sc.name = "chapter5_oval";
  sc.description = "Summit XL, oval 3 x 33.05 m (99.15 m) with three boxes on the path";
  sc.lap_length = S(99.15) / S(3);
  const S radius = S(3.5);
  const S straight = (sc.lap_length - S(2) * pi<S>() * radius) / S(2);
  sc.route = detail::one(shapes::oval<S>(straight, radius, 3));
  const auto& p = sc.route.front();
  // In the first half-circle, in the middle of the far straight, and on the
  // near straight a quarter lap before the start.
  for (S s : {S(0.5) * straight + S(0.5) * pi<S>() * radius,
              straight + pi<S>() * radius,
              sc.lap_length - S(0.25) * straight}) {
    const PathPoint<S> q = p.at(s);
    sc.obstacles.push_back(Obstacle<S>::box(q.position(), S(0.5), S(0.5), q.theta));
  }
  sc.start = {S(0), S(0), S(0)};
  return sc;
}

}  // namespace scenarios
}  // namespace sim
}  // namespace pathctl
