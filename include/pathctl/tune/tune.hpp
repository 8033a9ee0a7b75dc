// SPDX-License-Identifier: MIT
// pathctl - the tuner (issue 17): one procedure that searches any law's
// gains for a robot, the same way for every law.
//
// A law is described by a tune::Law (pathctl/tune/law.hpp): its tunable
// gains (name, bounds, linear or logarithmic scale, the published default)
// and a factory that builds the controller for a scenario, a commanded speed
// and a gain vector (pathctl/tune/laws.hpp declares the library's laws;
// neither header needs NLopt). A tuning problem is a
// set of cases (scenario x commanded speed: the robot, its plant with lag,
// delay and noise, and the paths). Every candidate gain set is run through
// every case in closed loop (sim::run) and scored by tune::Objective:
//
//   J_run = mean|e| + w max|e| + w_v max(0, 1 - v_mean / v_cmd)   [m]
//   J     = mean of J_run over the cases (or the worst, for robustness)
//
// (w_v = 0 by default: the error alone; a positive w_v charges a law whose
// speed rule slows it below the commanded speed, in metres of error per
// unit of speed shortfall)
//
// with hard constraints applied to every law alike: the run completes
// without touching an obstacle, and
// the commanded yaw rate is smooth (mean |w_k - w_{k-1}| at most
// `max_mean_yaw_step` per period, at most `max_saturated` of the periods
// at 0.99 of the scenario's yaw-rate limit). A run that breaks a constraint
// costs `penalty` plus how far it missed (so the search is led back towards
// feasible gains rather than meeting a flat plateau).
//
// The search runs in NLopt (Debian libnlopt-cxx-dev; its C interface, so no
// exceptions): the published default is evaluated first, then the global
// stage (CRS2 with local mutation, NLOPT_GN_CRS2_LM) spends
// `global_fraction` of the evaluation budget over the whole box, and a local
// stage (BOBYQA, NLOPT_LN_BOBYQA) refines the best point found with the rest.
// Gains are searched in [0, 1] per coordinate (logarithmic for gains that
// span decades). The cases of one candidate run in parallel on `threads`
// threads (the machine's cores by default); the result is deterministic for
// a seed, whatever the number of threads.
//
// This is a component of its own (CMake target pathctl::tune, found with
// find_package(pathctl COMPONENTS tune)): it needs NLopt, the core library
// does not. Runs allocate (sim/); nothing here runs inside a control loop.
#pragma once

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "pathctl/sim/parallel.hpp"
#include "pathctl/sim/runner.hpp"
#include "pathctl/sim/scenarios.hpp"
#include "pathctl/tune/law.hpp"

namespace pathctl {
namespace tune {

/// One tuning or evaluation case: a scenario at a commanded speed.
template <class Model>
struct Case {
  sim::Scenario<Model> scenario;  ///< robot, plant, paths, limits
  double speed{1};                ///< commanded speed [m/s]
};

/// How runs are scored; the same for every law.
struct Objective {
  double max_error_weight{0.25};  ///< w in J_run = mean|e| + w max|e| + w_v max(0, 1 - v_mean / v_cmd) [-]
  double speed_weight{0};         ///< w_v: cost of driving slower than commanded [m per unit shortfall]; 0: error only
  double max_mean_yaw_step{0.1};  ///< smoothness: mean |w_k - w_{k-1}| of the commanded yaw rate [rad/s per period]
  double max_saturated{0.05};     ///< smoothness: most periods with |w| >= 0.99 max_omega [fraction]
  bool worst_case{false};         ///< aggregate over the cases: false the mean, true the worst (min-max robustness)
  double penalty{10.0};           ///< cost of a run that fails a constraint, plus its violation [m]
};

/// Figures of one run.
struct RunFigures {
  double cost{0};            ///< J_run, penalised when a constraint fails [m]
  double mean_abs_error{0};  ///< mean |e| [m]
  double max_abs_error{0};   ///< max |e| [m]
  double mean_speed{0};      ///< mean true speed [m/s]
  double speed_ratio{0};     ///< mean true speed / commanded speed [-]
  double mean_yaw_step{0};   ///< mean |w_k - w_{k-1}| [rad/s per period]
  double saturated{0};       ///< fraction of periods at the yaw-rate limit [-]
  bool completed{false};     ///< the run reached the goal
  int collisions{0};         ///< times the footprint touched an obstacle (a constraint: none allowed)
  bool smooth{false};        ///< both smoothness limits held
  std::string stop_reason;   ///< the runner's stop reason
};

/// Figures of one gain set over a set of cases.
struct Evaluation {
  double cost{0};            ///< J: mean (or worst) J_run [m]
  double mean_abs_error{0};  ///< mean over the runs of mean |e| [m]
  double max_abs_error{0};   ///< largest max |e| of the runs [m]
  double mean_speed{0};      ///< mean over the runs of the mean speed [m/s]
  double speed_ratio{0};     ///< mean over the runs of mean speed / commanded speed [-]
  int runs{0};               ///< cases run
  int completed{0};          ///< runs that completed
  int collision_free{0};     ///< runs without a collision
  int smooth{0};             ///< runs within the smoothness limits
  std::vector<RunFigures> detail;  ///< per case, in the order of the cases

  /// Every run completed within the smoothness limits.
  bool feasible() const noexcept {
    return runs > 0 && completed == runs && smooth == runs && collision_free == runs;
  }
};

/// Settings of the search.
struct TuneOptions {
  int max_evaluations{120};     ///< budget: gain sets evaluated, the default included (>= 2)
  double global_fraction{0.6};  ///< share of the budget for the global stage [0, 1]
  unsigned seed{1};             ///< NLopt's random seed: same seed, same result
  unsigned threads{0};          ///< threads for the cases of one candidate (0: the machine's cores)
};

/// What the tuner found.
struct TuneResult {
  std::vector<double> gains;     ///< the best gain set (in the order of the law's gains)
  std::vector<double> defaults;  ///< the published defaults
  Evaluation best;               ///< its figures on the tuning cases
  Evaluation at_defaults;        ///< the defaults' figures on the tuning cases
  int evaluations{0};            ///< gain sets evaluated
  double wall_seconds{0};        ///< wall time of the search [s]
  std::string message;           ///< empty, or why the search could not run (bad bounds, no cases)
  bool ok() const noexcept { return message.empty(); }  ///< the search ran
};

/// One run of `law` with gains `x` on case `c`, scored by `obj`.
template <class Model>
RunFigures run_case(const Law<Model>& law, const std::vector<double>& x, const Case<Model>& c, const Objective& obj) {
  RunFigures f;
  auto plant = c.scenario.make_plant();
  if (!plant) {
    f.cost = obj.penalty * 10;
    f.stop_reason = "plant: " + plant.error().message;
    return f;
  }
  sim::RunConfig<typename Model::Scalar> cfg = c.scenario.run_config();
  cfg.record_trace = true;
  const auto r = sim::run(law.make(c.scenario, c.speed, x), plant.value(), c.scenario.route, cfg);
  const auto& m = r.metrics;
  f.mean_abs_error = double(m.mean_abs_error);
  f.max_abs_error = double(m.max_abs_error);
  f.mean_speed = double(m.mean_speed);
  f.speed_ratio = c.speed > 0 ? f.mean_speed / c.speed : 0.0;
  f.completed = m.completed;
  f.collisions = m.collisions;
  f.stop_reason = m.stop_reason;
  const auto sm = yaw_smoothness(r.trace, double(c.scenario.max_omega));
  f.mean_yaw_step = sm.first;
  f.saturated = sm.second;
  f.smooth = f.mean_yaw_step <= obj.max_mean_yaw_step && f.saturated <= obj.max_saturated;
  double cost = f.mean_abs_error + obj.max_error_weight * f.max_abs_error +
                obj.speed_weight * std::max(0.0, 1.0 - f.speed_ratio);
  if (!f.completed) cost = obj.penalty + (1.0 - std::min(1.0, double(m.progress))) * obj.penalty;
  if (f.collisions > 0) cost += obj.penalty + double(f.collisions);
  if (!f.smooth) {
    cost += obj.penalty + std::max(0.0, f.mean_yaw_step / obj.max_mean_yaw_step - 1.0) +
            std::max(0.0, f.saturated - obj.max_saturated) / std::max(obj.max_saturated, 1e-9);
  }
  f.cost = std::isfinite(cost) ? cost : 3 * obj.penalty;
  return f;
}


/// `law` with gains `x` through every case (in parallel), scored by `obj`.
template <class Model>
Evaluation evaluate(const Law<Model>& law, const std::vector<double>& x, const std::vector<Case<Model>>& cases,
                    const Objective& obj, unsigned threads = 0) {
  Evaluation e;
  e.detail.resize(cases.size());
  sim::parallel_for(cases.size(), threads, [&](std::size_t i) { e.detail[i] = run_case(law, x, cases[i], obj); });
  e.runs = int(cases.size());
  double worst = 0;
  for (const auto& f : e.detail) {
    e.cost += f.cost;
    worst = std::max(worst, f.cost);
    e.mean_abs_error += f.mean_abs_error;
    e.max_abs_error = std::max(e.max_abs_error, f.max_abs_error);
    e.mean_speed += f.mean_speed;
    e.speed_ratio += f.speed_ratio;
    e.completed += f.completed ? 1 : 0;
    e.collision_free += f.collisions == 0 ? 1 : 0;
    e.smooth += f.smooth ? 1 : 0;
  }
  if (e.runs > 0) {
    e.cost = obj.worst_case ? worst : e.cost / e.runs;
    e.mean_abs_error /= e.runs;
    e.mean_speed /= e.runs;
    e.speed_ratio /= e.runs;
  }
  return e;
}

/// Outcome of minimize().
struct Minimum {
  std::vector<double> x;  ///< the best point found (the variables' units)
  double value{std::numeric_limits<double>::infinity()};  ///< f(x)
  int evaluations{0};     ///< calls of f
  std::string message;    ///< empty, or why the search could not run
};

/// Minimises f over the box of `vars` (each a Gain: bounds, scale, start)
/// with NLopt: f at the starts first, then CRS2-LM over the box with
/// `global_fraction` of the budget, then BOBYQA from the best point with the
/// rest. Deterministic for a seed. f returns a finite value (NaN counts as
/// +inf).
inline Minimum minimize(const std::function<double(const std::vector<double>&)>& f, const std::vector<Gain>& vars,
                        const TuneOptions& opt) {
  Minimum m;
  const std::size_t n = vars.size();
  if (n == 0) {
    m.message = "no variables";
    return m;
  }
  for (const Gain& g : vars) {
    if (!(std::isfinite(g.lo) && std::isfinite(g.hi) && g.lo < g.hi) || (g.log_scale && !(g.lo > 0))) {
      m.message = "gain " + g.name + ": bounds must be finite with lo < hi (and lo > 0 on a log scale)";
      return m;
    }
    if (!(g.initial >= g.lo && g.initial <= g.hi)) {
      m.message = "gain " + g.name + ": the initial value lies outside [lo, hi]";
      return m;
    }
  }
  if (opt.max_evaluations < 2 || !(opt.global_fraction >= 0 && opt.global_fraction <= 1)) {
    m.message = "options: max_evaluations >= 2 and global_fraction in [0, 1]";
    return m;
  }
  // Unit coordinates u in [0, 1] per variable (Gain::unit / Gain::value).
  // A coordinate at the start's gives the start's value exactly: value(unit(x))
  // is x only up to rounding on a log scale, and the first point evaluated
  // must be the published default itself (issue 40).
  std::vector<double> u0(n);
  for (std::size_t i = 0; i < n; ++i) u0[i] = vars[i].unit(vars[i].initial);
  auto to_value = [&vars, &u0](const double* u) {
    std::vector<double> x(vars.size());
    for (std::size_t i = 0; i < vars.size(); ++i) x[i] = u[i] == u0[i] ? vars[i].initial : vars[i].value(u[i]);
    return x;
  };
  struct Ctx {
    const std::function<double(const std::vector<double>&)>* f;
    decltype(to_value)* map;
    Minimum* m;
    std::vector<double> best_u;
  } ctx{&f, &to_value, &m, {}};
  auto call = [](unsigned, const double* u, double*, void* data) -> double {
    Ctx& c = *static_cast<Ctx*>(data);
    const std::vector<double> x = (*c.map)(u);
    double v = (*c.f)(x);
    if (std::isnan(v)) v = std::numeric_limits<double>::infinity();
    ++c.m->evaluations;
    if (c.m->x.empty() || v < c.m->value) {
      c.m->value = v;
      c.m->x = x;
      c.best_u.assign(u, u + c.m->x.size());
    }
    return v;
  };
  call(unsigned(n), u0.data(), nullptr, &ctx);  // the published default first
  const std::vector<double> lo(n, 0.0), hi(n, 1.0);
  nlopt_srand(opt.seed);
  auto stage = [&](nlopt_algorithm alg, int evals, std::vector<double> u) {
    if (evals <= 0) return;
    nlopt_opt o = nlopt_create(alg, unsigned(n));
    if (o == nullptr) return;
    nlopt_set_lower_bounds(o, lo.data());
    nlopt_set_upper_bounds(o, hi.data());
    nlopt_set_min_objective(o, call, &ctx);
    nlopt_set_maxeval(o, evals);
    nlopt_set_xtol_abs1(o, 1e-4);
    // CRS2's population (default 10 (n + 1)) sized to the budget: at least
    // n + 2 points, at most half of the stage's evaluations.
    if (alg == NLOPT_GN_CRS2_LM) {
      nlopt_set_population(o, unsigned(std::max<int>(int(n) + 2, std::min<int>(10 * (int(n) + 1), evals / 2))));
    }
    if (alg == NLOPT_LN_BOBYQA) nlopt_set_initial_step1(o, 0.05);
    double fval = 0;
    nlopt_optimize(o, u.data(), &fval);  // the best point is kept by `call`, whatever the return code
    nlopt_destroy(o);
  };
  const int rest = opt.max_evaluations - 1;
  const int global = n == 1 ? 0 : int(std::lround(opt.global_fraction * rest));
  stage(NLOPT_GN_CRS2_LM, global, u0);
  // BOBYQA needs at least two variables; one variable: bounded Nelder-Mead.
  stage(n >= 2 ? NLOPT_LN_BOBYQA : NLOPT_LN_NELDERMEAD, opt.max_evaluations - m.evaluations,
        ctx.best_u.empty() ? u0 : ctx.best_u);
  return m;
}

/// Tunes `law` on `cases`: minimise the objective over the law's gains with
/// the options' budget. The result holds the best gains, their figures and
/// the defaults' figures on the same cases.
template <class Model>
TuneResult tune(const Law<Model>& law, const std::vector<Case<Model>>& cases, const Objective& obj = {},
            const TuneOptions& opt = {}) {
  TuneResult r;
  const auto t0 = std::chrono::steady_clock::now();
  for (const Gain& g : law.gains) r.defaults.push_back(g.initial);
  if (cases.empty()) {
    r.message = "no tuning cases";
    return r;
  }
  if (!law.make) {
    r.message = "law " + law.name + " has no factory";
    return r;
  }
  // The defaults are the first point minimize() evaluates; the best is the
  // first point of the lowest cost (minimize() keeps the same one).
  bool first = true;
  const Minimum m = minimize(
      [&](const std::vector<double>& x) {
        Evaluation e = evaluate(law, x, cases, obj, opt.threads);
        if (first) r.at_defaults = e;
        if (first || e.cost < r.best.cost) r.best = e;
        first = false;
        return e.cost;
      },
      law.gains, opt);
  r.message = m.message;
  r.evaluations = m.evaluations;
  if (m.message.empty()) r.gains = m.x;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace tune
}  // namespace pathctl
