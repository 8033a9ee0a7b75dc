// SPDX-License-Identifier: MIT
// Tests of the tuner (pathctl/tune): it finds the known minimum of a
// synthetic objective, improves deliberately bad gains in closed loop,
// applies the smoothness limits to every law, is reproducible for a seed
// whatever the thread count, and rejects bad settings with a message.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/sim.hpp"
#include "pathctl/tune/laws.hpp"
#include "pathctl/tune/tune.hpp"

using namespace pathctl;

namespace {

// A short tuning case: the Summit XL on grass (reference conditions) on
// one lap of a 4 m x 2 m-radius oval, at 1 m/s.
tune::Case<SkidSteer<double>> small_case(double speed = 1.0) {
  auto sc = sim::scenarios::reference<double>();
  sc.route = {shapes::oval<double>(4.0, 2.0, 1).value()};
  sc.lap_length = 0;
  const auto a = sc.route.front().front();
  sc.start = {a.x, a.y, a.theta};
  sc.max_time = 120;
  return {sc, speed};
}

}  // namespace

TEST_CASE("minimize finds the known minimum of a synthetic objective", "[tune]") {
  // f = sum of squared log-distances to c (log-scaled gains) plus a linear
  // variable with its minimum at 0.3: the minimum is known exactly.
  const std::vector<double> c = {0.7, 12.0, 3.0};
  auto f = [&](const std::vector<double>& x) {
    double v = 0;
    for (std::size_t i = 0; i < c.size(); ++i) v += std::pow(std::log(x[i] / c[i]), 2);
    return v + std::pow(x[3] - 0.3, 2);
  };
  const std::vector<tune::Gain> vars = {
      {"a", 0.01, 100, true, 1.0}, {"b", 0.1, 1000, true, 1.0}, {"c", 0.1, 100, true, 50.0}, {"d", -1, 1, false, 0.9}};
  tune::TuneOptions o;
  o.max_evaluations = 300;
  const tune::Minimum m = tune::minimize(f, vars, o);
  REQUIRE(m.message.empty());
  REQUIRE(m.x.size() == 4);
  for (std::size_t i = 0; i < c.size(); ++i) CHECK(std::abs(std::log(m.x[i] / c[i])) < 0.02);
  CHECK(std::abs(m.x[3] - 0.3) < 0.01);
  CHECK(m.evaluations <= 300);
  CHECK(m.value < 1e-3);
  // The same seed gives the same point; the starting point was evaluated first.
  const tune::Minimum again = tune::minimize(f, vars, o);
  CHECK(again.x == m.x);
  CHECK(again.evaluations == m.evaluations);
}

TEST_CASE("minimize on one variable and a multimodal function", "[tune]") {
  // One variable: Nelder-Mead only (BOBYQA needs two).
  auto f1 = [](const std::vector<double>& x) { return std::pow(x[0] - 2.5, 2); };
  tune::TuneOptions o;
  o.max_evaluations = 80;
  const tune::Minimum m1 = tune::minimize(f1, {{"x", 0, 10, false, 9.0}}, o);
  REQUIRE(m1.message.empty());
  CHECK(std::abs(m1.x[0] - 2.5) < 1e-3);
  // Two variables, a local minimum next to the start (f = 0.5 at (0.2, 0.2))
  // and the global one far away (f = 0 at (0.8, 0.8)): the global stage
  // finds it.
  auto f2 = [](const std::vector<double>& x) {
    const double a = std::pow(x[0] - 0.2, 2) + std::pow(x[1] - 0.2, 2);
    const double b = std::pow(x[0] - 0.8, 2) + std::pow(x[1] - 0.8, 2);
    return std::min(0.5 + 10 * a, 10 * b);
  };
  o.max_evaluations = 200;
  const tune::Minimum m2 = tune::minimize(f2, {{"x", 0, 1, false, 0.25}, {"y", 0, 1, false, 0.25}}, o);
  CHECK(std::abs(m2.x[0] - 0.8) < 0.01);
  CHECK(std::abs(m2.x[1] - 0.8) < 0.01);
}

TEST_CASE("bad tuner settings are rejected with a message", "[tune]") {
  auto f = [](const std::vector<double>& x) { return x[0]; };
  tune::TuneOptions o;
  CHECK(tune::minimize(f, {}, o).message == "no variables");
  const std::string bounds = tune::minimize(f, {{"k", 2, 1, false, 1.5}}, o).message;
  CHECK(bounds.find("gain k") != std::string::npos);
  CHECK(tune::minimize(f, {{"k", 0, 1, true, 0.5}}, o).message.find("lo > 0") != std::string::npos);
  CHECK(tune::minimize(f, {{"k", 0.1, 1, true, 5}}, o).message.find("outside") != std::string::npos);
  CHECK(tune::minimize(f, {{"k", 0.1, 1, true, 0.5}}, {1, 0.5, 1, 0}).message.find("max_evaluations") !=
        std::string::npos);
  CHECK(tune::minimize(f, {{"k", std::nan(""), 1, false, 0.5}}, o).message.find("finite") != std::string::npos);
  // A NaN objective counts as +inf: the search still returns a point.
  const tune::Minimum m = tune::minimize([](const std::vector<double>&) { return std::nan(""); },
                                         {{"k", 0.1, 1, true, 0.5}}, {10, 0.5, 1, 0});
  CHECK(m.message.empty());
  CHECK(m.x.size() == 1);
  CHECK(std::isinf(m.value));
  CHECK(tune::tune(tune::laws::pbr(), std::vector<tune::Case<SkidSteer<double>>>{}).message == "no tuning cases");
}

TEST_CASE("the tuner improves deliberately bad gains in closed loop, reproducibly", "[tune][closed-loop]") {
  auto law = tune::laws::pbr();
  law.gains[0].initial = 0.12;  // k1 far too low: the robot drifts wide
  law.gains[1].initial = 0.12;
  const std::vector<tune::Case<SkidSteer<double>>> cases = {small_case(0.8), small_case(1.2)};
  tune::TuneOptions o;
  o.max_evaluations = 40;
  const tune::TuneResult r = tune::tune(law, cases, {}, o);
  REQUIRE(r.ok());
  INFO("defaults: cost " << r.at_defaults.cost << " mean " << r.at_defaults.mean_abs_error << "; tuned k1 "
                         << r.gains[0] << " k2 " << r.gains[1] << " cost " << r.best.cost << " mean "
                         << r.best.mean_abs_error);
  CHECK(r.evaluations == 40);
  CHECK(r.best.feasible());
  CHECK(r.best.cost < 0.5 * r.at_defaults.cost);
  CHECK(r.best.mean_abs_error < r.at_defaults.mean_abs_error);
  CHECK(r.defaults == std::vector<double>{0.12, 0.12});
  // The figures reported are those of the reported gains.
  const tune::Evaluation check = tune::evaluate(law, r.gains, cases, {});
  CHECK(check.cost == r.best.cost);
  // Same seed: same gains, one thread or several.
  o.threads = 1;
  const tune::TuneResult one = tune::tune(law, cases, {}, o);
  CHECK(one.gains == r.gains);
  CHECK(one.best.cost == r.best.cost);
}

TEST_CASE("the robust objective is the worst case over the cases (terrains)", "[tune][closed-loop]") {
  // The same path on grass and on vinyl (plant and controller told the
  // same terrain): the mean and the worst-case aggregates of one gain set.
  auto grass = small_case();
  auto vinyl = small_case();
  vinyl.scenario.plant.truth = sim::robots::summit_xl(IcrParams<double>::vinyl());
  vinyl.scenario.nominal = sim::robots::summit_xl(IcrParams<double>::vinyl());
  const std::vector<tune::Case<SkidSteer<double>>> cases = {grass, vinyl};
  tune::Objective mean, worst;
  worst.worst_case = true;
  const auto law = tune::laws::slpinl<SkidSteer<double>>();
  const tune::Evaluation a = tune::evaluate(law, {0.25, 2, 2}, cases, mean);
  const tune::Evaluation b = tune::evaluate(law, {0.25, 2, 2}, cases, worst);
  REQUIRE(a.detail.size() == 2);
  CHECK(a.detail[0].cost != a.detail[1].cost);  // the terrains differ
  CHECK(a.cost == Approx((a.detail[0].cost + a.detail[1].cost) / 2));
  CHECK(b.cost == std::max(b.detail[0].cost, b.detail[1].cost));
}

TEST_CASE("the smoothness limits apply to every law", "[tune][closed-loop]") {
  // PBR with very high gains rides the yaw-rate limit: not smooth, so
  // penalised, though it completes; the same limits hold for HBZ.
  const auto c = small_case();
  const tune::Objective obj;
  const tune::RunFigures hot = tune::run_case(tune::laws::pbr(), {64, 64}, c, obj);
  INFO("PBR 64/64: yaw step " << hot.mean_yaw_step << " saturated " << hot.saturated << " completed "
                              << hot.completed);
  CHECK_FALSE(hot.smooth);
  CHECK(hot.cost > obj.penalty);
  const tune::RunFigures calm = tune::run_case(tune::laws::pbr(), {2, 2}, c, obj);
  CHECK(calm.smooth);
  CHECK(calm.completed);
  CHECK(calm.cost < 1.0);
  const tune::RunFigures hbz_hot = tune::run_case(tune::laws::hbz(), {64, 200, 20, 10}, c, obj);
  INFO("HBZ 64/200/20/10: yaw step " << hbz_hot.mean_yaw_step << " saturated " << hbz_hot.saturated);
  CHECK_FALSE(hbz_hot.smooth);
  // A run that does not complete costs more than the penalty.
  auto stuck = c;
  stuck.scenario.max_time = 3;
  const tune::RunFigures cut = tune::run_case(tune::laws::pbr(), {2, 2}, stuck, obj);
  CHECK_FALSE(cut.completed);
  CHECK(cut.cost > obj.penalty);
}

TEST_CASE("the speed term charges a law that drives slower than commanded", "[tune][closed-loop]") {
  // HBZ slows down in curves (eq. 4.33): on the small oval at 1.5 m/s its
  // mean speed is below the command. With w_v = 0 the cost is the error
  // alone; with w_v > 0 it grows by exactly w_v (1 - v / v_cmd).
  const auto c = small_case(1.5);
  tune::Objective plain, fast;
  fast.speed_weight = 0.5;
  const auto law = tune::laws::hbz();
  const std::vector<double> x = {8, 40, 1, 1};
  const tune::RunFigures a = tune::run_case(law, x, c, plain);
  const tune::RunFigures b = tune::run_case(law, x, c, fast);
  INFO("mean speed " << a.mean_speed << " ratio " << a.speed_ratio);
  REQUIRE(a.completed);
  CHECK(a.speed_ratio == Approx(a.mean_speed / 1.5));
  CHECK(a.speed_ratio < 0.95);
  // (This run breaks the yaw-step limit: both costs carry the same penalty.)
  CHECK(b.cost - a.cost == Approx(0.5 * (1.0 - a.speed_ratio)).epsilon(1e-9));
  // Aggregated: the evaluation's speed ratio is the mean of the runs'.
  const tune::Evaluation e = tune::evaluate(law, x, std::vector<tune::Case<SkidSteer<double>>>{c, small_case(0.5)}, plain);
  CHECK(e.speed_ratio == Approx((e.detail[0].speed_ratio + e.detail[1].speed_ratio) / 2));
}

TEST_CASE("OrthExp's tunable heading gains are the ones the model uses", "[tune]") {
  // An omnidirectional robot's heading law uses k1, k2; the others a PD
  // with kp, kd: the tuner must move the gains that act.
  const auto omni = tune::laws::orth_exp<Omni<double>>();
  const auto uni = tune::laws::orth_exp<Unicycle<double>>();
  REQUIRE(omni.gains.size() == 3);
  REQUIRE(uni.gains.size() == 3);
  CHECK(omni.gains[1].name == "k1");
  CHECK(omni.gains[2].name == "k2");
  CHECK(uni.gains[1].name == "kp");
  CHECK(uni.gains[2].name == "kd");
}

TEST_CASE("the tuner never returns a set worse than its defaults (issue 40)", "[tune][defaults]") {
  // A tuned set worse than the defaults was reported; the defaults are the
  // tuner's first point and the best point is kept, so on the tuning
  // objective the result is never worse. Checked where the defaults are
  // the optimum of a synthetic objective (the search must come back to
  // them exactly), and on closed-loop cases with small budgets, where the
  // search has little chance to improve on the defaults.
  const std::vector<tune::Gain> vars = {{"a", 0.01, 100, true, 2.0}, {"b", -1, 1, false, 0.25}};
  auto bowl = [](const std::vector<double>& x) { return std::pow(std::log(x[0] / 2.0), 2) + std::pow(x[1] - 0.25, 2); };
  for (unsigned seed = 1; seed <= 5; ++seed) {
    for (int budget : {2, 3, 10}) {
      const tune::Minimum m = tune::minimize(bowl, vars, {budget, 0.6, seed, 1});
      INFO("seed " << seed << " budget " << budget);
      REQUIRE(m.message.empty());
      CHECK(m.value == 0.0);
      CHECK(m.x == std::vector<double>{2.0, 0.25});
    }
  }
  // Closed loop: the reported set's J is at most the defaults', for the
  // library's laws with their published defaults, two seeds, budget 4.
  const std::vector<tune::Case<SkidSteer<double>>> cases = {small_case(1.5)};
  int equal = 0;
  for (const auto& law : {tune::laws::pbr(false), tune::laws::pbr(true), tune::laws::slpinl<SkidSteer<double>>(),
                          tune::laws::pure_pursuit<SkidSteer<double>>()}) {
    for (unsigned seed : {1u, 7u}) {
      tune::TuneOptions o;
      o.max_evaluations = 4;
      o.seed = seed;
      o.threads = 1;
      const tune::TuneResult r = tune::tune(law, cases, {}, o);
      INFO(law.name << " seed " << seed << ": defaults J " << r.at_defaults.cost << ", returned J " << r.best.cost);
      REQUIRE(r.ok());
      CHECK(r.best.cost <= r.at_defaults.cost);
      CHECK(tune::evaluate(law, r.gains, cases, {}, 1).cost == r.best.cost);
      if (r.gains == r.defaults) {
        ++equal;
        CHECK(r.best.cost == r.at_defaults.cost);
      }
    }
  }
  INFO("runs that kept the defaults: " << equal);
  CHECK(equal < 8);  // the search does move somewhere: the check above is not vacuous
}
