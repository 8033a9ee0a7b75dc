// SPDX-License-Identifier: MIT
// pathctl_physics: the thesis's experiments repeated on the physics plant
// (sim::MujocoPlant, MuJoCo; issue 16), a plant that no law was written
// from. Prints, and writes pictures of:
//   1. ICR identification on physics logs: the calibration manoeuvre of
//      docs/calibration.md on each terrain, fitted with fit_icr, and how
//      well the fitted model, the thesis's preset and a plain differential
//      drive predict a held-out drive (re-integration over 10 s windows);
//   2. the chapter 4 comparison (the skid-steer registry: HBZ, HBZ as
//      printed, SLPINL, PBR, PurePursuit) on the Summit XL class on grass
//      and gravel and the RMP 440 class (up to the "commanded faster than
//      feasible" 6 m/s and its 8 m/s limit), each law told (a) the preset
//      ICR parameters and (b) those identified on that terrain; and a run
//      whose route crosses from grass to ice and back on every lap;
//   3. the chapter 6 U-curve on the physics car and the chapter 5 obstacle
//      oval on the physics Summit XL.
//
//   pathctl_physics [--out DIR] [--traces] [--quick] [--only SUBSTRING]...
//
// --quick runs two speeds per experiment; --only keeps the identification
// ("identification") or experiments whose name contains the substring.
#include <cstdio>
#include <string>
#include <vector>

#include "build_note.hpp"
#include "comparison_cli.hpp"
#include "controllers.hpp"
#include "pathctl/sim/calibration.hpp"
#include "pathctl/sim/mujoco_plant.hpp"
#include "pathctl/sim/parallel.hpp"

using namespace pathctl;
using namespace pathctl_examples;
using S = double;

namespace {

using Options = ComparisonOptions;

sim::Ground ground_of(const sim::Terrain& t) {
  sim::Ground g;
  g.terrain = t;
  return g;
}

/// One identification: the fitted parameters and the held-out drift of the
/// fitted, preset and differential-drive models.
struct Identified {
  std::string vehicle, terrain;
  bool ok{false};
  std::string message;
  IcrFitResult<S> fit{};
  double drift_fit{0}, drift_preset{0}, drift_diff{0};
};

/// The calibration manoeuvre (3 minutes at up to `v` m/s) on the physics
/// plant of `sc` with pose noise 1 cm / 0.005 rad and encoder noise
/// 2 cm/s, commanded by an uncalibrated differential drive (track 0.6 m, as
/// docs/calibration.md), fitted; then a held-out drive with another seed.
Identified identify(const std::string& vehicle, sim::Scenario<SkidSteer<S>> sc, const sim::Terrain& t,
                    const IcrParams<S>& preset, double track, double v) {
  Identified out;
  out.vehicle = vehicle;
  out.terrain = t.name;
  sc.plant.pose_sigma_xy = 0.01;
  sc.plant.pose_sigma_theta = 0.005;
  sc.plant.twist_sigma_v = 0.02;
  const SkidSteer<S> commander(IcrParams<S>::differential(0.6), sc.plant.truth.limits());
  auto plant = sim::physics_plant(sc, sim::vehicle_file(vehicle), ground_of(t));
  if (!plant) {
    out.message = plant.message();
    return out;
  }
  const auto log = sim::record_calibration_log(plant.value(), commander, sim::calibration_manoeuvre<S>(v, 3));
  const auto fit = fit_icr(log);
  if (!fit) {
    out.message = fit.message();
    return out;
  }
  sc.plant.seed = 7;
  auto held = sim::physics_plant(sc, sim::vehicle_file(vehicle), ground_of(t));
  const auto test = sim::record_calibration_log(held.value(), commander, sim::held_out_manoeuvre<S>(v));
  const auto lim = sc.plant.truth.limits();
  out.ok = true;
  out.fit = fit.value();
  out.drift_fit = sim::reintegration_drift(SkidSteer<S>(fit->params, lim), test);
  out.drift_preset = sim::reintegration_drift(SkidSteer<S>(preset, lim), test);
  out.drift_diff = sim::reintegration_drift(SkidSteer<S>(IcrParams<S>::differential(track), lim), test);
  return out;
}

/// The scenario with the controller told `told`.
sim::Scenario<SkidSteer<S>> told(sim::Scenario<SkidSteer<S>> sc, const IcrParams<S>& p) {
  sc.nominal = SkidSteer<S>(p, sc.nominal.limits());
  return sc;
}

template <class Model>
void add(sim::Comparison& cmp, const Options& opt, const std::string& label, sim::Scenario<Model> sc,
         std::vector<sim::ControllerEntry<Model>> ctrls, std::vector<double> speeds, std::vector<double> quick,
         const std::string& vehicle, const sim::Ground& ground) {
  if (!opt.wanted(label)) return;
  std::fprintf(stderr, "running %s ...\n", label.c_str());
  sim::Experiment<Model> ex{std::move(sc), std::move(ctrls), opt.quick ? quick : speeds, label};
  const std::string file = sim::vehicle_file(vehicle);
  cmp.run(ex, [&](const sim::Scenario<Model>& s) { return sim::physics_plant(s, file, ground); });
}

/// The chapter 5 laws of the registry: the proposed system (LocalPlanner +
/// HBZ), the dynamic window approach and the potential field.
std::vector<sim::ControllerEntry<SkidSteer<S>>> obstacle_controllers() {
  std::vector<sim::ControllerEntry<SkidSteer<S>>> out;
  for (auto& e : more_controllers<SkidSteer<S>>()) {
    if (e.name == "LocalPlanner + HBZ" || e.name == "Dwa" || e.name == "PotentialField") out.push_back(e);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  pathctl_examples::print_build_note();
  Options opt;
  opt.out = "physics";
  if (const int rc = parse_comparison_options(argc, argv, opt); rc >= 0) return rc;
  namespace sc = sim::scenarios;
  using I = IcrParams<S>;

  // 1. Identification, the cases in parallel on the machine's cores.
  struct Case {
    std::string vehicle;
    sim::Scenario<SkidSteer<S>> scenario;
    sim::Terrain terrain;
    I preset;
    double track, v;
  };
  std::vector<Case> cases = {
      {"summit_xl", sc::reference<S>(), sim::Terrain::grass(), I::grass(), 0.47, 1.5},
      {"summit_xl", sc::reference<S>(), sim::Terrain::gravel(), I::gravel(), 0.47, 1.5},
      {"summit_xl", sc::reference<S>(), sim::Terrain::vinyl(), I::vinyl(), 0.47, 1.5},
      {"summit_xl", sc::reference<S>(), sim::Terrain::ice(), I::grass(), 0.47, 1.5},
      {"rmp440", sc::rmp440<S>(false), sim::Terrain::grass(), I::rmp440(), 0.72, 2.5},
  };
  std::vector<Identified> ids(cases.size());
  // The identified experiments need it: never fall back to the preset silently.
  const bool identification = opt.wanted("identification") || opt.wanted("physics_reference_grass_identified") ||
                              opt.wanted("physics_reference_gravel_identified") ||
                              opt.wanted("physics_rmp440_oval_identified");
  if (identification) {
    std::fprintf(stderr, "running the identification (%zu cases) ...\n", cases.size());
    sim::parallel_for(cases.size(), 0, [&](std::size_t i) {
      const Case& c = cases[i];
      ids[i] = identify(c.vehicle, c.scenario, c.terrain, c.preset, c.track, c.v);
    });
    std::printf("== ICR identification on physics logs (3-minute calibration manoeuvre, fit_icr) ==\n");
    std::printf("%-10s %-7s %8s %8s %8s %7s %7s %8s %9s %9s %9s\n", "vehicle", "terrain", "x_icr", "y_icr_l",
                "y_icr_r", "alpha_l", "alpha_r", "rms [m]", "drift fit", "preset", "diff");
    for (const auto& r : ids) {
      if (!r.ok) {
        std::printf("%-10s %-7s identification failed: %s\n", r.vehicle.c_str(), r.terrain.c_str(), r.message.c_str());
        continue;
      }
      const auto& q = r.fit.params;
      std::printf("%-10s %-7s %8.3f %8.3f %8.3f %7.3f %7.3f %8.3f %9.3f %9.3f %9.3f\n", r.vehicle.c_str(),
                  r.terrain.c_str(), q.x_icr, q.y_icr_l, q.y_icr_r, q.alpha_l, q.alpha_r, r.fit.rms_position,
                  r.drift_fit, r.drift_preset, r.drift_diff);
    }
    std::printf("(drift: mean end-point error [m] of 10 s re-integrations of a held-out 52 s drive from its logged\n"
                " tread speeds: the fitted model, the thesis's preset for the terrain (grass for ice), and a\n"
                " differential drive with the wheel track)\n\n");
  }
  // A failed identification is printed above; its experiment is then told
  // the preset, and its label says so.
  auto fitted = [&](std::size_t i, const I& fallback) { return ids[i].ok ? ids[i].fit.params : fallback; };
  auto ident_label = [&](std::size_t i, std::string label) {
    return ids[i].ok ? label : label + "_FIT_FAILED_preset";
  };

  // 2. The chapter 4 comparison, told the preset and the identified parameters.
  sim::Comparison cmp(opt.out, opt.traces);
  cmp.set_threads(0);  // the machine's cores (the rows keep their order)
  const std::vector<double> summit = {0.5, 1.0, 1.5, 2.0, 2.5}, summit_q = {1.0, 2.0};
  add(cmp, opt, "physics_reference_grass_preset", sc::reference<S>(), skid_steer_controllers(), summit, summit_q,
      "summit_xl", ground_of(sim::Terrain::grass()));
  add(cmp, opt, ident_label(0, "physics_reference_grass_identified"), told(sc::reference<S>(), fitted(0, I::grass())),
      skid_steer_controllers(), summit, summit_q, "summit_xl", ground_of(sim::Terrain::grass()));
  add(cmp, opt, "physics_reference_gravel_preset", sc::reference<S>(I::gravel(), I::gravel()),
      skid_steer_controllers(), summit, summit_q, "summit_xl", ground_of(sim::Terrain::gravel()));
  add(cmp, opt, ident_label(1, "physics_reference_gravel_identified"), told(sc::reference<S>(), fitted(1, I::gravel())),
      skid_steer_controllers(), summit, summit_q, "summit_xl", ground_of(sim::Terrain::gravel()));
  const std::vector<double> rmp = {1.0, 2.0, 3.0, 3.5, 6.0, 8.0}, rmp_q = {2.0, 6.0};
  add(cmp, opt, "physics_rmp440_oval_preset", sc::rmp440<S>(false), skid_steer_controllers(), rmp, rmp_q, "rmp440",
      ground_of(sim::Terrain::grass()));
  add(cmp, opt, ident_label(4, "physics_rmp440_oval_identified"), told(sc::rmp440<S>(false), fitted(4, I::rmp440())),
      skid_steer_controllers(), rmp, rmp_q, "rmp440", ground_of(sim::Terrain::grass()));

  // A terrain change along the route in one run: the reference lemniscate
  // with its right lobe (x > 0) on ice, each lap grass -> ice -> grass; the
  // laws told the grass preset.
  sim::Ground to_ice = ground_of(sim::Terrain::grass());
  to_ice.strips.push_back({0.0, sim::Terrain::ice()});
  add(cmp, opt, "physics_grass_to_ice", sc::reference<S>(), skid_steer_controllers(), {0.5, 1.0, 1.5}, {1.0},
      "summit_xl", to_ice);

  // 3. The chapter 6 U-curve on the physics car (vinyl: the lab floor) and
  // the chapter 5 obstacle oval on the physics Summit XL on grass.
  add(cmp, opt, "physics_u_curve_car", sc::u_curve(sim::robots::gloin<Bicycle<S>>(),
                                                   sim::robots::gloin_footprint<S>(true)),
      bicycle_controllers(), {0.4, 0.6, 0.8}, {0.6}, "car", ground_of(sim::Terrain::vinyl()));
  add(cmp, opt, "physics_chapter5_oval", sc::chapter5_oval<S>(), obstacle_controllers(), {1.0, 2.5}, {2.5},
      "summit_xl", ground_of(sim::Terrain::grass()));

  cmp.print_tables(stdout);
  for (const auto& f : cmp.write_pictures()) std::fprintf(stderr, "wrote %s\n", f.c_str());
  return 0;
}
