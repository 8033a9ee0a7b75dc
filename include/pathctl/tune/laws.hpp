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
#include <type_traits>
#include <utility>
#include <vector>

#include "pathctl/compose/planned_follower.hpp"
#include "pathctl/control/ackermann_pid.hpp"
#include "pathctl/control/dwa.hpp"
#include "pathctl/control/hbz.hpp"
#include "pathctl/control/input_scaling.hpp"
#include "pathctl/control/orth_exp.hpp"
#include "pathctl/control/pbr.hpp"
#include "pathctl/control/potential_field.hpp"
#include "pathctl/control/pure_pursuit.hpp"
#include "pathctl/control/slpinl.hpp"
#include "pathctl/control/stanley.hpp"
#include "pathctl/model/omni.hpp"
#include "pathctl/model/skid_steer.hpp"
#include "pathctl/plan/local_planner.hpp"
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
/// heading controller's two gains: on an omnidirectional robot k1 [1/s]
/// and k2 [s] of the heading law (it looks at the scenario's look-at
/// point); on every other robot the heading PID's kp [1/s] and kd [-].
template <class Model>
Law<Model> orth_exp() {
  using L = OrthExp<Model>;
  const typename L::Params d{};
  constexpr bool omni = std::is_same<Model, Omni<typename Model::Scalar>>::value;
  std::vector<Gain> gains = {{"k", 0.2, 20, true, d.k}};
  if (omni) {
    gains.push_back({"k1", 0.2, 20, true, d.k1});
    gains.push_back({"k2", 0.005, 1, true, d.k2});
  } else {
    gains.push_back({"kp", 0.2, 20, true, d.kp});
    gains.push_back({"kd", 0.005, 1, true, d.kd});
  }
  return make_law<L, Model>(
      "OrthExp", std::move(gains),
      [](typename L::Params& p, const sim::Scenario<Model>& sc, double v, const std::vector<double>& x) {
        p.cruise.speed = v;
        p.heading_mode = HeadingMode::look_at;
        p.look_at = sc.look_at;
        p.k = x[0];
        if (omni) {
          p.k1 = x[1];
          p.k2 = x[2];
        } else {
          p.kp = x[1];
          p.kd = x[2];
        }
      });
}

/// The dynamic window approach (eqs. 5.7-5.14) on a skid-steered robot:
/// the weights alpha (heading), beta (clearance), gamma (velocity), the
/// heading term's prediction time [s] and the aim distance [m]. The
/// scenario's footprint and yaw-rate limit; v_max the commanded speed.
inline Law<SkidSteer<double>> dwa() {
  using L = Dwa<SkidSteer<double>>;
  const typename L::Params d{};
  return make_law<L, SkidSteer<double>>(
      "Dwa",
      {{"alpha", 0.02, 3, true, d.alpha},
       {"beta", 0.02, 3, true, d.beta},
       {"gamma", 0.02, 3, true, d.gamma},
       {"heading_time", 0.2, 5, true, d.heading_time},
       {"aim_distance", 0.5, 8, true, d.aim_distance}},
      [](typename L::Params& p, const sim::Scenario<SkidSteer<double>>& sc, double v, const std::vector<double>& x) {
        p.footprint = sc.footprint;
        p.v_max = v;
        p.omega_max = sc.max_omega;
        p.alpha = x[0];
        p.beta = x[1];
        p.gamma = x[2];
        p.heading_time = x[3];
        p.aim_distance = x[4];
      });
}

/// The potential field (eqs. 5.5-5.6) on a skid-steered robot: k_att
/// [1/s], k_rep [m^3/s], the influence distance rho_0 [m], the goal
/// point's distance [m] and the heading gain [1/s]. The scenario's
/// footprint and yaw-rate limit; v_ref the commanded speed.
inline Law<SkidSteer<double>> potential_field() {
  using L = PotentialField<SkidSteer<double>>;
  const typename L::Params d{};
  return make_law<L, SkidSteer<double>>(
      "PotentialField",
      {{"k_att", 0.1, 10, true, d.k_att},
       {"k_rep", 0.01, 10, true, d.k_rep},
       {"rho0", 0.3, 5, true, d.rho0},
       {"goal_distance", 0.3, 6, true, d.goal_distance},
       {"k_heading", 0.2, 10, true, d.k_heading}},
      [](typename L::Params& p, const sim::Scenario<SkidSteer<double>>& sc, double v, const std::vector<double>& x) {
        p.footprint = sc.footprint;
        p.speed = v;
        p.max_omega = sc.max_omega;
        p.k_att = x[0];
        p.k_rep = x[1];
        p.rho0 = x[2];
        p.goal_distance = x[3];
        p.k_heading = x[4];
      });
}

/// The proposed system of chapter 5 on a skid-steered robot: the local
/// planner (section 5.3, 5 Hz) and HBZ with its defaults (PlannedFollower);
/// tuned: the planner's cost weights of distance, distance change,
/// curvature, curvature change and obstacles (eq. 5.1). The scenario's
/// footprint and yaw-rate limit; HBZ's v_max the commanded speed.
inline Law<SkidSteer<double>> planned_hbz() {
  using Model = SkidSteer<double>;
  using Planner = LocalPlanner<Model>;
  using L = PlannedFollower<Planner, Hbz<Model>>;
  const PlannerWeights<double> d{};
  Law<Model> law;
  law.name = "LocalPlanner + Hbz";
  law.gains = {{"weights.distance", 0.35, 35, true, d.distance},
               {"weights.distance_change", 0.15, 15, true, d.distance_change},
               {"weights.curvature", 0.4, 40, true, d.curvature},
               {"weights.curvature_change", 0.3, 30, true, d.curvature_change},
               {"weights.obstacle", 0.5, 50, true, d.obstacle}};
  law.make = [name = law.name](const sim::Scenario<Model>& sc, double v, const std::vector<double>& x) {
    typename Planner::Params lp;
    lp.footprint = sc.footprint;
    lp.weights.distance = x[0];
    lp.weights.distance_change = x[1];
    lp.weights.curvature = x[2];
    lp.weights.curvature_change = x[3];
    lp.weights.obstacle = x[4];
    typename Hbz<Model>::Params hp;
    hp.v_max = v;
    hp.max_omega = sc.max_omega;
    return sim::AnyController<Model>(name, L(Planner(lp, sc.nominal), Hbz<Model>(sc.nominal, hp)));
  };
  return law;
}

}  // namespace laws
}  // namespace tune
}  // namespace pathctl
