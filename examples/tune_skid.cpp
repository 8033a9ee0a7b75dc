// SPDX-License-Identifier: MIT
// pathctl_tune_skid: grid-search the gains of SLPINL and PBR on the
// simulated Summit XL (reference conditions plus 1 cm / 0.3 deg localization
// noise, grass, five laps of the 110.77 m lemniscate), twice: tuned at 0.5 m/s only (as a practitioner tuning at low
// speed would) and tuned across 0.5-2.5 m/s (mean over the speeds). A run
// that does not complete, or whose yaw-rate command chatters (mean step
// > 0.1 rad/s) or rides the limit (> 5 % of the time), costs 10 m. Prints both gain sets and their errors;
// docs/skid-steer.md quotes the result and examples/controllers.hpp uses it.
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>

#include "build_note.hpp"
#include "pathctl/pathctl.hpp"
#include "pathctl/sim/sim.hpp"
#include "pathctl/tune/law.hpp"

using namespace pathctl;

namespace {

sim::Scenario<SkidSteer<double>> scenario() {
  return sim::scenarios::summit_lemniscate<double>(IcrParams<double>::grass(), IcrParams<double>::grass());
}

// Smoothness limits a practitioner would impose: in simulation a
// bang-bang yaw rate (high gains riding the rate limit) tracks well, on a
// robot it wears the drivetrain and excites what the model leaves out.
constexpr double kMaxMeanYawStep = 0.1;   // mean |w_k - w_{k-1}| [rad/s per period]
constexpr double kMaxSaturated = 0.05;    // fraction of periods at the yaw-rate limit

template <class Controller>
double cost(const Controller& c, double max_omega) {
  auto sc = scenario();
  auto plant = sc.make_plant().value();
  const auto r = sim::run(c, plant, sc.route, sc.run_config());
  if (!r.metrics.completed) return 10.0;
  const auto [yaw_step, saturated] = tune::yaw_smoothness(r.trace, max_omega);
  if (yaw_step > kMaxMeanYawStep || saturated > kMaxSaturated) return 10.0;
  return r.metrics.mean_abs_error;
}

struct Best {
  double score = std::numeric_limits<double>::max();
  double a = 0, b = 0, c = 0;
};

}  // namespace

int main() {
  pathctl_examples::print_build_note();
  const auto sc = scenario();
  const std::vector<double> speeds = {0.5, 1.0, 1.5, 2.0, 2.5};
  const std::vector<double> grid = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0};
  Best slp_low, slp_all, pbr_low, pbr_all;
  // The cost at 0.5 m/s and the mean over all speeds of the controller
  // that make(v) builds for commanded speed v.
  auto sweep = [&](auto make) {
    double low = 0, all = 0;
    for (double v : speeds) {
      const double e = cost(make(v), sc.max_omega);
      if (v == 0.5) low = e;
      all += e / double(speeds.size());
    }
    return std::pair<double, double>{low, all};
  };
  for (double k1 : grid) {
    for (double k2 : grid) {
      for (double gamma : grid) {
        const auto [low, all] = sweep([&](double v) {
          Slpinl<SkidSteer<double>>::Params p;
          p.k1 = k1;
          p.k2 = k2;
          p.gamma = gamma;
          p.v_max = v;
          p.max_omega = sc.max_omega;
          return Slpinl<SkidSteer<double>>(sc.nominal, p);
        });
        if (low < slp_low.score) slp_low = {low, k1, k2, gamma};
        if (all < slp_all.score) slp_all = {all, k1, k2, gamma};
      }
      const auto [low, all] = sweep([&](double v) {
        Pbr<SkidSteer<double>>::Params p;
        p.k1 = k1;
        p.k2 = k2;
        p.speed = v;
        p.max_omega = sc.max_omega;
        return Pbr<SkidSteer<double>>(sc.nominal, p);
      });
      if (low < pbr_low.score) pbr_low = {low, k1, k2, 0};
      if (all < pbr_all.score) pbr_all = {all, k1, k2, 0};
    }
  }
  std::printf("SLPINL tuned at 0.5 m/s:   k1 %.2f k2 %.2f gamma %.2f (mean |e| %.3f m at 0.5 m/s)\n", slp_low.a,
              slp_low.b, slp_low.c, slp_low.score);
  std::printf("SLPINL tuned 0.5-2.5 m/s:  k1 %.2f k2 %.2f gamma %.2f (mean |e| %.3f m over the speeds)\n", slp_all.a,
              slp_all.b, slp_all.c, slp_all.score);
  std::printf("PBR tuned at 0.5 m/s:      k1 %.2f k2 %.2f (mean |e| %.3f m at 0.5 m/s)\n", pbr_low.a, pbr_low.b,
              pbr_low.score);
  std::printf("PBR tuned 0.5-2.5 m/s:     k1 %.2f k2 %.2f (mean |e| %.3f m over the speeds)\n", pbr_all.a, pbr_all.b,
              pbr_all.score);
  return 0;
}
