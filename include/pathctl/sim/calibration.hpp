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

/// A drive for testing a fitted model on data it was not fitted to: seven
/// pieces of 6-8 s at 40-120 % of `v_max` [m/s] on curvatures (0.1 to 1.2
/// 1/m, both ways, and a straight) that the calibration manoeuvre does not
/// use; 52 s in all.
template <class S>
std::vector<ManoeuvreStep<S>> held_out_manoeuvre(S v_max) {
  const S k = v_max / S(1.5);
  return {{S(8), S(0.8) * k, S(0.3)},  {S(8), S(0.53) * k, S(-0.7)}, {S(6), S(1.2) * k, S(0.1)},
          {S(8), S(0.67) * k, S(-0.25)}, {S(8), S(0.4) * k, S(1.2)},  {S(6), S(0.93) * k, S(0)},
          {S(8), S(0.73) * k, S(0.5)}};
}

/// How well `model` predicts a log it was not fitted to: the mean distance
/// [m] between the logged pose and the pose re-integrated from the logged
/// tread speeds over `window` [s], for windows started every window / 2.
/// 0 when the log is shorter than one window.
template <class S>
S reintegration_drift(const SkidSteer<S>& model, const std::vector<IcrLogSample<S>>& log, S window = S(10)) {
  double sum = 0;
  int n = 0;
  std::size_t i0 = 0;
  while (i0 < log.size()) {
    std::size_t i1 = i0;
    while (i1 + 1 < log.size() && log[i1].t - log[i0].t < window) ++i1;
    if (log[i1].t - log[i0].t < window) break;
    typename SkidSteer<S>::State x{log[i0].pose};
    for (std::size_t i = i0; i < i1; ++i) {
      x = model.integrate(x, TreadSpeeds<S>{log[i].v_left, log[i].v_right}, log[i + 1].t - log[i].t);
    }
    sum += std::hypot(double(x.pose.x - log[i1].pose.x), double(x.pose.y - log[i1].pose.y));
    ++n;
    std::size_t next = i0;
    while (next < log.size() && log[next].t - log[i0].t < window / S(2)) ++next;
    i0 = next;
  }
  return n > 0 ? static_cast<S>(sum / n) : S(0);
}

/// Drive `program` on `plant` with tread speeds from the nominal model
/// `commander` (what the robot believes) and record the log: measured tread
/// speeds and measured pose at every control period. `PlantT`: a
/// skid-steer sim::Plant or physics plant (sim/mujoco_plant.hpp).
template <class PlantT, class S = typename PlantT::S>
std::vector<IcrLogSample<S>> record_calibration_log(PlantT& plant, const SkidSteer<S>& commander,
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
