// SPDX-License-Identifier: MIT
// pathctl examples - the controller registry of the comparison tools: for
// each model, the laws that drive it and how they are configured for a
// scenario and a commanded speed. New controllers join the default
// comparison by adding an entry here.
#pragma once

#include <algorithm>
#include <string>
#include <type_traits>
#include <vector>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/comparison.hpp"
#include "pathctl/tune/laws.hpp"

namespace pathctl_examples {

using namespace pathctl;

template <class Model>
sim::ControllerEntry<Model> pure_pursuit_entry() {
  return {"PurePursuit", [](const sim::Scenario<Model>& sc, double v) {
            typename PurePursuit<Model>::Params p;
            p.cruise.speed = v;
            return sim::AnyController<Model>("PurePursuit", PurePursuit<Model>(sc.nominal, p));
          },
          ""};
}

/// HBZ with or without the crab-angle compensation (the thesis's form).
inline sim::ControllerEntry<SkidSteer<double>> hbz_entry(bool crab) {
  const char* name = crab ? "HBZ" : "HBZ as printed";
  return {name, [crab, name](const sim::Scenario<SkidSteer<double>>& sc, double v) {
            Hbz<SkidSteer<double>>::Params p;
            p.v_max = v;
            p.max_omega = sc.max_omega;
            p.gains.crab_compensation = crab;
            p.gains.zeta = sc.hbz_zeta;
            return sim::AnyController<SkidSteer<double>>(name, Hbz<SkidSteer<double>>(sc.nominal, p));
          },
          crab ? "" : "HBZ without the crab-angle compensation (psi of eq. 4.13)"};
}

/// Gain sets found by examples/tune_skid.cpp (docs/skid-steer.md): tuned
/// at 0.5 m/s ("low") or across 0.5-2.5 m/s (the Params defaults).
struct SlpinlGains {
  double k1, k2, gamma;
};
inline SlpinlGains slpinl_low_speed_gains() { return {0.5, 0.25, 4.0}; }
struct PbrGains {
  double k1, k2;
};
inline PbrGains pbr_low_speed_gains() { return {16.0, 4.0}; }

template <class Model>
sim::ControllerEntry<Model> slpinl_entry(bool low_speed_tuning = false) {
  const char* name = low_speed_tuning ? "SLPINL, 0.5 m/s gains" : "SLPINL";
  return {name, [low_speed_tuning, name](const sim::Scenario<Model>& sc, double v) {
            typename Slpinl<Model>::Params p;
            if (low_speed_tuning) {
              const auto g = slpinl_low_speed_gains();
              p.k1 = g.k1;
              p.k2 = g.k2;
              p.gamma = g.gamma;
            }
            p.v_max = v;
            p.max_omega = sc.max_omega;
            return sim::AnyController<Model>(name, Slpinl<Model>(sc.nominal, p));
          },
          low_speed_tuning ? "gains tuned at 0.5 m/s (k1 0.5, k2 0.25, gamma 4)" : ""};
}

inline sim::ControllerEntry<SkidSteer<double>> pbr_entry(bool low_speed_tuning = false) {
  const char* name = low_speed_tuning ? "PBR, 0.5 m/s gains" : "PBR";
  return {name, [low_speed_tuning, name](const sim::Scenario<SkidSteer<double>>& sc, double v) {
            Pbr<SkidSteer<double>>::Params p;
            if (low_speed_tuning) {
              const auto g = pbr_low_speed_gains();
              p.k1 = g.k1;
              p.k2 = g.k2;
            }
            p.speed = v;
            p.max_omega = sc.max_omega;
            return sim::AnyController<SkidSteer<double>>(name, Pbr<SkidSteer<double>>(sc.nominal, p));
          },
          low_speed_tuning ? "gains tuned at 0.5 m/s (k1 16, k2 4)" : ""};
}

/// HBZ told a given terrain's ICR parameters (Table 4.2: the robot on vinyl,
/// the controller on grass, vinyl or macadam parameters).
inline sim::ControllerEntry<SkidSteer<double>> hbz_with_terrain(const char* name, IcrParams<double> terrain) {
  return {name, [name, terrain](const sim::Scenario<SkidSteer<double>>& sc, double v) {
            Hbz<SkidSteer<double>>::Params p;
            p.v_max = v;
            p.max_omega = sc.max_omega;
            p.gains.zeta = sc.hbz_zeta;
            const SkidSteer<double> told(terrain, sc.nominal.limits());
            return sim::AnyController<SkidSteer<double>>(name, Hbz<SkidSteer<double>>(told, p));
          },
          ""};
}

/// Every controller that drives a skid-steered robot.
inline std::vector<sim::ControllerEntry<SkidSteer<double>>> skid_steer_controllers() {
  return {hbz_entry(true),
          hbz_entry(false),
          slpinl_entry<SkidSteer<double>>(),
          slpinl_entry<SkidSteer<double>>(true),
          pbr_entry(),
          pbr_entry(true),
          pure_pursuit_entry<SkidSteer<double>>()};
}

/// Gains found by the tuner for the skid-steered robots (pathctl_tune,
/// examples/tune.cpp: budget 150, seed 1, tuning paths disjoint from the
/// comparison's; docs/tuning.md), as it prints them (three significant
/// digits), in the order of the tune::laws gains: for the RMP 440 or the
/// Summit XL on grass.
struct TunedSkidGains {
  std::vector<double> hbz;           ///< gamma, zeta, sigma, k_psi
  std::vector<double> hbz_printed;   ///< the same, without the crab-angle compensation
  std::vector<double> slpinl;        ///< k1, k2, gamma
  std::vector<double> pbr;           ///< k1, k2
  std::vector<double> pbr_ff;        ///< k1, k2 with the curvature feed-forward
  std::vector<double> pure_pursuit;  ///< lookahead_gain, lookahead_min
};
inline TunedSkidGains tuned_skid_gains(bool rmp440) {
  if (rmp440) {
    return {{0.0707, 12.1, 1.22, 1.12}, {0.05, 72.2, 0.0493, 1.67}, {0.00382, 36.8, 0.715},
            {0.424, 1.44},              {0.111, 0.443},             {0.446, 0.99}};
  }
  return {{0.05, 1.04, 0.0312, 3.48}, {0.05, 0.998, 0.0121, 3.48}, {0.002, 6.66, 2.42},
          {0.711, 1.39},              {0.0752, 0.53},              {0.642, 0.395}};
}

/// Every skid-steer law of skid_steer_controllers() (PBR also with the
/// curvature feed-forward, at its defaults and tuned), built by tune::laws
/// with the gains the tuner found for the scenario's robot: the RMP 440's
/// when the scenario's name starts with "rmp440", else the Summit XL's.
inline std::vector<sim::ControllerEntry<SkidSteer<double>>> skid_steer_tuned_controllers() {
  using Skid = SkidSteer<double>;
  using Gains = std::vector<double> TunedSkidGains::*;
  auto entry = [](tune::Law<Skid> law, const char* name, Gains member) {
    return sim::ControllerEntry<Skid>{
        name,
        [law, member](const sim::Scenario<Skid>& sc, double v) {
          std::vector<double> x;  // the tuned gains, or without `member` the defaults
          if (member) x = tuned_skid_gains(sc.name.rfind("rmp440", 0) == 0).*member;
          for (std::size_t i = x.size(); i < law.gains.size(); ++i) x.push_back(law.gains[i].initial);
          return law.make(sc, v, x);
        },
        member ? "gains tuned by pathctl_tune for this robot" : "the default gains"};
  };
  return {entry(tune::laws::hbz(true), "HBZ, tuned", &TunedSkidGains::hbz),
          entry(tune::laws::hbz(false), "HBZ as printed, tuned", &TunedSkidGains::hbz_printed),
          entry(tune::laws::slpinl<Skid>(), "SLPINL, tuned", &TunedSkidGains::slpinl),
          entry(tune::laws::pbr(false), "PBR, tuned", &TunedSkidGains::pbr),
          entry(tune::laws::pbr(true), "PBR + feed-forward", nullptr),
          entry(tune::laws::pbr(true), "PBR + feed-forward, tuned", &TunedSkidGains::pbr_ff),
          entry(tune::laws::pure_pursuit<Skid>(), "PurePursuit, tuned", &TunedSkidGains::pure_pursuit)};
}

template <class Model>
sim::ControllerEntry<Model> stanley_entry() {
  return {"Stanley", [](const sim::Scenario<Model>& sc, double v) {
            typename Stanley<Model>::Params p;
            p.cruise.speed = v;
            return sim::AnyController<Model>("Stanley", Stanley<Model>(sc.nominal, p));
          },
          ""};
}

template <class Model>
sim::ControllerEntry<Model> input_scaling_entry() {
  return {"InputScaling", [](const sim::Scenario<Model>& sc, double v) {
            typename InputScaling<Model>::Params p;
            p.cruise.speed = v;
            return sim::AnyController<Model>("InputScaling", InputScaling<Model>(sc.nominal, p));
          },
          ""};
}

template <class Model>
sim::ControllerEntry<Model> ackermann_pid_entry() {
  return {"AckermannPid", [](const sim::Scenario<Model>& sc, double v) {
            typename AckermannPid<Model>::Params p;
            p.cruise.speed = v;
            return sim::AnyController<Model>("AckermannPid", AckermannPid<Model>(sc.nominal, p));
          },
          ""};
}

/// OrthExp with constant speed (the original approach of Mojaev and Zell)
/// or with the heuristic longitudinal control of eq. 3.10 (the thesis's
/// proposal). Omni robots look at the scenario's look-at point.
template <class Model>
sim::ControllerEntry<Model> orth_exp_entry(bool heuristic) {
  const char* name = heuristic ? "OrthExp, heuristic v" : "OrthExp, constant v";
  return {name, [heuristic, name](const sim::Scenario<Model>& sc, double v) {
            typename OrthExp<Model>::Params p;
            p.cruise.speed = v;
            p.heading_mode = HeadingMode::look_at;
            p.look_at = sc.look_at;
            const OrthExp<Model> law(sc.nominal, p);
            if (!heuristic) return sim::AnyController<Model>(name, law);
            return sim::AnyController<Model>(name, with_speed_policy(law, HeuristicSpeed<double>{}));
          },
          heuristic ? "speed from the heuristic of eq. 3.10" : "constant speed v_n (the original approach)"};
}

/// Every controller for an Ackermann robot.
inline std::vector<sim::ControllerEntry<Bicycle<double>>> bicycle_controllers() {
  return {pure_pursuit_entry<Bicycle<double>>(), stanley_entry<Bicycle<double>>(),
          input_scaling_entry<Bicycle<double>>(), ackermann_pid_entry<Bicycle<double>>(),
          orth_exp_entry<Bicycle<double>>(false), orth_exp_entry<Bicycle<double>>(true)};
}

/// Gains found by the tuner for the Ackermann Gloin (pathctl_tune --robot
/// gloin: budget 150, seed 1; docs/tuning.md), as it prints them, in the
/// order of the tune::laws gains.
struct TunedCarGains {
  std::vector<double> pure_pursuit{0.6, 0.1};                   ///< lookahead_gain, lookahead_min
  std::vector<double> stanley{12.9, 3.48, 0.455};               ///< k, k_soft, k_heading
  std::vector<double> input_scaling{1.63};                      ///< k
  std::vector<double> ackermann_pid{0.173, 4.31, 0.00196, 0.418};  ///< kp, ki, kd, dead_time
  std::vector<double> orth_exp{2.46, 1.29, 0.197};              ///< k, kp, kd
};

/// The Ackermann laws of bicycle_controllers() (OrthExp at constant speed)
/// with the gains the tuner found for the Gloin, built by tune::laws.
inline std::vector<sim::ControllerEntry<Bicycle<double>>> bicycle_tuned_controllers() {
  using Car = Bicycle<double>;
  const TunedCarGains t;
  auto entry = [](tune::Law<Car> law, const char* name, std::vector<double> x) {
    return sim::ControllerEntry<Car>{
        name, [law, x](const sim::Scenario<Car>& sc, double v) { return law.make(sc, v, x); },
        "gains tuned by pathctl_tune for the Gloin"};
  };
  return {entry(tune::laws::pure_pursuit<Car>(), "PurePursuit, tuned", t.pure_pursuit),
          entry(tune::laws::stanley<Car>(), "Stanley, tuned", t.stanley),
          entry(tune::laws::input_scaling<Car>(), "InputScaling, tuned", t.input_scaling),
          entry(tune::laws::ackermann_pid<Car>(), "AckermannPid, tuned", t.ackermann_pid),
          entry(tune::laws::orth_exp<Car>(), "OrthExp, constant v, tuned", t.orth_exp)};
}

/// Every controller for a bi-steerable robot.
inline std::vector<sim::ControllerEntry<BiSteer<double>>> bi_steer_controllers() {
  return {pure_pursuit_entry<BiSteer<double>>(), stanley_entry<BiSteer<double>>(),
          input_scaling_entry<BiSteer<double>>(), ackermann_pid_entry<BiSteer<double>>(),
          orth_exp_entry<BiSteer<double>>(false), orth_exp_entry<BiSteer<double>>(true)};
}

/// Every controller for an omnidirectional robot.
inline std::vector<sim::ControllerEntry<Omni<double>>> omni_controllers() {
  return {orth_exp_entry<Omni<double>>(false), orth_exp_entry<Omni<double>>(true), pure_pursuit_entry<Omni<double>>()};
}

/// Every controller for a unicycle / differential drive.
inline std::vector<sim::ControllerEntry<Unicycle<double>>> unicycle_controllers() {
  return {slpinl_entry<Unicycle<double>>(), input_scaling_entry<Unicycle<double>>(),
          orth_exp_entry<Unicycle<double>>(false), orth_exp_entry<Unicycle<double>>(true),
          pure_pursuit_entry<Unicycle<double>>()};
}

/// Beyond the comparison registry: the obstacle-aware laws (Dwa,
/// PotentialField), Ofc in path mode, the dynamic HBZ and the composition PlannedFollower
/// (LocalPlanner + HBZ, whose local paths must keep the global progress).
template <class Model>
std::vector<sim::ControllerEntry<Model>> more_controllers() {
  std::vector<sim::ControllerEntry<Model>> out;
  constexpr bool skid = std::is_same<Model, SkidSteer<double>>::value;
  constexpr bool uni = std::is_same<Model, Unicycle<double>>::value;
  if constexpr (skid || uni) {
    out.push_back({"Dwa", [](const sim::Scenario<Model>& sc, double v) {
                     typename Dwa<Model>::Params p;
                     p.v_max = v;
                     p.footprint = sc.footprint;
                     return sim::AnyController<Model>("Dwa", Dwa<Model>(sc.nominal, p));
                   },
                   ""});
  }
  if constexpr (skid || uni || std::is_same<Model, Omni<double>>::value) {
    out.push_back({"PotentialField", [](const sim::Scenario<Model>& sc, double v) {
                     typename PotentialField<Model>::Params p;
                     p.speed = v;
                     p.footprint = sc.footprint;
                     return sim::AnyController<Model>("PotentialField", PotentialField<Model>(sc.nominal, p));
                   },
                   ""});
  }
  out.push_back({"Ofc, path mode", [](const sim::Scenario<Model>& sc, double v) {
                   typename Ofc<Model>::Params p;
                   p.mode = Ofc<Model>::Mode::path;
                   p.cruise.speed = v;
                   p.max_speed = std::max(p.max_speed, v);
                   if (sc.max_omega > 0) p.max_omega = sc.max_omega;
                   return sim::AnyController<Model>("Ofc, path mode", Ofc<Model>(sc.nominal, p));
                 },
                 "the object-following law of sec. 6.4.5 chasing a point 1.5 m ahead on the path"});
  if constexpr (skid) {
    out.push_back({"HbzDynamic", [](const sim::Scenario<Model>& sc, double v) {
                     HbzDynamic<SkidSteer<double>>::Params p;
                     p.v_max = v;
                     return sim::AnyController<Model>("HbzDynamic", HbzDynamic<SkidSteer<double>>(sc.nominal, p));
                   },
                   ""});
    out.push_back({"LocalPlanner + HBZ", [](const sim::Scenario<Model>& sc, double v) {
                     LocalPlanner<SkidSteer<double>>::Params lp;
                     lp.footprint = sc.footprint;
                     Hbz<SkidSteer<double>>::Params hp;
                     hp.v_max = v;
                     hp.max_omega = sc.max_omega;
                     using Planned = PlannedFollower<LocalPlanner<SkidSteer<double>>, Hbz<SkidSteer<double>>>;
                     return sim::AnyController<Model>(
                         "LocalPlanner + HBZ",
                         Planned(LocalPlanner<SkidSteer<double>>(lp, sc.nominal), Hbz<SkidSteer<double>>(sc.nominal, hp)));
                   },
                   ""});
  }
  return out;
}

/// Every controller of a model that the adversarial scenarios run (the
/// conformance test tests/sim/test_conformance.cpp and pathctl_adversarial):
/// the comparison registry plus more_controllers().
template <class Model>
std::vector<sim::ControllerEntry<Model>> adversarial_controllers() {
  std::vector<sim::ControllerEntry<Model>> v;
  if constexpr (std::is_same<Model, SkidSteer<double>>::value) v = skid_steer_controllers();
  if constexpr (std::is_same<Model, Bicycle<double>>::value) v = bicycle_controllers();
  if constexpr (std::is_same<Model, BiSteer<double>>::value) v = bi_steer_controllers();
  if constexpr (std::is_same<Model, Omni<double>>::value) v = omni_controllers();
  if constexpr (std::is_same<Model, Unicycle<double>>::value) v = unicycle_controllers();
  for (auto& e : more_controllers<Model>()) v.push_back(std::move(e));
  return v;
}

/// The run settings of an adversarial run at commanded speed v [m/s]: the
/// scenario's, no trace, and a time limit of 60 s plus 3 s per metre of
/// route at 1 m/s (scaled by 1 / v).
template <class Model>
sim::RunConfig<double> adversarial_config(const sim::Scenario<Model>& sc, double v) {
  sim::RunConfig<double> cfg = sc.run_config();
  double length = 0;
  for (const auto& p : sc.route) length += p.length();
  cfg.max_time = 60.0 + 3.0 * length / v;
  cfg.record_trace = false;
  return cfg;
}

/// The speed [m/s] at which the adversarial runs command an entry: 1 m/s, or
/// the speed a gain set was tuned for when its name says so ("0.5 m/s gains").
inline double commanded_speed(const std::string& name) {
  return name.find("0.5 m/s gains") != std::string::npos ? 0.5 : 1.0;
}

}  // namespace pathctl_examples
