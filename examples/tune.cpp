// SPDX-License-Identifier: MIT
// pathctl_tune: one tuner, applied the same way to every skid-steer law of
// the comparison, per robot (issue 17). Robots: the Summit XL on grass and
// the Segway RMP 440, each under the reference conditions (50 Hz,
// one-period delay, tread lag 0.15 s, yaw-rate limit 1.5 rad/s). Every law
// is tuned by tune::tune with the same objective (mean |e| + 0.25 max |e|,
// mean over the cases), the same smoothness limits (mean yaw-rate step
// <= 0.1 rad/s per period, <= 5 % of the periods at the limit), the same
// budget and seed, on the same tuning paths, which are disjoint from the
// evaluation paths (the docs' comparison scenarios):
//   Summit XL  tuning: an oval (straights 6 m, radius 2.5 m, 2 laps), a
//              sine (amplitude 1.5 m, wavelength 16 m, 48 m), a rounded
//              rectangle (12 m x 6 m, corners 2 m); at 0.5, 1.5, 2.5 m/s.
//              evaluation: the reference lemniscate (5 x 22.15 m) and the
//              159.83 m field; at 0.5, 1.0, 1.5, 2.0, 2.5 m/s.
//   RMP 440    tuning: an oval (straights 10 m, radius 4 m, 2 laps), a sine
//              (amplitude 2.5 m, wavelength 30 m, 90 m), a rounded
//              rectangle (20 m x 10 m, corners 3 m); at 0.5, 1.5, 3.0 m/s.
//              evaluation: the 98.65 m oval and lemniscate; at 0.5, 1.0,
//              1.5, 2.0, 3.0 m/s.
// Every tuning radius lets the top tuning speed turn within the yaw-rate
// limit, so the smoothness limits can be met. Prints, per robot and law,
// the published defaults and the tuned gains with their figures on the
// evaluation set, the evaluations used and the wall time; a gain that
// ended on a bound of its range is marked "(bound)". With both robots, a
// transfer table follows: each robot's tuned gains on the other robot's
// evaluation set.
//
// Usage: pathctl_tune [--robot summit|rmp440|both] [--budget N] [--seed N] [--threads N]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/sim.hpp"
#include "pathctl/tune/laws.hpp"
#include "pathctl/tune/tune.hpp"

using namespace pathctl;
using Skid = SkidSteer<double>;

namespace {

std::vector<tune::Case<Skid>> cases(const std::vector<sim::Scenario<Skid>>& scenarios,
                                    const std::vector<double>& speeds) {
  std::vector<tune::Case<Skid>> out;
  for (const auto& sc : scenarios) {
    for (double v : speeds) out.push_back({sc, v});
  }
  return out;
}

std::string gains_text(const tune::Law<Skid>& law, const std::vector<double>& x) {
  std::string s;
  char buf[64];
  for (std::size_t i = 0; i < x.size(); ++i) {
    const tune::Gain& g = law.gains[i];
    // On a bound: within 1 % of the range (in the searched scale) of it.
    const double u = g.log_scale ? std::log(x[i] / g.lo) / std::log(g.hi / g.lo) : (x[i] - g.lo) / (g.hi - g.lo);
    std::snprintf(buf, sizeof buf, "%s%s %.3g%s", i ? ", " : "", g.name.c_str(), x[i],
                  u < 0.01 || u > 0.99 ? " (bound)" : "");
    s += buf;
  }
  return s;
}

bool parse_int(const char* text, long lo, long& out) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < lo) return false;
  out = v;
  return true;
}


struct Robot {
  std::string name;
  std::vector<tune::Case<Skid>> tuning, evaluation;
};

sim::Scenario<Skid> with_path(sim::Scenario<Skid> base, const char* name, Polyline<double> path) {
  base.name = name;
  base.lap_length = 0;
  const auto a = path.front();
  base.start = {a.x, a.y, a.theta};
  base.route = {std::move(path)};
  return base;
}

Robot summit() {
  const auto base = sim::scenarios::reference<double>();
  return {"Summit XL on grass",
          cases({with_path(base, "oval", shapes::oval<double>(6.0, 2.5, 2).value()),
                 with_path(base, "sine", shapes::sine<double>(1.5, 16.0, 48.0).value()),
                 with_path(base, "rectangle", shapes::rounded_rectangle<double>(12.0, 6.0, 2.0, 1).value())},
                {0.5, 1.5, 2.5}),
          cases({sim::scenarios::reference<double>(), sim::scenarios::summit_field<double>()},
                {0.5, 1.0, 1.5, 2.0, 2.5})};
}

Robot rmp440() {
  const auto base = sim::scenarios::rmp440<double>(false);
  return {"Segway RMP 440",
          cases({with_path(base, "oval", shapes::oval<double>(10.0, 4.0, 2).value()),
                 with_path(base, "sine", shapes::sine<double>(2.5, 30.0, 90.0).value()),
                 with_path(base, "rectangle", shapes::rounded_rectangle<double>(20.0, 10.0, 3.0, 1).value())},
                {0.5, 1.5, 3.0}),
          cases({sim::scenarios::rmp440<double>(false), sim::scenarios::rmp440<double>(true)},
                {0.5, 1.0, 1.5, 2.0, 3.0})};
}

std::vector<tune::Law<Skid>> laws() {
  return {tune::laws::hbz(true), tune::laws::hbz(false), tune::laws::slpinl<Skid>(),
          tune::laws::pbr(false), tune::laws::pbr(true), tune::laws::pure_pursuit<Skid>()};
}

void print_figures(const char* set, const tune::Evaluation& e) {
  std::printf("%s %.3f / %.3f | %d/%d | %d/%d", set, e.mean_abs_error, e.max_abs_error, e.completed, e.runs,
              e.smooth, e.runs);
}

}  // namespace

int main(int argc, char** argv) {
  tune::Options opt;
  opt.max_evaluations = 150;
  std::string which = "both";
  for (int i = 1; i < argc; ++i) {
    long v = 0;
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--robot") && has_value &&
        (!std::strcmp(argv[i + 1], "summit") || !std::strcmp(argv[i + 1], "rmp440") ||
         !std::strcmp(argv[i + 1], "both"))) {
      which = argv[++i];
    } else if (!std::strcmp(argv[i], "--budget") && has_value && parse_int(argv[i + 1], 2, v)) {
      opt.max_evaluations = int(v);
      ++i;
    } else if (!std::strcmp(argv[i], "--seed") && has_value && parse_int(argv[i + 1], 0, v)) {
      opt.seed = unsigned(v);
      ++i;
    } else if (!std::strcmp(argv[i], "--threads") && has_value && parse_int(argv[i + 1], 0, v)) {
      opt.threads = unsigned(v);
      ++i;
    } else {
      std::fprintf(stderr,
                   "usage: %s [--robot summit|rmp440|both] [--budget N >= 2] [--seed N] [--threads N (0: all "
                   "cores)]\n",
                   argv[0]);
      return 2;
    }
  }
  std::vector<Robot> robots;
  if (which != "rmp440") robots.push_back(summit());
  if (which != "summit") robots.push_back(rmp440());
  const tune::Objective obj;
  const auto all = laws();
  std::printf("pathctl_tune: budget %d evaluations per law and robot, seed %u; objective mean|e| + %.2g max|e|, "
              "smoothness: mean yaw-rate step <= %.2g rad/s, <= %.0f %% of periods at the limit\n",
              opt.max_evaluations, opt.seed, obj.max_error_weight, obj.max_mean_yaw_step, 100 * obj.max_saturated);
  // tuned[r][l]: the gains of law l tuned on robot r.
  std::vector<std::vector<std::vector<double>>> tuned(robots.size());
  double total = 0;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const Robot& rb = robots[r];
    std::printf("\n**%s**: tuning %zu runs per evaluation (oval, sine, rectangle), evaluation %zu runs\n\n",
                rb.name.c_str(), rb.tuning.size(), rb.evaluation.size());
    std::printf("| law | gains | tuning J [m] | evaluation mean / max \\|e\\| [m] | completed | smooth | "
                "evaluations | wall [s] |\n|---|---|---|---|---|---|---|---|\n");
    for (const auto& law : all) {
      const tune::Result res = tune::tune(law, rb.tuning, obj, opt);
      if (!res.ok()) {
        std::fprintf(stderr, "%s: %s\n", law.name.c_str(), res.message.c_str());
        return 1;
      }
      total += res.wall_seconds;
      tuned[r].push_back(res.gains);
      const tune::Evaluation d = tune::evaluate(law, res.defaults, rb.evaluation, obj, opt.threads);
      const tune::Evaluation t = tune::evaluate(law, res.gains, rb.evaluation, obj, opt.threads);
      std::printf("| %s, defaults | %s | %.3f |", law.name.c_str(), gains_text(law, res.defaults).c_str(),
                  res.at_defaults.cost);
      print_figures("", d);
      std::printf(" | | |\n| %s, tuned | %s | %.3f |", law.name.c_str(), gains_text(law, res.gains).c_str(),
                  res.best.cost);
      print_figures("", t);
      std::printf(" | %d | %.1f |\n", res.evaluations, res.wall_seconds);
      std::fflush(stdout);
    }
  }
  if (robots.size() == 2) {
    std::printf("\n**Transfer**: gains tuned on one robot, evaluated on the other's evaluation set\n\n");
    std::printf("| law | tuned on | evaluated on | mean / max \\|e\\| [m] | completed | smooth | own tuning there: "
                "mean / max \\|e\\| [m] |\n|---|---|---|---|---|---|---|\n");
    for (std::size_t l = 0; l < all.size(); ++l) {
      for (std::size_t r = 0; r < 2; ++r) {
        const Robot& on = robots[1 - r];
        const tune::Evaluation moved = tune::evaluate(all[l], tuned[r][l], on.evaluation, obj, opt.threads);
        const tune::Evaluation own = tune::evaluate(all[l], tuned[1 - r][l], on.evaluation, obj, opt.threads);
        std::printf("| %s | %s | %s |", all[l].name.c_str(), robots[r].name.c_str(), on.name.c_str());
        print_figures("", moved);
        std::printf(" | %.3f / %.3f |\n", own.mean_abs_error, own.max_abs_error);
      }
    }
  }
  std::printf("\ntuning wall time, all laws and robots: %.1f s\n", total);
  return 0;
}
