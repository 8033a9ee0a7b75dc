// SPDX-License-Identifier: MIT
// pathctl - calibration drives for the ICR fit (estimate/icr_fit.hpp) in the
// simulator: the manoeuvre of docs/calibration.md as a tread-speed program,
// and the log a real robot would record while driving it (measured tread
// speeds from the encoders, measured poses from the external reference).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "pathctl/estimate/icr_fit.hpp"
#include "pathctl/model/skid_steer.hpp"
#include "pathctl/sim/plant.hpp"

namespace pathctl {
namespace sim {

/// Hold body speed `v` [m/s] on curvature `kappa` [1/m] for `duration` [s].
template <class S>
struct ManoeuvreStep {
  S duration{0};  ///< duration [s]
  S v{0};  ///< speed [m/s]
  S kappa{0};  ///< curvature [1/m]
};

/// The calibration manoeuvre of docs/calibration.md, about `minutes` long:
/// circles of radius 1, 2 and 4 m both ways, figure eights (left and right
/// circles in turn) and straights, at 40 %, 70 % and 100 % of `v_max`
/// [m/s]; each piece is driven long enough for the lag to settle. Scale
/// `v_max` to the robot and the space (circles of 4 m need 9 m x 9 m).
template <class S>
std::vector<ManoeuvreStep<S>> calibration_manoeuvre(S v_max, S minutes = S(3)) {
  std::vector<ManoeuvreStep<S>> out;
  const S radii[3] = {S(1), S(2), S(4)};
  const S speeds[3] = {S(0.4), S(0.7), S(1.0)};
  for (S f : speeds) {
    const S v = f * v_max;
    for (S r : radii) {
      // A full circle each way.
      const S t = S(2) * pi<S>() * r / v;
      out.push_back({t, v, S(1) / r});
      out.push_back({t, v, -S(1) / r});
    }
    // Figure eight on 2 m circles, then a straight.
    const S t8 = S(2) * pi<S>() * S(2) / v;
    out.push_back({t8, v, S(0.5)});
    out.push_back({t8, v, S(-0.5)});
    out.push_back({S(3), v, S(0)});
  }
  // Stretch or shorten to the requested length.
  S total = S(0);
  for (const auto& s : out) total += s.duration;
  const S k = minutes * S(60) / total;
  for (auto& s : out) s.duration *= k;
  return out;
}

/// A straight-line-only drive (for showing what the fit cannot identify).
template <class S>
std::vector<ManoeuvreStep<S>> straight_manoeuvre(S v_max, S minutes = S(2)) {
  return {{minutes * S(30), S(0.5) * v_max, S(0)}, {minutes * S(30), v_max, S(0)}};
}

/// Drive `program` on `plant` with tread speeds from the nominal model
/// `commander` (what the robot believes) and record the log: measured tread
/// speeds and measured pose at every control period.
template <class S>
std::vector<IcrLogSample<S>> record_calibration_log(Plant<SkidSteer<S>>& plant, const SkidSteer<S>& commander,
                                                   const std::vector<ManoeuvreStep<S>>& program) {
  std::vector<IcrLogSample<S>> log;
  const S dt = plant.dt();
  for (const auto& step : program) {
    const long n = static_cast<long>(std::round(step.duration / dt));
    const TreadSpeeds<S> cmd = commander.from_curvature(step.v, step.kappa);
    for (long k = 0; k < n; ++k) {
      const auto& m = plant.measured();
      log.push_back({plant.time(), m.wheels.left, m.wheels.right, m.pose});
      plant.step(cmd);
    }
  }
  return log;
}

/// The log of docs/calibration.md's evidence: `truth` driven through the
/// calibration manoeuvre (or the straight-only one) for `minutes`, by a
/// robot that commands with an uncalibrated differential-drive model (track
/// 0.6 m), on a plant with tread lag 0.15 s, one period of delay, pose noise
/// 1 cm / 0.005 rad, encoder noise 2 cm/s and a 0.58 m localisation jump of
/// 1 s at t = 40 s; 50 Hz. The manoeuvre speed is min(1.5, 0.8 x the
/// robot's top speed) [m/s].
template <class S>
std::vector<IcrLogSample<S>> simulated_calibration_log(const SkidSteer<S>& truth, bool straight_only, S minutes,
                                                      std::uint64_t seed = 1) {
  PlantParams<SkidSteer<S>> pp;
  pp.truth = truth;
  pp.with_lag(S(0.15));
  pp.delay_periods = 1;
  pp.pose_sigma_xy = S(0.01);
  pp.pose_sigma_theta = S(0.005);
  pp.twist_sigma_v = S(0.02);
  pp.seed = seed;
  pp.jumps.push_back({S(40), S(1), Pose2<S>{S(0.5), S(0.3), S(0)}});
  auto plant = Plant<SkidSteer<S>>::create(pp, truth.make_state({}), S(0.02));
  if (!plant) return {};
  const SkidSteer<S> commander(IcrParams<S>::differential(S(0.6)), truth.limits());
  const S v = std::min<S>(S(1.5), S(0.8) * truth.max_speed());
  return record_calibration_log(plant.value(), commander,
                                straight_only ? straight_manoeuvre<S>(v, minutes) : calibration_manoeuvre<S>(v, minutes));
}

}  // namespace sim
}  // namespace pathctl
