// SPDX-License-Identifier: MIT
// pathctl_tune: one tuner, applied the same way to every law of the
// comparison, per robot (issue 17). Robots: the Summit XL on grass and the
// Segway RMP 440, each under the reference conditions (50 Hz, one-period
// delay, tread lag 0.15 s, yaw-rate limit 1.5 rad/s); the Ackermann and the
// bi-steer Gloin under the car-like comparison's conditions; Arnie (omni)
// and the lab differential drive; the Summit XL on gravel, vinyl and
// macadam (the controller told the terrain), and one set for all four
// terrains with the controller told grass (min-max, the robustness
// option). Every law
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
//   bi-steer   the Gloin's paths and speeds with the bi-steer model.
//   Arnie      (omni; OrthExp, PurePursuit) tuning: the Gloin's three paths
//              with the U-curve's actuators (lag 0.15 s, one-period
//              delay), looking at each path's centre; at 0.8, 1.3 m/s.
//              evaluation: the U-curve at 0.8, 1.3 m/s.
//   lab diff.  (differential drive; SLPINL, InputScaling, OrthExp,
//   drive      PurePursuit) tuning: the Gloin's three paths with the
//              lemniscate's actuators; at 0.5, 1.0, 1.5 m/s. evaluation:
//              the lemniscate (2 laps) and the sine; at 0.5, 1.0, 1.5 m/s.
//   obstacles  (LocalPlanner + Hbz, Dwa, PotentialField) the Summit XL at
//              2.5 m/s; tuning: an oval (straights 8 m, r 3 m, 2 laps) and
//              a rounded rectangle (14 m x 8 m, r 2.5 m), three 0.5 m boxes
//              on each; evaluation: the chapter 5 oval; objective with
//              w_v = 1 and no contact allowed.
//   terrains   the Summit XL's tuning and evaluation paths on gravel, vinyl
//              and macadam; the robust set: the grass tuning cases on all
//              four terrains, the worst case scored.
// Every tuning radius lets the top tuning speed turn within the yaw-rate
// limit, so the smoothness limits can be met. Prints, per robot and law,
// the published defaults and the tuned gains with their figures on the
// evaluation set, the evaluations used and the wall time; a gain that
// ended on a bound of its range is marked "(bound)". With both robots, a
// transfer table follows: each skid-steered robot's tuned gains on the
// other's evaluation set.
//
// Usage: pathctl_tune [--robot R[,R...]] [--laws L[,L...]] [--budget N] [--seed N] [--threads N]
//                     [--speed-weight W] [--check] [--out DIR]
//   R: summit, rmp440, skid (both), gloin, bisteer, omni, unicycle, obstacles, terrains, all (the default: every
//      robot);
//      robustness: the robustness table alone, from the pinned sets (no tuning)
//   L: law keys (hbz, hbz_printed, slpinl, pbr, pbr_ff, pure_pursuit, stanley, input_scaling,
//      ackermann_pid, orth_exp); default every law of each robot
//   --speed-weight W: the objective's w_v (default 0: error only; pinned gains are for 0)
//   --check: compare every tuned set with the gains pinned in examples/controllers.hpp
//            (tuned_gains); exit status 1 when one differs
//   --out DIR: write DIR/tuning.svg (evaluations and wall time per law and robot)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "build_note.hpp"
#include "controllers.hpp"
#include "pathctl/pathctl.hpp"
#include "pathctl/sim/sim.hpp"
#include "pathctl/sim/svg.hpp"
#include "pathctl/tune/laws.hpp"
#include "pathctl/tune/tune.hpp"

using namespace pathctl;
using namespace pathctl_examples;
using Skid = SkidSteer<double>;
using Car = Bicycle<double>;
using I = IcrParams<double>;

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

// A gain as the tool prints it (three significant digits).
std::string fmt3(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

template <class Model>
std::string gains_text(const tune::Law<Model>& law, const std::vector<double>& x) {
  std::string s;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const tune::Gain& g = law.gains[i];
    // On a bound: within 1 % of the range (in the searched scale) of it.
    const double u = g.unit(x[i]);
    s += (i ? ", " : "") + g.name + " " + fmt3(x[i]) + (u < 0.01 || u > 0.99 ? " (bound)" : "");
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

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t a = 0;
  while (a <= s.size()) {
    const std::size_t b = s.find(',', a);
    const std::string part = s.substr(a, b == std::string::npos ? std::string::npos : b - a);
    if (!part.empty()) out.push_back(part);
    if (b == std::string::npos) break;
    a = b + 1;
  }
  return out;
}

template <class Model>
struct Robot {
  std::string key, name;
  std::vector<tune::Case<Model>> tuning, evaluation;
  std::string tuning_text;  // the tuning paths, for the table's heading
  bool worst_case{false};   // scored by the worst case (the robustness option)
  double speed_weight{-1};  // the objective's w_v for this robot (< 0: the command line's)
  bool obstacles{false};    // the cases have obstacles: print the runs without a contact
};

// `base` (robot, plant, limits) on `path` alone: no obstacles, starting on
// the path's first point; `centre_look_at`: an omni robot looks at the
// centre of the path's vertices.
template <class Model>
sim::Scenario<Model> with_path(sim::Scenario<Model> base, const char* name, Polyline<double> path,
                               bool centre_look_at = false) {
  base.name = name;
  base.lap_length = 0;
  base.obstacles.clear();
  const auto a = path.front();
  base.start = {a.x, a.y, a.theta};
  if (centre_look_at) {
    Vec2<double> c{0, 0};
    for (Index i = 0; i < path.size(); ++i) c = c + Vec2<double>{path.vertex(i).x, path.vertex(i).y};
    base.look_at = c * (1.0 / double(path.size()));
  }
  base.route = {std::move(path)};
  return base;
}

// The Summit XL's tuning cases with the plant on `plant` and the
// controller told `told`.
std::vector<tune::Case<Skid>> summit_tuning(const I& plant, const I& told) {
  const auto base = sim::scenarios::reference<double>(plant, told);
  return cases<Skid>({with_path(base, "oval", shapes::oval<double>(6.0, 2.5, 2).value()),
                      with_path(base, "sine", shapes::sine<double>(1.5, 16.0, 48.0).value()),
                      with_path(base, "rectangle", shapes::rounded_rectangle<double>(12.0, 6.0, 2.0, 1).value())},
                     {0.5, 1.5, 2.5});
}
std::vector<tune::Case<Skid>> summit_evaluation(const I& plant, const I& told) {
  return cases<Skid>({sim::scenarios::reference<double>(plant, told), sim::scenarios::summit_field<double>(plant, told)},
                     {0.5, 1.0, 1.5, 2.0, 2.5});
}
const char* const kSummitPaths = "oval, sine, rectangle";

Robot<Skid> summit() {
  return {"summit", "Summit XL on grass", summit_tuning(I::grass(), I::grass()),
          summit_evaluation(I::grass(), I::grass()), kSummitPaths};
}

// The Summit XL on `terrain`, the controller told the terrain.
Robot<Skid> summit_on(const char* key, const char* name, const I& terrain) {
  return {key, name, summit_tuning(terrain, terrain), summit_evaluation(terrain, terrain), kSummitPaths};
}

// The terrains of the robustness option, the controller told grass.
struct Terrain {
  const char* name;
  I icr;
};
std::vector<Terrain> terrains() { return {{"grass", I::grass()}, {"gravel", I::gravel()}, {"vinyl", I::vinyl()}, {"macadam", I::macadam()}}; }

// One set for every terrain: the grass tuning cases on each terrain (the
// controller told grass), scored by the worst case.
Robot<Skid> summit_robust() {
  Robot<Skid> r{"summit_robust", "Summit XL, one set for grass, gravel, vinyl and macadam (told grass; worst case)",
                {}, {}, "oval, sine, rectangle on each of the four terrains", true};
  for (const Terrain& t : terrains()) {
    for (auto& c : summit_tuning(t.icr, I::grass())) r.tuning.push_back(c);
    for (auto& c : summit_evaluation(t.icr, I::grass())) r.evaluation.push_back(c);
  }
  return r;
}

Robot<Skid> rmp440() {
  const auto base = sim::scenarios::rmp440<double>(false);
  return {"rmp440", "Segway RMP 440",
          cases<Skid>({with_path(base, "oval", shapes::oval<double>(10.0, 4.0, 2).value()),
                       with_path(base, "sine", shapes::sine<double>(2.5, 30.0, 90.0).value()),
                       with_path(base, "rectangle", shapes::rounded_rectangle<double>(20.0, 10.0, 3.0, 1).value())},
                      {0.5, 1.5, 3.0}),
          cases<Skid>({sim::scenarios::rmp440<double>(false), sim::scenarios::rmp440<double>(true)},
                      {0.5, 1.0, 1.5, 2.0, 3.0}),
          kSummitPaths};
}

// The Gloin (Ackermann or bi-steer). Tuning on both actuator sets of the
// evaluation scenarios: the lemniscate/sine one (lag 0.1 s, one-period
// delay) and the U-curve's slow one (lag 0.3 s, steering rate 0.8 rad/s,
// two-period delay).
template <class Model>
Robot<Model> gloin(const char* key, const char* name, bool rear_axle) {
  namespace sc = sim::scenarios;
  const auto car = sim::robots::gloin<Model>();
  const auto fp = sim::robots::gloin_footprint<double>(rear_axle);
  const auto quick = sc::lemniscate(car, fp, 1), slow = sc::u_curve(car, fp);
  return {key, name,
          cases<Model>({with_path(quick, "oval", shapes::oval<double>(3.0, 1.5, 2).value()),
                        with_path(quick, "sine", shapes::sine<double>(0.8, 8.0, 24.0).value()),
                        with_path(slow, "rectangle", shapes::rounded_rectangle<double>(6.0, 3.0, 1.2, 1).value())},
                       {0.4, 0.8}),
          cases<Model>({sc::u_curve(car, fp), sc::lemniscate(car, fp, 1), sc::sine(car, fp)}, {0.4, 0.6, 0.8}),
          kSummitPaths};
}

// Arnie, omnidirectional, with the U-curve's actuators; it looks at each
// tuning path's centre (on the U-curve: at the box, as in Table 3.1).
Robot<Omni<double>> arnie() {
  namespace sc = sim::scenarios;
  const auto base = sc::u_curve(sim::robots::arnie<double>(), sim::robots::arnie_footprint<double>());
  return {"omni", "Arnie, omnidirectional",
          cases<Omni<double>>({with_path(base, "oval", shapes::oval<double>(3.0, 1.5, 2).value(), true),
                               with_path(base, "sine", shapes::sine<double>(0.8, 8.0, 24.0).value(), true),
                               with_path(base, "rectangle", shapes::rounded_rectangle<double>(6.0, 3.0, 1.2, 1).value(),
                                         true)},
                              {0.8, 1.3}),
          cases<Omni<double>>({base}, {0.8, 1.3}), kSummitPaths};
}

// The lab differential drive with the lemniscate's actuators.
Robot<Unicycle<double>> lab_unicycle() {
  namespace sc = sim::scenarios;
  const auto robot = presets::lab<Unicycle<double>>();
  const auto quick = sc::lemniscate(robot, Footprint<double>{}, 1);
  return {"unicycle", "lab differential drive",
          cases<Unicycle<double>>({with_path(quick, "oval", shapes::oval<double>(3.0, 1.5, 2).value()),
                                   with_path(quick, "sine", shapes::sine<double>(0.8, 8.0, 24.0).value()),
                                   with_path(quick, "rectangle", shapes::rounded_rectangle<double>(6.0, 3.0, 1.2, 1).value())},
                                  {0.5, 1.0, 1.5}),
          cases<Unicycle<double>>({sc::lemniscate(robot, Footprint<double>{}), sc::sine(robot, Footprint<double>{})},
                                  {0.5, 1.0, 1.5}),
          kSummitPaths};
}

// The chapter 5 comparison's robot: the Summit XL under the reference
// conditions at the experiment's 2.5 m/s. Tuning: two courses with boxes
// on the path, disjoint from the chapter 5 oval; evaluation: that oval.
// Objective with w_v = 1 (creeping past a box is not free), the same for
// the three systems.
Robot<Skid> obstacle_course() {
  auto course = [](const char* name, Polyline<double> path, std::vector<double> at) {
    auto sc = with_path(sim::scenarios::reference<double>(), name, std::move(path));
    for (double s : at) {
      const auto q = sc.route.front().at(s);
      sc.obstacles.push_back(sim::Obstacle<double>::box(q.position(), 0.5, 0.5, q.theta));
    }
    sc.max_time = 120;
    return sc;
  };
  Robot<Skid> r{"obstacles", "Summit XL among boxes (chapter 5 class)",
                cases<Skid>({course("oval_boxes", shapes::oval<double>(8.0, 3.0, 2).value(), {4.0, 20.0, 38.0}),
                             course("rectangle_boxes", shapes::rounded_rectangle<double>(14.0, 8.0, 2.5, 1).value(),
                                    {7.0, 21.0, 33.0})},
                            {2.5}),
                cases<Skid>({sim::scenarios::chapter5_oval<double>()}, {2.5}),
                "an oval (straights 8 m, r 3 m, 2 laps) and a rounded rectangle 14 m x 8 m (r 2.5 m), three boxes on "
                "each",
                false, 1.0, true};
  return r;
}

void print_figures(const tune::Evaluation& e, bool contacts = false) {
  std::printf(" %.3f / %.3f | %.2f | %d/%d |", e.mean_abs_error, e.max_abs_error, e.speed_ratio, e.completed, e.runs);
  if (contacts) std::printf(" %d/%d |", e.collision_free, e.runs);
  std::printf(" %d/%d", e.smooth, e.runs);
}

// One law tuned for one robot: what the summary figure and --check use.
struct Record {
  std::string robot, law, law_name;
  int evaluations{0};
  double wall{0};
  std::vector<double> gains;
};

struct Settings {
  tune::Objective obj;
  tune::TuneOptions opt;
  std::vector<std::string> laws;  // empty: every law
  bool check{false};
  int mismatches{0};
  std::vector<Record> records;
  double total{0};

  // The gains tuned for (robot, law) in this run, else the pinned ones.
  std::vector<double> gains_for(const std::string& robot, const std::string& law) const {
    for (const Record& r : records) {
      if (r.robot == robot && r.law == law) return r.gains;
    }
    return tuned_gains(robot, law);
  }

  bool wants(const std::string& key) const {
    if (laws.empty()) return true;
    for (const auto& l : laws) {
      if (l == key) return true;
    }
    return false;
  }
};

// The runs of a set on the tuning cases that break a constraint (not
// completed, outside the smoothness limits, or touching an obstacle): each
// costs Objective::penalty in J.
inline int broken_runs(const tune::Evaluation& e) {
  int n = 0;
  for (const tune::RunFigures& r : e.detail) n += (!r.completed || !r.smooth || r.collisions > 0) ? 1 : 0;
  return n;
}

// Why a tuned set tracks the evaluation paths worse than the defaults
// (issue 40): the tuner never returns a set whose tuning J is worse than the
// defaults' (they are its first point), so either the defaults break a
// constraint on the tuning runs, or the tuned set fits the tuning paths
// better than the evaluation paths.
inline std::string worse_than_defaults(const std::string& law, const tune::TuneResult& res, const tune::Evaluation& d,
                                       const tune::Evaluation& t) {
  char buf[640];
  const int bd = broken_runs(res.at_defaults), bt = broken_runs(res.best);
  if (bd > bt) {
    std::snprintf(buf, sizeof buf,
                  "Note: %s, tuned tracks the evaluation paths worse than its defaults (%.3f against %.3f m mean |e|): "
                  "the defaults break a constraint (completion, smoothness or contact) on %d of the %d tuning runs, "
                  "the tuned set on %d, so the defaults' tuning J is %.3f m against %.3f m.",
                  law.c_str(), t.mean_abs_error, d.mean_abs_error, bd, res.at_defaults.runs, bt, res.at_defaults.cost,
                  res.best.cost);
  } else {
    std::snprintf(buf, sizeof buf,
                  "Note: %s, tuned tracks the evaluation paths worse than its defaults (%.3f against %.3f m mean |e|) "
                  "with a lower tuning J (%.3f against %.3f m) and no more broken tuning runs (%d against %d): the "
                  "tuned set fits the tuning paths better than the evaluation paths.",
                  law.c_str(), t.mean_abs_error, d.mean_abs_error, res.best.cost, res.at_defaults.cost, bt, bd);
  }
  return buf;
}

// Tunes every selected law of the model for `rb`, prints the robot's table
// and returns the tuned gains by law key; false on a tuner error.
template <class Model>
bool tune_robot(const Robot<Model>& rb, Settings& st, std::vector<std::pair<std::string, std::vector<double>>>& tuned,
                const std::vector<KeyedLaw<Model>>& laws = tunable_laws<Model>()) {
  tune::Objective obj = st.obj;
  obj.worst_case = rb.worst_case;
  if (rb.speed_weight >= 0) obj.speed_weight = rb.speed_weight;
  std::printf("\n**%s**: tuning %zu runs per evaluation (%s), evaluation %zu runs%s\n\n", rb.name.c_str(),
              rb.tuning.size(), rb.tuning_text.c_str(), rb.evaluation.size(),
              rb.worst_case ? "; J is the worst run's" : "");
  if (rb.speed_weight >= 0) std::printf("(objective for this robot: w_v = %.3g)\n\n", rb.speed_weight);
  std::printf("| law | gains | tuning J [m] | evaluation mean / max \\|e\\| [m] | v / v_cmd | completed | %ssmooth | "
              "evaluations | wall [s] |\n|---|---|---|---|---|---|---|---|---|%s\n",
              rb.obstacles ? "no contact | " : "", rb.obstacles ? "---|" : "");
  std::vector<std::string> worse;  // notes on tuned sets that track the evaluation paths worse than the defaults
  for (const KeyedLaw<Model>& k : laws) {
    if (!st.wants(k.key)) continue;
    const tune::Law<Model>& law = k.law;
    const tune::TuneResult res = tune::tune(law, rb.tuning, obj, st.opt);
    if (!res.ok()) {
      std::fprintf(stderr, "%s: %s\n", law.name.c_str(), res.message.c_str());
      return false;
    }
    st.total += res.wall_seconds;
    tuned.push_back({k.key, res.gains});
    st.records.push_back({rb.key, k.key, law.name, res.evaluations, res.wall_seconds, res.gains});
    const tune::Evaluation d = tune::evaluate(law, res.defaults, rb.evaluation, obj, st.opt.threads);
    const tune::Evaluation t = tune::evaluate(law, res.gains, rb.evaluation, obj, st.opt.threads);
    std::printf("| %s, defaults | %s | %.3f |", law.name.c_str(), gains_text(law, res.defaults).c_str(),
                res.at_defaults.cost);
    print_figures(d, rb.obstacles);
    std::printf(" | | |\n| %s, tuned | %s | %.3f |", law.name.c_str(), gains_text(law, res.gains).c_str(),
                res.best.cost);
    print_figures(t, rb.obstacles);
    std::printf(" | %d | %.1f |\n", res.evaluations, res.wall_seconds);
    if (t.mean_abs_error > d.mean_abs_error) worse.push_back(worse_than_defaults(law.name, res, d, t));
    if (st.check) {
      const std::vector<double> pinned = tuned_gains(rb.key, k.key);
      std::string a, b;
      for (double x : res.gains) a += fmt3(x) + " ";
      for (double x : pinned) b += fmt3(x) + " ";
      if (a != b) {
        ++st.mismatches;
        std::printf("CHECK FAILED: %s / %s: the tuner found [ %s] but examples/controllers.hpp pins [ %s]\n",
                    rb.key.c_str(), k.key.c_str(), a.c_str(), pinned.empty() ? "nothing " : b.c_str());
      }
    }
    std::fflush(stdout);
  }
  for (const std::string& w : worse) std::printf("\n%s\n", w.c_str());
  return true;
}

// The robust set against the per-terrain and grass sets on each terrain
// (the controller told grass): mean / max |e| and the smooth runs.
void robustness_table(const Settings& st) {
  std::printf("\n**Robustness**: each law's sets on the Summit XL's evaluation paths with the plant on each terrain "
              "and the controller told grass (mean / max |e| [m], completed / smooth runs of 10)\n\n");
  std::printf("| law | set | grass | gravel | vinyl | macadam | worst mean \\|e\\| |\n|---|---|---|---|---|---|---|\n");
  for (const KeyedLaw<Skid>& k : tunable_laws<Skid>()) {
    if (!st.wants(k.key)) continue;
    const std::vector<double> robust = st.gains_for("summit_robust", k.key), grass = st.gains_for("summit", k.key);
    if (robust.size() != k.law.gains.size() || grass.size() != k.law.gains.size()) continue;
    std::vector<double> defaults;
    for (const auto& g : k.law.gains) defaults.push_back(g.initial);
    const std::pair<const char*, const std::vector<double>*> sets[] = {
        {"defaults", &defaults}, {"tuned on grass", &grass}, {"robust (four terrains)", &robust}};
    for (const auto& set : sets) {
      std::printf("| %s | %s |", k.law.name.c_str(), set.first);
      double worst = 0;
      for (const Terrain& t : terrains()) {
        const tune::Evaluation e =
            tune::evaluate(k.law, *set.second, summit_evaluation(t.icr, I::grass()), st.obj, st.opt.threads);
        worst = std::max(worst, e.mean_abs_error);
        std::printf(" %.3f / %.3f, %d/%d |", e.mean_abs_error, e.max_abs_error, e.completed, e.smooth);
      }
      std::printf(" %.3f |\n", worst);
      std::fflush(stdout);
    }
  }
}

// DIR/tuning.svg: evaluations and wall time per law, one row per robot and law.
bool write_summary_svg(const std::vector<Record>& rec, const std::string& dir) {
  if (rec.empty()) return true;
  double max_wall = 0;
  int max_evals = 0;
  for (const Record& r : rec) {
    max_wall = std::max(max_wall, r.wall);
    max_evals = std::max(max_evals, r.evaluations);
  }
  const int row = 16, left = 330, bar = 240, gap = 90, width = left + 2 * bar + gap + 60;
  const int height = 70 + row * int(rec.size());
  std::string s;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" font-family=\"sans-serif\" "
                "font-size=\"11\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
                "<text x=\"10\" y=\"18\" font-size=\"13\">pathctl_tune: wall time [s] (blue) and gain sets evaluated "
                "(grey) per law and robot</text>\n"
                "<text x=\"%d\" y=\"40\">wall time, 0 - %.0f s</text><text x=\"%d\" y=\"40\">evaluations, 0 - %d</text>\n",
                width, height, left, max_wall, left + bar + gap, max_evals);
  s += buf;
  int y = 50;
  for (const Record& r : rec) {
    const double w = max_wall > 0 ? bar * r.wall / max_wall : 0, e = max_evals > 0 ? bar * double(r.evaluations) / max_evals : 0;
    std::snprintf(buf, sizeof buf,
                  "<text x=\"%d\" y=\"%d\" text-anchor=\"end\">%s: %s</text>"
                  "<rect x=\"%d\" y=\"%d\" width=\"%.1f\" height=\"11\" fill=\"#3b6fb6\"/>"
                  "<text x=\"%.1f\" y=\"%d\">%.1f</text>"
                  "<rect x=\"%d\" y=\"%d\" width=\"%.1f\" height=\"11\" fill=\"#999\"/>"
                  "<text x=\"%.1f\" y=\"%d\">%d</text>\n",
                  left - 6, y + 10, sim::svg_escape(r.robot).c_str(), sim::svg_escape(r.law_name).c_str(), left, y, w,
                  left + w + 3, y + 10, r.wall, left + bar + gap, y, e, left + bar + gap + e + 3, y + 10,
                  r.evaluations);
    s += buf;
    y += row;
  }
  s += "</svg>\n";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  return sim::save_svg(s, dir + "/tuning.svg");
}

}  // namespace

int main(int argc, char** argv) {
  pathctl_examples::print_build_note();
  const auto t0 = std::chrono::steady_clock::now();
  Settings st;
  st.opt.max_evaluations = 150;
  std::vector<std::string> robots = {"all"};
  std::string out;
  bool bad = false;
  for (int i = 1; i < argc && !bad; ++i) {
    long v = 0;
    const bool has_value = i + 1 < argc;
    const std::string arg = argv[i], next = has_value ? argv[i + 1] : "";
    if (arg == "--robot" && has_value) {
      robots = split(next);
      for (const auto& r : robots) {
        bad = bad || !(r == "summit" || r == "rmp440" || r == "skid" || r == "gloin" || r == "bisteer" ||
                       r == "omni" || r == "unicycle" || r == "terrains" || r == "robustness" || r == "obstacles" ||
                       r == "all");
      }
      ++i;
    } else if (arg == "--laws" && has_value) {
      st.laws = split(next);
      ++i;
    } else if (arg == "--budget" && has_value && parse_int(argv[i + 1], 2, v)) {
      st.opt.max_evaluations = int(v);
      ++i;
    } else if (arg == "--seed" && has_value && parse_int(argv[i + 1], 0, v)) {
      st.opt.seed = unsigned(v);
      ++i;
    } else if (arg == "--threads" && has_value && parse_int(argv[i + 1], 0, v)) {
      st.opt.threads = unsigned(v);
      ++i;
    } else if (arg == "--speed-weight" && has_value) {
      char* end = nullptr;
      st.obj.speed_weight = std::strtod(argv[i + 1], &end);
      bad = end == argv[i + 1] || *end != '\0' || !(st.obj.speed_weight >= 0);
      ++i;
    } else if (arg == "--check") {
      st.check = true;
    } else if (arg == "--out" && has_value) {
      out = next;
      ++i;
    } else {
      bad = true;
    }
  }
  if (bad) {
    std::fprintf(stderr,
                 "usage: %s [--robot summit|rmp440|skid|gloin|bisteer|omni|unicycle|obstacles|terrains|robustness|all[,...]] "
                 "[--laws KEY[,...]] [--budget N >= 2] [--seed N] [--threads N (0: all cores)] [--speed-weight W >= 0] "
                 "[--check] [--out DIR]\n",
                 argv[0]);
    return 2;
  }
  auto want = [&robots](const char* r, bool skid = false) {
    for (const auto& x : robots) {
      if (x == r || x == "all" || (skid && x == "skid")) return true;
    }
    return false;
  };
  if (st.check && st.obj.speed_weight != 0) {
    std::fprintf(stderr, "%s: --check compares with gains tuned with --speed-weight 0\n", argv[0]);
    return 2;
  }
  std::printf("pathctl_tune: budget %d evaluations per law and robot, seed %u; objective mean|e| + %.2g max|e|",
              st.opt.max_evaluations, st.opt.seed, st.obj.max_error_weight);
  if (st.obj.speed_weight > 0) std::printf(" + %.3g max(0, 1 - v/v_cmd)", st.obj.speed_weight);
  std::printf(", smoothness: mean yaw-rate step <= %.2g rad/s, <= %.0f %% of periods at the limit\n",
              st.obj.max_mean_yaw_step, 100 * st.obj.max_saturated);
  using Tuned = std::vector<std::pair<std::string, std::vector<double>>>;
  std::vector<Robot<Skid>> skid;
  if (want("summit", true)) skid.push_back(summit());
  if (want("rmp440", true)) skid.push_back(rmp440());
  std::vector<Tuned> tuned(skid.size());
  for (std::size_t r = 0; r < skid.size(); ++r) {
    if (!tune_robot(skid[r], st, tuned[r])) return 1;
  }
  if (skid.size() == 2) {
    std::printf("\n**Transfer**: gains tuned on one robot, evaluated on the other's evaluation set\n\n");
    std::printf("| law | tuned on | evaluated on | mean / max \\|e\\| [m] | v / v_cmd | completed | smooth | own "
                "tuning there: mean / max \\|e\\| [m] |\n|---|---|---|---|---|---|---|---|\n");
    const auto laws = tunable_laws<Skid>();
    for (std::size_t l = 0; l < tuned[0].size(); ++l) {
      const KeyedLaw<Skid>* k = nullptr;
      for (const auto& x : laws) {
        if (x.key == tuned[0][l].first) k = &x;
      }
      for (std::size_t r = 0; r < 2; ++r) {
        const Robot<Skid>& on = skid[1 - r];
        const tune::Evaluation moved = tune::evaluate(k->law, tuned[r][l].second, on.evaluation, st.obj, st.opt.threads);
        const tune::Evaluation own = tune::evaluate(k->law, tuned[1 - r][l].second, on.evaluation, st.obj, st.opt.threads);
        std::printf("| %s | %s | %s |", k->law.name.c_str(), skid[r].name.c_str(), on.name.c_str());
        print_figures(moved);
        std::printf(" | %.3f / %.3f |\n", own.mean_abs_error, own.max_abs_error);
      }
    }
  }
  Tuned scratch;
  if (want("gloin") && !tune_robot(gloin<Car>("gloin", "Gloin, Ackermann", true), st, scratch)) return 1;
  if (want("bisteer") && !tune_robot(gloin<BiSteer<double>>("bisteer", "Gloin, bi-steer", false), st, scratch)) return 1;
  if (want("omni") && !tune_robot(arnie(), st, scratch)) return 1;
  if (want("unicycle") && !tune_robot(lab_unicycle(), st, scratch)) return 1;
  if (want("obstacles") && !tune_robot(obstacle_course(), st, scratch, obstacle_laws())) return 1;
  if (want("terrains")) {
    if (!tune_robot(summit_on("summit_gravel", "Summit XL on gravel", I::gravel()), st, scratch) ||
        !tune_robot(summit_on("summit_vinyl", "Summit XL on vinyl", I::vinyl()), st, scratch) ||
        !tune_robot(summit_on("summit_macadam", "Summit XL on macadam", I::macadam()), st, scratch) ||
        !tune_robot(summit_robust(), st, scratch)) {
      return 1;
    }
    robustness_table(st);
  } else if (want("robustness")) {
    robustness_table(st);  // the pinned sets only: no tuning
  }
  std::printf("\ntuning wall time, all laws and robots: %.1f s (the command: %.1f s)\n", st.total,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  if (!out.empty()) {
    if (!write_summary_svg(st.records, out)) {
      std::fprintf(stderr, "%s: cannot write %s/tuning.svg\n", argv[0], out.c_str());
      return 1;
    }
    std::printf("wrote %s/tuning.svg\n", out.c_str());
  }
  if (st.check) {
    std::printf("check: %d of %zu tuned sets differ from examples/controllers.hpp\n", st.mismatches, st.records.size());
    return st.mismatches == 0 ? 0 : 1;
  }
  return 0;
}
