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

/// Gains found by pathctl_tune (examples/tune.cpp: budget 150, seed 1,
/// tuning paths disjoint from the comparison's; docs/tuning.md) as it prints
/// them (three significant digits), in the order of the tune::laws gains,
/// for a robot of pathctl_tune (summit, rmp440, gloin, bisteer, omni,
/// unicycle, summit_gravel, summit_vinyl, summit_macadam, summit_robust,
/// obstacles) and a law key of tunable_laws() or obstacle_laws(). Empty
/// when that law was not tuned for that robot. `pathctl_tune --check` (the
/// tune_gains_pinned tests) fails when the tool finds other gains.
inline std::vector<double> tuned_gains(const std::string& robot, const std::string& law) {
  struct Row {
    const char* robot;
    const char* law;
    std::vector<double> x;
  };
  static const std::vector<Row> rows = {
      {"summit", "hbz", {0.05, 0.91, 0.0328, 3.42}},
      {"summit", "hbz_printed", {0.0504, 0.973, 0.012, 3.55}},
      {"summit", "slpinl", {0.002, 8.38, 2.94}},
      {"summit", "pbr", {0.644, 1.99}},
      {"summit", "pbr_ff", {0.218, 0.264}},
      {"summit", "pure_pursuit", {0.642, 0.395}},
      {"rmp440", "hbz", {0.0707, 12.1, 1.22, 1.12}},
      {"rmp440", "hbz_printed", {0.05, 72.3, 0.0494, 1.67}},
      {"rmp440", "slpinl", {0.00285, 35.9, 0.0346}},
      {"rmp440", "pbr", {0.444, 1.03}},
      {"rmp440", "pbr_ff", {0.135, 0.359}},
      {"rmp440", "pure_pursuit", {0.446, 0.995}},
      {"gloin", "pure_pursuit", {0.6, 0.101}},
      {"gloin", "stanley", {7.89, 1.85, 0.431}},
      {"gloin", "input_scaling", {1.63}},
      {"gloin", "ackermann_pid", {0.173, 4.31, 0.00196, 0.418}},
      {"gloin", "orth_exp", {2.46, 0.201, 0.999}},
      {"bisteer", "pure_pursuit", {0.577, 0.127}},
      {"bisteer", "stanley", {1.15, 0.292, 0.901}},
      {"bisteer", "input_scaling", {1.99}},
      {"bisteer", "ackermann_pid", {0.466, 0.79, 0.00253, 0.207}},
      {"bisteer", "orth_exp", {3.85, 0.256, 1}},
      {"omni", "orth_exp", {20, 0.2, 0.005}},
      {"omni", "pure_pursuit", {0.437, 0.15}},
      {"unicycle", "slpinl", {6.37, 19.5, 0.0324}},
      {"unicycle", "input_scaling", {0.861}},
      {"unicycle", "orth_exp", {12, 1.08, 0.789}},
      {"unicycle", "pure_pursuit", {0.352, 0.183}},
      {"summit_gravel", "hbz", {0.05, 1.24, 0.00876, 4.46}},
      {"summit_gravel", "hbz_printed", {0.05, 0.515, 0.005, 4.46}},
      {"summit_gravel", "slpinl", {0.002, 5.48, 2.58}},
      {"summit_gravel", "pbr", {0.624, 2.07}},
      {"summit_gravel", "pbr_ff", {0.259, 0.209}},
      {"summit_gravel", "pure_pursuit", {0.646, 0.115}},
      {"summit_vinyl", "hbz", {0.0503, 0.53, 0.0109, 3.82}},
      {"summit_vinyl", "hbz_printed", {0.0716, 1.36, 0.0325, 3.58}},
      {"summit_vinyl", "slpinl", {0.002, 5.55, 2.4}},
      {"summit_vinyl", "pbr", {1.09, 2.63}},
      {"summit_vinyl", "pbr_ff", {0.315, 0.552}},
      {"summit_vinyl", "pure_pursuit", {0.607, 0.417}},
      {"summit_macadam", "hbz", {0.05, 0.513, 0.00504, 4.51}},
      {"summit_macadam", "hbz_printed", {0.0508, 0.511, 0.0131, 4.48}},
      {"summit_macadam", "slpinl", {0.002, 5.34, 2.54}},
      {"summit_macadam", "pbr", {0.737, 1.36}},
      {"summit_macadam", "pbr_ff", {0.034, 0.0574}},
      {"summit_macadam", "pure_pursuit", {0.643, 0.102}},
      {"summit_robust", "hbz", {0.503, 5.93, 0.00537, 2.44}},
      {"summit_robust", "hbz_printed", {0.389, 1.72, 0.00739, 2.98}},
      {"summit_robust", "slpinl", {0.0649, 2.39, 0.0203}},
      {"summit_robust", "pbr", {0.715, 1.62}},
      {"summit_robust", "pbr_ff", {0.188, 0.317}},
      {"summit_robust", "pure_pursuit", {0.12, 1.62}},
      {"obstacles", "planned_hbz", {10.8, 0.369, 5.82, 23.8, 24.7}},
      {"obstacles", "dwa", {2.91, 2.15, 2.98, 1.9, 7.07}},
      {"obstacles", "potential_field", {0.921, 7.78, 4.81, 5.6, 0.616}},
  };
  for (const Row& r : rows) {
    if (robot == r.robot && law == r.law) return r.x;
  }
  return {};
}

/// A tunable law with its key (for tuned_gains and pathctl_tune --laws)
/// and the name of its rows in the comparison tables.
template <class Model>
struct KeyedLaw {
  std::string key;      ///< e.g. "hbz_printed"
  std::string display;  ///< e.g. "HBZ as printed"
  tune::Law<Model> law;  ///< gains and factory (tune::laws)
};

/// The laws pathctl_tune tunes for a model, in the order of its tables.
template <class Model>
std::vector<KeyedLaw<Model>> tunable_laws() {
  namespace L = tune::laws;
  if constexpr (std::is_same<Model, SkidSteer<double>>::value) {
    return {{"hbz", "HBZ", L::hbz(true)},
            {"hbz_printed", "HBZ as printed", L::hbz(false)},
            {"slpinl", "SLPINL", L::slpinl<Model>()},
            {"pbr", "PBR", L::pbr(false)},
            {"pbr_ff", "PBR + feed-forward", L::pbr(true)},
            {"pure_pursuit", "PurePursuit", L::pure_pursuit<Model>()}};
  } else if constexpr (std::is_same<Model, Omni<double>>::value) {
    return {{"orth_exp", "OrthExp, constant v", L::orth_exp<Model>()},
            {"pure_pursuit", "PurePursuit", L::pure_pursuit<Model>()}};
  } else if constexpr (std::is_same<Model, Unicycle<double>>::value) {
    return {{"slpinl", "SLPINL", L::slpinl<Model>()},
            {"input_scaling", "InputScaling", L::input_scaling<Model>()},
            {"orth_exp", "OrthExp, constant v", L::orth_exp<Model>()},
            {"pure_pursuit", "PurePursuit", L::pure_pursuit<Model>()}};
  } else {  // Bicycle, BiSteer
    return {{"pure_pursuit", "PurePursuit", L::pure_pursuit<Model>()},
            {"stanley", "Stanley", L::stanley<Model>()},
            {"input_scaling", "InputScaling", L::input_scaling<Model>()},
            {"ackermann_pid", "AckermannPid", L::ackermann_pid<Model>()},
            {"orth_exp", "OrthExp, constant v", L::orth_exp<Model>()}};
  }
}

/// The obstacle-aware systems of the chapter 5 comparison (docs/planning.md),
/// tuned by pathctl_tune --robot obstacles.
inline std::vector<KeyedLaw<SkidSteer<double>>> obstacle_laws() {
  namespace L = tune::laws;
  return {{"planned_hbz", "LocalPlanner + Hbz", L::planned_hbz()},
          {"dwa", "Dwa", L::dwa()},
          {"potential_field", "PotentialField", L::potential_field()}};
}

/// The laws of tunable_laws() with the gains pathctl_tune found for the
/// scenario's robot (robot_of(scenario) names it, see tuned_gains), rows
/// "<law>, tuned"; with `defaults_too`, the PBR feed-forward variant also
/// at its defaults (the skid-steer tables show it both ways).
template <class Model, class RobotOf>
std::vector<sim::ControllerEntry<Model>> tuned_controllers(RobotOf robot_of, bool defaults_too = false) {
  std::vector<sim::ControllerEntry<Model>> out;
  for (const KeyedLaw<Model>& k : tunable_laws<Model>()) {
    auto entry = [&k, robot_of](bool tuned) {
      const std::string name = tuned ? k.display + ", tuned" : k.display;
      return sim::ControllerEntry<Model>{
          name,
          [law = k.law, key = k.key, robot_of, tuned](const sim::Scenario<Model>& sc, double v) {
            std::vector<double> x;  // the tuned gains, or the defaults
            if (tuned) x = tuned_gains(robot_of(sc), key);
            for (std::size_t i = x.size(); i < law.gains.size(); ++i) x.push_back(law.gains[i].initial);
            return law.make(sc, v, x);
          },
          tuned ? "gains tuned by pathctl_tune for this robot" : "the default gains"};
    };
    if (defaults_too && k.key == "pbr_ff") out.push_back(entry(false));
    out.push_back(entry(true));
  }
  return out;
}

/// Every skid-steer law of skid_steer_controllers() (PBR also with the
/// curvature feed-forward, at its defaults and tuned) with the gains the
/// tuner found for the scenario's robot: the RMP 440's when the scenario's
/// name starts with "rmp440", else the Summit XL's on grass.
inline std::vector<sim::ControllerEntry<SkidSteer<double>>> skid_steer_tuned_controllers() {
  return tuned_controllers<SkidSteer<double>>(
      [](const sim::Scenario<SkidSteer<double>>& sc) {
        return std::string(sc.name.rfind("rmp440", 0) == 0 ? "rmp440" : "summit");
      },
      true);
}

/// The Ackermann laws of bicycle_controllers() (OrthExp at constant speed)
/// with the gains the tuner found for the Gloin.
inline std::vector<sim::ControllerEntry<Bicycle<double>>> bicycle_tuned_controllers() {
  return tuned_controllers<Bicycle<double>>([](const sim::Scenario<Bicycle<double>>&) { return std::string("gloin"); });
}

/// The bi-steer laws with the gains the tuner found for the bi-steer Gloin.
inline std::vector<sim::ControllerEntry<BiSteer<double>>> bi_steer_tuned_controllers() {
  return tuned_controllers<BiSteer<double>>([](const sim::Scenario<BiSteer<double>>&) { return std::string("bisteer"); });
}

/// The omni laws with the gains the tuner found for Arnie.
inline std::vector<sim::ControllerEntry<Omni<double>>> omni_tuned_controllers() {
  return tuned_controllers<Omni<double>>([](const sim::Scenario<Omni<double>>&) { return std::string("omni"); });
}

/// The differential-drive laws with the gains the tuner found for the lab
/// robot.
inline std::vector<sim::ControllerEntry<Unicycle<double>>> unicycle_tuned_controllers() {
  return tuned_controllers<Unicycle<double>>(
      [](const sim::Scenario<Unicycle<double>>&) { return std::string("unicycle"); });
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
