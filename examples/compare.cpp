// SPDX-License-Identifier: MIT
// pathctl_compare: run controllers over the thesis's scenarios and a sweep
// of commanded speeds; print tables in the form of the thesis's Tables 3.1-3.3
// and 4.1-4.2, write traces (CSV) and pictures (SVG).
//
//   pathctl_compare [--out DIR] [--traces] [--quick] [--only SUBSTRING]...
//
// --quick runs fewer speeds; --only keeps experiments whose name contains
// the substring (repeatable). Without options the full default comparison runs.
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "comparison_cli.hpp"
#include "controllers.hpp"

using namespace pathctl;
using namespace pathctl_examples;

namespace {

using Options = ComparisonOptions;

template <class Model>
void add(sim::Comparison& cmp, const Options& opt, sim::Scenario<Model> sc,
         std::vector<sim::ControllerEntry<Model>> ctrls, std::vector<double> speeds,
         std::vector<double> quick_speeds, std::string label = "") {
  sim::Experiment<Model> ex{std::move(sc), std::move(ctrls), opt.quick ? quick_speeds : speeds, std::move(label)};
  const std::string name = ex.label.empty() ? ex.scenario.name : ex.label;
  if (!opt.wanted(name)) return;
  std::fprintf(stderr, "running %s ...\n", name.c_str());
  cmp.run(ex);
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (const int rc = parse_comparison_options(argc, argv, opt); rc >= 0) return rc;
  const auto t0 = std::chrono::steady_clock::now();
  namespace sc = sim::scenarios;
  namespace rb = sim::robots;
  using I = IcrParams<double>;
  sim::Comparison cmp(opt.out, opt.traces);
  cmp.set_threads(0);  // the machine's cores (the rows keep their order)
  const std::vector<double> summit = {0.5, 1.0, 1.5, 2.0, 2.5}, summit_q = {1.0, 2.5};
  add(cmp, opt, sc::reference<double>(), skid_steer_controllers(), summit, summit_q, "reference_grass");
  add(cmp, opt, sc::summit_field<double>(), skid_steer_controllers(), summit, summit_q, "summit_field_grass");
  // The same two scenarios with the gains the tuner found for the Summit XL
  // on other paths (pathctl_tune, docs/tuning.md).
  add(cmp, opt, sc::reference<double>(), skid_steer_tuned_controllers(), summit, summit_q, "reference_grass_tuned");
  add(cmp, opt, sc::summit_field<double>(), skid_steer_tuned_controllers(), summit, summit_q,
      "summit_field_grass_tuned");
  add(cmp, opt, sc::summit_lemniscate<double>(I::vinyl(), I::vinyl()), skid_steer_controllers(), summit, summit_q,
      "summit_lemniscate_vinyl");
  add(cmp, opt, sc::summit_lemniscate<double>(I::macadam(), I::macadam(), true), skid_steer_controllers(), summit,
      summit_q, "summit_lemniscate_macadam_jump");
  add(cmp, opt, sc::reference<double>(I::vinyl(), I::grass()), skid_steer_controllers(), summit, summit_q,
      "mismatch_grass_params_on_vinyl");
  const std::vector<double> rmp = {0.5, 1.0, 1.5, 2.0, 3.0}, rmp_q = {1.0, 3.0};
  add(cmp, opt, sc::rmp440<double>(false), skid_steer_controllers(), rmp, rmp_q);
  add(cmp, opt, sc::rmp440<double>(true), skid_steer_controllers(), rmp, rmp_q);
  add(cmp, opt, sc::rmp440<double>(false), skid_steer_tuned_controllers(), rmp, rmp_q, "rmp440_oval_tuned");
  add(cmp, opt, sc::rmp440<double>(true), skid_steer_tuned_controllers(), rmp, rmp_q, "rmp440_lemniscate_tuned");
  // Commanded faster than feasible (Figure 4.26): 3.5 against 6 m/s.
  add(cmp, opt, sc::rmp440<double>(true), skid_steer_controllers(), {3.5, 6.0}, {3.5, 6.0},
      "rmp440_faster_than_feasible");
  add(cmp, opt, sc::rmp440_large<double>(), skid_steer_controllers(), {2.0, 3.5, 6.0}, {3.5, 6.0});
  // The same three with the gains pathctl_tune found for the robot (issue 17), and Table 4.2's
  // mismatch and the macadam jump with the Summit XL's tuned gains.
  add(cmp, opt, sc::rmp440<double>(true), skid_steer_tuned_controllers(), {3.5, 6.0}, {3.5, 6.0},
      "rmp440_faster_than_feasible_tuned");
  add(cmp, opt, sc::rmp440_large<double>(), skid_steer_tuned_controllers(), {2.0, 3.5, 6.0}, {3.5, 6.0},
      "rmp440_large_tuned");
  add(cmp, opt, sc::reference<double>(I::vinyl(), I::grass()), skid_steer_tuned_controllers(), summit, summit_q,
      "mismatch_grass_params_on_vinyl_tuned");
  add(cmp, opt, sc::summit_lemniscate<double>(I::macadam(), I::macadam(), true), skid_steer_tuned_controllers(),
      summit, summit_q, "summit_lemniscate_macadam_jump_tuned");
  // Table 4.2: HBZ on vinyl told grass, vinyl or macadam ICR parameters, 2 m/s.
  add(cmp, opt, sc::summit_lemniscate<double>(I::vinyl(), I::vinyl()),
      std::vector<sim::ControllerEntry<SkidSteer<double>>>{hbz_with_terrain("HBZ grass params", I::grass()),
                                                           hbz_with_terrain("HBZ vinyl params", I::vinyl()),
                                                           hbz_with_terrain("HBZ macadam params", I::macadam())},
      {2.0}, {2.0}, "table_4_2_vinyl");
  const std::vector<double> car = {0.4, 0.6, 0.8}, car_q = {0.6};
  const auto ack = rb::gloin<Bicycle<double>>();
  const auto bis = rb::gloin<BiSteer<double>>();
  add(cmp, opt, sc::u_curve(ack, rb::gloin_footprint<double>(true)), bicycle_controllers(), car, car_q);
  add(cmp, opt, sc::lemniscate(ack, rb::gloin_footprint<double>(true), 1), bicycle_controllers(), car, car_q);
  add(cmp, opt, sc::sine(ack, rb::gloin_footprint<double>(true)), bicycle_controllers(), car, car_q);
  // The Ackermann laws with the gains the tuner found for the Gloin on
  // other paths (pathctl_tune --robot gloin, docs/tuning.md).
  add(cmp, opt, sc::u_curve(ack, rb::gloin_footprint<double>(true)), bicycle_tuned_controllers(), car, car_q,
      "u_curve_bicycle_tuned");
  add(cmp, opt, sc::lemniscate(ack, rb::gloin_footprint<double>(true), 1), bicycle_tuned_controllers(), car, car_q,
      "lemniscate_bicycle_tuned");
  add(cmp, opt, sc::sine(ack, rb::gloin_footprint<double>(true)), bicycle_tuned_controllers(), car, car_q,
      "sine_bicycle_tuned");
  add(cmp, opt, sc::u_curve(bis, rb::gloin_footprint<double>(false)), bi_steer_controllers(), car, car_q);
  add(cmp, opt, sc::lemniscate(bis, rb::gloin_footprint<double>(false), 1), bi_steer_controllers(), car, car_q);
  add(cmp, opt, sc::sine(bis, rb::gloin_footprint<double>(false)), bi_steer_controllers(), car, car_q);
  // The bi-steer laws with the gains the tuner found for the bi-steer Gloin.
  add(cmp, opt, sc::u_curve(bis, rb::gloin_footprint<double>(false)), bi_steer_tuned_controllers(), car, car_q,
      "u_curve_bisteer_tuned");
  add(cmp, opt, sc::lemniscate(bis, rb::gloin_footprint<double>(false), 1), bi_steer_tuned_controllers(), car, car_q,
      "lemniscate_bisteer_tuned");
  add(cmp, opt, sc::sine(bis, rb::gloin_footprint<double>(false)), bi_steer_tuned_controllers(), car, car_q,
      "sine_bisteer_tuned");
  add(cmp, opt, sc::u_curve(rb::arnie<double>(), rb::arnie_footprint<double>()), omni_controllers(), {0.8, 1.3},
      {1.3});
  add(cmp, opt, sc::u_curve(rb::arnie<double>(), rb::arnie_footprint<double>()), omni_tuned_controllers(), {0.8, 1.3},
      {1.3}, "u_curve_omni_tuned");
  const auto lab = presets::lab<Unicycle<double>>();
  add(cmp, opt, sc::lemniscate(lab, Footprint<double>{}), unicycle_controllers(), {0.5, 1.0, 1.5}, {1.0});
  add(cmp, opt, sc::lemniscate(lab, Footprint<double>{}), unicycle_tuned_controllers(), {0.5, 1.0, 1.5}, {1.0},
      "lemniscate_unicycle_tuned");
  add(cmp, opt, sc::sine(lab, Footprint<double>{}), unicycle_controllers(), {0.5, 1.0, 1.5}, {1.0});
  add(cmp, opt, sc::sine(lab, Footprint<double>{}), unicycle_tuned_controllers(), {0.5, 1.0, 1.5}, {1.0},
      "sine_unicycle_tuned");
  cmp.print_tables(stdout);
  const auto files = cmp.write_pictures();
  std::printf("\n%zu pictures written to %s\n", files.size(), opt.out.c_str());
  // On stderr: the wall time differs from run to run, the tables do not.
  std::fprintf(stderr, "pathctl_compare: wall time %.1f s\n",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}
