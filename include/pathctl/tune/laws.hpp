// SPDX-License-Identifier: MIT
// pathctl - the tunable gains of the library's path-following laws, for
// tune::tune (pathctl/tune/tune.hpp) and for tools that build a law from a
// gain vector (no NLopt needed here).
//
// Each function returns a tune::Law: the gains the tuner may move, with
// bounds wide enough to hold every value the thesis, the original code and
// docs/ use (one to three decades either side of the default; widened where
// a first tuning run ended on a bound), log-scaled where
// a gain spans decades, and the published default as the starting point. The
// factory sets what is not tuned the way the comparison registry does
// (examples/controllers.hpp): the commanded speed, the scenario's yaw-rate
// limit, the law's other defaults. Speed-shaping and goal settings are not
// gains and are never tuned, so every law gets the same speed profile rules.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "pathctl/control/ackermann_pid.hpp"
#include "pathctl/control/hbz.hpp"
#include "pathctl/control/input_scaling.hpp"
#include "pathctl/control/orth_exp.hpp"
#include "pathctl/control/pbr.hpp"
#include "pathctl/control/pure_pursuit.hpp"
#include "pathctl/control/slpinl.hpp"
#include "pathctl/control/stanley.hpp"
#include "pathctl/model/skid_steer.hpp"
#include "pathctl/tune/law.hpp"

namespace pathctl {
namespace tune {
namespace laws {

/// A Law named `name` with `gains`, whose factory builds the law L from its
/// default Params changed by set(params, scenario, speed [m/s], gains).
template <class L, class Model, class Set>
Law<Model> make_law(const std::string& name, std::vector<Gain> gains, Set set) {
  Law<Model> law;
  law.name = name;
  law.gains = std::move(gains);
  law.make = [name, set](const sim::Scenario<Model>& sc, double v, const std::vector<double>& x) {
    typename L::Params p;
    set(p, sc, v, x);
    return sim::AnyController<Model>(name, L(sc.nominal, p));
  };
  return law;
}

/// HBZ (eqs. 4.15-4.33) on a skid-steered robot: gamma, zeta, sigma, k_psi
/// of HbzGains; with or without the crab-angle compensation (the thesis's
/// form has none: "HBZ as printed").
inline Law<SkidSteer<double>> hbz(bool crab_compensation = true) {
  using L = Hbz<SkidSteer<double>>;
  const typename L::Params d{};
  return make_law<L, SkidSteer<double>>(
      crab_compensation ? "HBZ" : "HBZ as printed",
      {{"gains.gamma", 0.05, 64, true, d.gains.gamma},
       {"gains.zeta", 0.5, 200, true, d.gains.zeta},
       {"gains.sigma", 0.005, 20, true, d.gains.sigma},
       {"gains.k_psi", 0.05, 20, true, d.gains.k_psi}},
      [crab_compensation](typename L::Params& p, const sim::Scenario<SkidSteer<double>>& sc, double v,
                          const std::vector<double>& x) {
        p.v_max = v;
        p.max_omega = sc.max_omega;
        p.gains.crab_compensation = crab_compensation;
        p.gains.gamma = x[0];
        p.gains.zeta = x[1];
        p.gains.sigma = x[2];
        p.gains.k_psi = x[3];
      });
}

/// SLPINL (eqs. 4.34-4.54): k1, k2, gamma.
template <class Model>
Law<Model> slpinl() {
  using L = Slpinl<Model>;
  const typename L::Params d{};
  return make_law<L, Model>(
      "SLPINL", {{"k1", 0.002, 64, true, d.k1}, {"k2", 0.05, 64, true, d.k2}, {"gamma", 0.02, 64, true, d.gamma}},
      [](typename L::Params& p, const sim::Scenario<Model>& sc, double v, const std::vector<double>& x) {
        p.v_max = v;
        p.max_omega = sc.max_omega;
        p.k1 = x[0];
        p.k2 = x[1];
        p.gamma = x[2];
      });
}

/// PBR (eq. 4.57) on a skid-steered robot: k1, k2; with or without the
/// curvature feed-forward (not in eq. 4.57).
inline Law<SkidSteer<double>> pbr(bool curvature_feedforward = false) {
  using L = Pbr<SkidSteer<double>>;
  const typename L::Params d{};
  return make_law<L, SkidSteer<double>>(
      curvature_feedforward ? "PBR, curvature feed-forward" : "PBR",
      {{"k1", 0.01, 64, true, d.k1}, {"k2", 0.01, 64, true, d.k2}},
      [curvature_feedforward](typename L::Params& p, const sim::Scenario<SkidSteer<double>>& sc, double v,
                              const std::vector<double>& x) {
        p.speed = v;
        p.max_omega = sc.max_omega;
        p.curvature_feedforward = curvature_feedforward;
        p.k1 = x[0];
        p.k2 = x[1];
      });
}

/// Pure pursuit (eqs. 6.18-6.20): look-ahead gain k_l [s] and minimum
/// look-ahead l_min [m].
template <class Model>
Law<Model> pure_pursuit() {
  using L = PurePursuit<Model>;
  const typename L::Params d{};
  return make_law<L, Model>(
      "PurePursuit",
      {{"lookahead_gain", 0.1, 4, true, d.lookahead_gain}, {"lookahead_min", 0.1, 3, true, d.lookahead_min}},
      [](typename L::Params& p, const sim::Scenario<Model>&, double v, const std::vector<double>& x) {
        p.cruise.speed = v;
        p.lookahead_gain = x[0];
        p.lookahead_min = x[1];
      });
}

/// Stanley (eq. 6.21): cross-track gain k [1/s], softening speed k_soft
/// [m/s], heading weight [-].
template <class Model>
Law<Model> stanley() {
  using L = Stanley<Model>;
  const typename L::Params d{};
  return make_law<L, Model>(
      "Stanley",
      {{"k", 0.1, 20, true, d.k}, {"k_soft", 0.05, 5, true, d.k_soft}, {"k_heading", 0.2, 3, true, d.k_heading}},
      [](typename L::Params& p, const sim::Scenario<Model>&, double v, const std::vector<double>& x) {
        p.cruise.speed = v;
        p.k = x[0];
        p.k_soft = x[1];
        p.k_heading = x[2];
      });
}

/// Input scaling on the chained form (eqs. 6.1-6.17): the pole location k
/// [1/m].
template <class Model>
Law<Model> input_scaling() {
  using L = InputScaling<Model>;
  const typename L::Params d{};
  return make_law<L, Model>("InputScaling", {{"k", 0.2, 20, true, d.k}},
                            [](typename L::Params& p, const sim::Scenario<Model>&, double v,
                               const std::vector<double>& x) {
                              p.cruise.speed = v;
                              p.k = x[0];
                            });
}

/// The Ackermann PID with dead-time prediction (eq. 6.22): kp, ki, kd of
/// the PID and the prediction horizon [s].
template <class Model>
Law<Model> ackermann_pid() {
  using L = AckermannPid<Model>;
  const typename L::Params d{};
  return make_law<L, Model>(
      "AckermannPid",
      {{"pid.kp", 0.05, 10, true, d.pid.kp},
       {"pid.ki", 0.01, 10, true, d.pid.ki},
       {"pid.kd", 0.001, 1, true, d.pid.kd},
       {"dead_time", 0, 1, false, d.dead_time}},
      [](typename L::Params& p, const sim::Scenario<Model>&, double v, const std::vector<double>& x) {
        p.cruise.speed = v;
        p.pid.kp = x[0];
        p.pid.ki = x[1];
        p.pid.kd = x[2];
        p.dead_time = x[3];
      });
}

/// OrthExp (eqs. 3.1-3.4): the exponential's convergence k [1/m] and the
/// heading PID's kp [1/s], kd [-]; omni robots look at the scenario's
/// look-at point.
template <class Model>
Law<Model> orth_exp() {
  using L = OrthExp<Model>;
  const typename L::Params d{};
  return make_law<L, Model>(
      "OrthExp", {{"k", 0.2, 20, true, d.k}, {"kp", 0.2, 20, true, d.kp}, {"kd", 0.005, 1, true, d.kd}},
      [](typename L::Params& p, const sim::Scenario<Model>& sc, double v, const std::vector<double>& x) {
        p.cruise.speed = v;
        p.heading_mode = HeadingMode::look_at;
        p.look_at = sc.look_at;
        p.k = x[0];
        p.kp = x[1];
        p.kd = x[2];
      });
}

}  // namespace laws
}  // namespace tune
}  // namespace pathctl
