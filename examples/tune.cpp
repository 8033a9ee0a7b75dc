// SPDX-License-Identifier: MIT
// pathctl_tune: one tuner, applied the same way to every law of the
// comparison, per robot (issue 17). Robots: the Summit XL on grass and the
// Segway RMP 440, each under the reference conditions (50 Hz, one-period
// delay, tread lag 0.15 s, yaw-rate limit 1.5 rad/s), and the Ackermann
// Gloin under the car-like comparison's conditions. Every law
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
//   Gloin      (Ackermann, minimum radius 0.81 m; PurePursuit, Stanley,
//              InputScaling, AckermannPid, OrthExp) tuning: an oval
//              (straights 3 m, radius 1.5 m, 2 laps) and a sine (0.8 m,
//              8 m, 24 m) with the lemniscate's actuators, a rounded
//              rectangle (6 m x 3 m, corners 1.2 m) with the U-curve's
//              slow ones; at 0.4, 0.8 m/s. evaluation: the U-curve, the
//              lemniscate (1 lap) and the sine of docs/car-like.md; at
//              0.4, 0.6, 0.8 m/s.
// Every tuning radius lets the top tuning speed turn within the yaw-rate
// limit, so the smoothness limits can be met. Prints, per robot and law,
// the published defaults and the tuned gains with their figures on the
// evaluation set, the evaluations used and the wall time; a gain that
// ended on a bound of its range is marked "(bound)". With both robots, a
// transfer table follows: each skid-steered robot's tuned gains on the
// other's evaluation set.
//
// Usage: pathctl_tune [--robot summit|rmp440|skid|gloin|all] [--budget N] [--seed N] [--threads N]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "build_note.hpp"
#include "pathctl/pathctl.hpp"
#include "pathctl/sim/sim.hpp"
#include "pathctl/tune/laws.hpp"
#include "pathctl/tune/tune.hpp"

using namespace pathctl;
using Skid = SkidSteer<double>;
using Car = Bicycle<double>;

namespace {

template <class Model>
std::vector<tune::Case<Model>> cases(const std::vector<sim::Scenario<Model>>& scenarios,
                                     const std::vector<double>& speeds) {
  std::vector<tune::Case<Model>> out;
  for (const auto& sc : scenarios) {
    for (double v : speeds) out.push_back({sc, v});
  }
  return out;
}

template <class Model>
std::string gains_text(const tune::Law<Model>& law, const std::vector<double>& x) {
  std::string s;
  char buf[64];
  for (std::size_t i = 0; i < x.size(); ++i) {
    const tune::Gain& g = law.gains[i];
    // On a bound: within 1 % of the range (in the searched scale) of it.
    const double u = g.unit(x[i]);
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

template <class Model>
struct Robot {
  std::string name;
  std::vector<tune::Case<Model>> tuning, evaluation;
};

// `base` (robot, plant, limits) on `path` alone: no obstacles, starting on
// the path's first point.
template <class Model>
sim::Scenario<Model> with_path(sim::Scenario<Model> base, const char* name, Polyline<double> path) {
  base.name = name;
  base.lap_length = 0;
  base.obstacles.clear();
  const auto a = path.front();
  base.start = {a.x, a.y, a.theta};
  base.route = {std::move(path)};
  return base;
}

Robot<Skid> summit() {
  const auto base = sim::scenarios::reference<double>();
  return {"Summit XL on grass",
          cases<Skid>({with_path(base, "oval", shapes::oval<double>(6.0, 2.5, 2).value()),
                       with_path(base, "sine", shapes::sine<double>(1.5, 16.0, 48.0).value()),
                       with_path(base, "rectangle", shapes::rounded_rectangle<double>(12.0, 6.0, 2.0, 1).value())},
                      {0.5, 1.5, 2.5}),
          cases<Skid>({sim::scenarios::reference<double>(), sim::scenarios::summit_field<double>()},
                      {0.5, 1.0, 1.5, 2.0, 2.5})};
}

Robot<Skid> rmp440() {
  const auto base = sim::scenarios::rmp440<double>(false);
  return {"Segway RMP 440",
          cases<Skid>({with_path(base, "oval", shapes::oval<double>(10.0, 4.0, 2).value()),
                       with_path(base, "sine", shapes::sine<double>(2.5, 30.0, 90.0).value()),
                       with_path(base, "rectangle", shapes::rounded_rectangle<double>(20.0, 10.0, 3.0, 1).value())},
                      {0.5, 1.5, 3.0}),
          cases<Skid>({sim::scenarios::rmp440<double>(false), sim::scenarios::rmp440<double>(true)},
                      {0.5, 1.0, 1.5, 2.0, 3.0})};
}

// Gloin with Ackermann steering (minimum radius 0.81 m). Tuning on both
// actuator sets of the evaluation scenarios: the lemniscate/sine one (lag
// 0.1 s, one-period delay) and the U-curve's slow one (lag 0.3 s, steering
// rate 0.8 rad/s, two-period delay).
Robot<Car> gloin() {
  namespace sc = sim::scenarios;
  const auto car = sim::robots::gloin<Car>();
  const auto fp = sim::robots::gloin_footprint<double>(true);
  const auto quick = sc::lemniscate(car, fp, 1), slow = sc::u_curve(car, fp);
  return {"Gloin, Ackermann",
          cases<Car>({with_path(quick, "oval", shapes::oval<double>(3.0, 1.5, 2).value()),
                      with_path(quick, "sine", shapes::sine<double>(0.8, 8.0, 24.0).value()),
                      with_path(slow, "rectangle", shapes::rounded_rectangle<double>(6.0, 3.0, 1.2, 1).value())},
                     {0.4, 0.8}),
          cases<Car>({sc::u_curve(car, fp), sc::lemniscate(car, fp, 1), sc::sine(car, fp)}, {0.4, 0.6, 0.8})};
}

void print_figures(const tune::Evaluation& e) {
  std::printf(" %.3f / %.3f | %d/%d | %d/%d", e.mean_abs_error, e.max_abs_error, e.completed, e.runs, e.smooth,
              e.runs);
}

// Tunes every law of `laws` for `rb`, prints the robot's table and returns
// the tuned gains (in the order of `laws`); 0 on a tuner error.
template <class Model>
bool tune_robot(const Robot<Model>& rb, const std::vector<tune::Law<Model>>& laws, const tune::Objective& obj,
                const tune::Options& opt, std::vector<std::vector<double>>& tuned, double& total) {
  std::printf("\n**%s**: tuning %zu runs per evaluation (oval, sine, rectangle), evaluation %zu runs\n\n",
              rb.name.c_str(), rb.tuning.size(), rb.evaluation.size());
  std::printf("| law | gains | tuning J [m] | evaluation mean / max \\|e\\| [m] | completed | smooth | "
              "evaluations | wall [s] |\n|---|---|---|---|---|---|---|---|\n");
  for (const auto& law : laws) {
    const tune::Result res = tune::tune(law, rb.tuning, obj, opt);
    if (!res.ok()) {
      std::fprintf(stderr, "%s: %s\n", law.name.c_str(), res.message.c_str());
      return false;
    }
    total += res.wall_seconds;
    tuned.push_back(res.gains);
    const tune::Evaluation d = tune::evaluate(law, res.defaults, rb.evaluation, obj, opt.threads);
    const tune::Evaluation t = tune::evaluate(law, res.gains, rb.evaluation, obj, opt.threads);
    std::printf("| %s, defaults | %s | %.3f |", law.name.c_str(), gains_text(law, res.defaults).c_str(),
                res.at_defaults.cost);
    print_figures(d);
    std::printf(" | | |\n| %s, tuned | %s | %.3f |", law.name.c_str(), gains_text(law, res.gains).c_str(),
                res.best.cost);
    print_figures(t);
    std::printf(" | %d | %.1f |\n", res.evaluations, res.wall_seconds);
    std::fflush(stdout);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  pathctl_examples::print_build_note();
  tune::Options opt;
  opt.max_evaluations = 150;
  std::string which = "all";
  for (int i = 1; i < argc; ++i) {
    long v = 0;
    const bool has_value = i + 1 < argc;
    const std::string arg = argv[i], next = has_value ? argv[i + 1] : "";
    if (arg == "--robot" && (next == "summit" || next == "rmp440" || next == "gloin" || next == "skid" ||
                             next == "all")) {
      which = next;
      ++i;
    } else if (arg == "--budget" && has_value && parse_int(argv[i + 1], 2, v)) {
      opt.max_evaluations = int(v);
      ++i;
    } else if (arg == "--seed" && has_value && parse_int(argv[i + 1], 0, v)) {
      opt.seed = unsigned(v);
      ++i;
    } else if (arg == "--threads" && has_value && parse_int(argv[i + 1], 0, v)) {
      opt.threads = unsigned(v);
      ++i;
    } else {
      std::fprintf(stderr,
                   "usage: %s [--robot summit|rmp440|skid|gloin|all] [--budget N >= 2] [--seed N] [--threads N "
                   "(0: all cores)]\n",
                   argv[0]);
      return 2;
    }
  }
  const tune::Objective obj;
  std::printf("pathctl_tune: budget %d evaluations per law and robot, seed %u; objective mean|e| + %.2g max|e|, "
              "smoothness: mean yaw-rate step <= %.2g rad/s, <= %.0f %% of periods at the limit\n",
              opt.max_evaluations, opt.seed, obj.max_error_weight, obj.max_mean_yaw_step, 100 * obj.max_saturated);
  double total = 0;
  std::vector<Robot<Skid>> skid;
  if (which == "summit" || which == "skid" || which == "all") skid.push_back(summit());
  if (which == "rmp440" || which == "skid" || which == "all") skid.push_back(rmp440());
  const std::vector<tune::Law<Skid>> skid_laws = {tune::laws::hbz(true),      tune::laws::hbz(false),
                                                  tune::laws::slpinl<Skid>(), tune::laws::pbr(false),
                                                  tune::laws::pbr(true),      tune::laws::pure_pursuit<Skid>()};
  // tuned[r][l]: the gains of law l tuned on skid-steered robot r.
  std::vector<std::vector<std::vector<double>>> tuned(skid.size());
  for (std::size_t r = 0; r < skid.size(); ++r) {
    if (!tune_robot(skid[r], skid_laws, obj, opt, tuned[r], total)) return 1;
  }
  if (skid.size() == 2) {
    std::printf("\n**Transfer**: gains tuned on one robot, evaluated on the other's evaluation set\n\n");
    std::printf("| law | tuned on | evaluated on | mean / max \\|e\\| [m] | completed | smooth | own tuning there: "
                "mean / max \\|e\\| [m] |\n|---|---|---|---|---|---|---|\n");
    for (std::size_t l = 0; l < skid_laws.size(); ++l) {
      for (std::size_t r = 0; r < 2; ++r) {
        const Robot<Skid>& on = skid[1 - r];
        const tune::Evaluation moved = tune::evaluate(skid_laws[l], tuned[r][l], on.evaluation, obj, opt.threads);
        const tune::Evaluation own = tune::evaluate(skid_laws[l], tuned[1 - r][l], on.evaluation, obj, opt.threads);
        std::printf("| %s | %s | %s |", skid_laws[l].name.c_str(), skid[r].name.c_str(), on.name.c_str());
        print_figures(moved);
        std::printf(" | %.3f / %.3f |\n", own.mean_abs_error, own.max_abs_error);
      }
    }
  }
  if (which == "gloin" || which == "all") {
    const std::vector<tune::Law<Car>> car_laws = {tune::laws::pure_pursuit<Car>(), tune::laws::stanley<Car>(),
                                                  tune::laws::input_scaling<Car>(), tune::laws::ackermann_pid<Car>(),
                                                  tune::laws::orth_exp<Car>()};
    std::vector<std::vector<double>> car_tuned;
    if (!tune_robot(gloin(), car_laws, obj, opt, car_tuned, total)) return 1;
  }
  std::printf("\ntuning wall time, all laws and robots: %.1f s\n", total);
  return 0;
}
