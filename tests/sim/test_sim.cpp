// SPDX-License-Identifier: MIT
// Tests for sim/: plant, runner, metrics, scenarios, CSV and SVG output.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "pathctl/sim/comparison.hpp"
#include "pathctl/sim/plant.hpp"
#include "pathctl/sim/runner.hpp"
#include "pathctl/sim/scenarios.hpp"
#include "pathctl/sim/adversarial.hpp"
#include "sim_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;

namespace {

// A controller that replays a fixed command, reports goal_reached after
// `goal_after` steps, and can be told to return NaN at some step.
template <class Model>
struct Scripted {
  using S = typename Model::Scalar;
  using Output = pathctl::Output<typename Model::Command, S>;
  struct State {
    int k{0};
  };
  typename Model::Command cmd{};
  int goal_after{1000000};
  int nan_at{-1};
  Output operator()(const Observation<S>&, const Polyline<S>&, State& st) const {
    Output o;
    o.command = cmd;
    if (st.k == nan_at) {
      auto a = cmd.to_array();
      a[0] = std::numeric_limits<S>::quiet_NaN();
      o.command = Model::Command::from_array(a);
    }
    if (st.k >= goal_after) o.status = Status::goal_reached;
    ++st.k;
    return o;
  }
};

}  // namespace

TEMPLATE_TEST_CASE("An ideal plant equals the model's exact integration", "[sim][plant]", float, double) {
  using S = TestType;
  Rng rng(60);
  for (int c = 0; c < pathctl_test::count(10); ++c) {
    sim::PlantParams<SkidSteer<S>> p;
    p.truth = SkidSteer<S>(IcrParams<S>::vinyl(), {S(10), S(1e6)});
    p.substeps = 1 + c % 5;
    auto plant = sim::Plant<SkidSteer<S>>::create(p, {Pose2<S>{S(1), S(2), S(0.3)}}, S(0.02));
    REQUIRE(plant.ok());
    auto x = p.truth.make_state({S(1), S(2), S(0.3)});
    for (int k = 0; k < 200; ++k) {
      const TreadSpeeds<S> cmd{rng.uniform<S>(-2, 2), rng.uniform<S>(-2, 2)};
      plant->step(cmd);
      x = p.truth.integrate(x, cmd, S(0.02));
      REQUIRE(plant->true_state().pose.x == Approx(x.pose.x).margin(pathctl_test::tol<S>(1e-9, 1e-3)));
      REQUIRE(plant->true_state().pose.y == Approx(x.pose.y).margin(pathctl_test::tol<S>(1e-9, 1e-3)));
      REQUIRE(std::abs(angle_diff(plant->true_state().pose.theta, x.pose.theta)) < pathctl_test::tol<S>(1e-9, 1e-3));
      // measurement without noise is the truth
      REQUIRE(plant->measured().pose.x == plant->true_state().pose.x);
    }
  }
}

TEMPLATE_TEST_CASE("A step through the lag reaches 63 % at tau", "[sim][plant]", float, double) {
  using S = TestType;
  sim::PlantParams<Unicycle<S>> p;
  typename Unicycle<S>::Limits lim = pathctl_test::robot<Unicycle<S>>().limits();
  lim.max_accel = S(1e6);  // no rate limit
  p.truth = Unicycle<S>(pathctl_test::robot<Unicycle<S>>().params(), lim);
  p.with_lag(S(0.2));
  p.substeps = 20;
  const S dt = S(0.01);
  auto plant = sim::Plant<Unicycle<S>>::create(p, {}, dt);
  REQUIRE(plant.ok());
  const int steps = static_cast<int>(std::lround(0.2 / 0.01));
  for (int k = 0; k < steps; ++k) plant->step({S(1), S(0)});
  REQUIRE(plant->applied().v == Approx(S(1) - std::exp(S(-1))).margin(1e-4));  // 0.632
  for (int k = 0; k < 200; ++k) plant->step({S(1), S(0)});
  REQUIRE(plant->applied().v == Approx(S(1)).margin(1e-4));
}

TEMPLATE_TEST_CASE("A delay of N periods shifts the response by exactly N periods", "[sim][plant]", float, double) {
  using S = TestType;
  for (int N : {0, 1, 3}) {
    sim::PlantParams<Bicycle<S>> p;
    p.delay_periods = N;
    typename Bicycle<S>::Limits lim = pathctl_test::robot<Bicycle<S>>().limits();
    lim.max_accel = S(1e6);
    lim.max_steer_rate = S(1e6);
    p.truth = Bicycle<S>(pathctl_test::robot<Bicycle<S>>().params(), lim);
    auto plant = sim::Plant<Bicycle<S>>::create(p, {}, S(0.02));
    REQUIRE(plant.ok());
    for (int k = 0; k < 10; ++k) {
      plant->step({S(1), S(0.2)});
      // The command of step k acts in step k + N.
      const bool acting = k >= N;
      REQUIRE(plant->applied().v == Approx(acting ? S(1) : S(0)));
      REQUIRE(plant->measured().steering == Approx(acting ? S(0.2) : S(0)));
    }
  }
}

TEMPLATE_TEST_CASE("Rate and magnitude limits hold in the plant", "[sim][plant]", float, double) {
  using S = TestType;
  sim::PlantParams<Bicycle<S>> p;  // default limits: steer 0.5 rad, steer rate 1.5 rad/s
  p.truth = pathctl_test::robot<Bicycle<S>>();
  auto plant = sim::Plant<Bicycle<S>>::create(p, {}, S(0.02));
  REQUIRE(plant.ok());
  S prev = 0;
  for (int k = 0; k < 50; ++k) {
    plant->step({S(5), S(2)});
    const S steer = plant->measured().steering;
    REQUIRE(steer - prev <= S(1.5) * S(0.02) + S(1e-6));
    REQUIRE(steer <= S(0.5) + S(1e-6));
    REQUIRE(plant->applied().v <= S(1.5) + S(1e-6));
    prev = steer;
  }
  REQUIRE(prev == Approx(S(0.5)));
}

TEMPLATE_TEST_CASE("Noise is seeded: same seed same trace, other seed other trace", "[sim][plant]", float, double) {
  using S = TestType;
  auto trace = [](std::uint64_t seed) {
    sim::PlantParams<SkidSteer<S>> p;
    p.truth = pathctl_test::robot<SkidSteer<S>>();
    p.pose_sigma_xy = S(0.05);
    p.pose_sigma_theta = S(0.01);
    p.twist_sigma_v = S(0.02);
    p.seed = seed;
    auto plant = sim::Plant<SkidSteer<S>>::create(p, {}, S(0.02)).value();
    std::vector<S> v;
    for (int k = 0; k < 100; ++k) {
      plant.step({S(1), S(1.2)});
      v.push_back(plant.measured().pose.x);
      v.push_back(plant.measured().twist.vx);
    }
    return v;
  };
  REQUIRE(trace(7) == trace(7));
  REQUIRE(trace(7) != trace(8));
}

TEMPLATE_TEST_CASE("Pose jumps offset the measurement for their duration only", "[sim][plant]", float, double) {
  using S = TestType;
  sim::PlantParams<Unicycle<S>> p;
  p.truth = pathctl_test::robot<Unicycle<S>>();
  p.jumps.push_back({S(0.5), S(0.2), Pose2<S>{S(0.62), S(0.62), S(0)}});
  auto plant = sim::Plant<Unicycle<S>>::create(p, {}, S(0.02)).value();
  int jumped = 0;
  for (int k = 0; k < 60; ++k) {
    plant.step({S(0.5), S(0)});
    const S d = distance(plant.measured().pose.position(), plant.true_state().pose.position());
    if (d > S(0.8)) ++jumped;
    else REQUIRE(d < S(1e-5));
  }
  REQUIRE(jumped == 10);  // 0.2 s at 50 Hz
}

TEMPLATE_TEST_CASE("Speed-dependent slip moves the ICR outwards in turns", "[sim][plant]", float, double) {
  using S = TestType;
  sim::PlantParams<SkidSteer<S>> p;
  p.truth = SkidSteer<S>(IcrParams<S>::grass(), {S(10), S(1e6)});
  p.slip_x = S(0.05);
  p.slip_y = S(0.1);
  auto slip = sim::Plant<SkidSteer<S>>::create(p, {}, S(0.02)).value();
  p.slip_x = p.slip_y = S(0);
  auto none = sim::Plant<SkidSteer<S>>::create(p, {}, S(0.02)).value();
  for (int k = 0; k < 50; ++k) {
    slip.step({S(1), S(3)});
    none.step({S(1), S(3)});
  }
  // Larger |x_icr| gives a larger lateral slide; larger track a smaller yaw rate.
  REQUIRE(std::abs(slip.true_twist().vy) > std::abs(none.true_twist().vy));
  REQUIRE(std::abs(slip.true_twist().omega) < std::abs(none.true_twist().omega));
}

TEMPLATE_TEST_CASE("Invalid plant parameters are rejected with a message", "[sim][bad-input]", float, double) {
  using S = TestType;
  using P = sim::PlantParams<SkidSteer<S>>;
  using Pl = sim::Plant<SkidSteer<S>>;
  const P base = pathctl_test::ideal_plant<SkidSteer<S>>();
  P p = base;
  p.with_lag(S(-0.1));
  auto r = Pl::create(p, {}, S(0.02));
  REQUIRE_FALSE(r.ok());
  REQUIRE(r.message().find("tau") != std::string::npos);
  P q = base;
  REQUIRE(Pl::create(q, {}, S(0)).message().find("dt") != std::string::npos);  // zero rate
  REQUIRE_FALSE(Pl::create(q, {}, -S(1)).ok());
  REQUIRE_FALSE(Pl::create(q, {}, std::numeric_limits<S>::quiet_NaN()).ok());
  P n = base;
  n.pose_sigma_xy = std::numeric_limits<S>::quiet_NaN();
  REQUIRE(Pl::create(n, {}, S(0.02)).message().find("pose_sigma_xy") != std::string::npos);
  P d = base;
  d.delay_periods = -1;
  REQUIRE_FALSE(Pl::create(d, {}, S(0.02)).ok());
  P s = base;
  s.substeps = 0;
  REQUIRE_FALSE(Pl::create(s, {}, S(0.02)).ok());
  P bad_truth = base;
  bad_truth.truth = pathctl_test::robot_with<SkidSteer<S>>(IcrParams<S>{S(0), S(0.3), S(0.3), S(1), S(1)});
  REQUIRE(Pl::create(bad_truth, {}, S(0.02)).message().find("y_icr") != std::string::npos);
  REQUIRE_FALSE(Pl::create(q, {Pose2<S>{std::numeric_limits<S>::infinity(), S(0), S(0)}}, S(0.02)).ok());
}

TEMPLATE_TEST_CASE("Metrics match hand-computed traces", "[sim][metrics]", float, double) {
  using S = TestType;
  // A unicycle driven parallel to a straight path 0.2 m to its left at
  // 1 m/s for 100 steps: |e| = 0.2 everywhere, speed 1 after the first step.
  const auto path = shapes::line<S>(S(50)).value();
  sim::PlantParams<Unicycle<S>> p;
  p.truth = pathctl_test::robot<Unicycle<S>>();
  auto plant = sim::Plant<Unicycle<S>>::create(p, {Pose2<S>{S(0), S(0.2), S(0)}}, S(0.02)).value();
  Scripted<Unicycle<S>> c;
  c.cmd = {S(1), S(0)};
  c.goal_after = 100;
  sim::RunConfig<S> cfg;
  cfg.footprint.length = S(0.4);
  cfg.footprint.width = S(0.2);
  cfg.obstacles.push_back(sim::Obstacle<S>::circle({S(1.5), S(0.6)}, S(0.1)));
  const auto r = sim::run(c, plant, path, cfg);
  const auto& m = r.metrics;
  REQUIRE(m.completed);
  REQUIRE(m.stop_reason == "goal");
  REQUIRE(r.trace.size() == 101);
  REQUIRE(m.mean_abs_error == Approx(S(0.2)).margin(1e-5));
  REQUIRE(m.rms_error == Approx(S(0.2)).margin(1e-5));
  REQUIRE(m.max_abs_error == Approx(S(0.2)).margin(1e-5));
  REQUIRE(m.mean_error == Approx(S(0.2)).margin(1e-5));
  REQUIRE(m.std_error == Approx(S(0)).margin(1e-3));
  // Speed: the unicycle's default 2 m/s^2 acceleration limit ramps the
  // speed by 0.04 m/s per step: rows k = 0..99 see min(1, 0.04 k), whose
  // mean is (0.04 (1 + ... + 25) + 74) / 100 = 0.87.
  REQUIRE(m.mean_speed == Approx(S(0.87)).margin(1e-4));
  REQUIRE(m.max_speed == Approx(S(1)));
  REQUIRE(m.time == Approx(S(2.0)).margin(1e-4));
  // Clearance: the robot (0.4 x 0.2 at y = 0.2, top edge y = 0.3) passes
  // below the circle (bottom y = 0.5): 0.2 m at closest.
  REQUIRE(m.min_clearance == Approx(S(0.2)).margin(1e-3));
  REQUIRE(m.collisions == 0);
  REQUIRE(m.nan_count == 0);

  // Drive through the obstacle: one collision, clearance <= 0.
  auto plant2 = sim::Plant<Unicycle<S>>::create(p, {Pose2<S>{S(0), S(0.6), S(0)}}, S(0.02)).value();
  const auto r2 = sim::run(c, plant2, path, cfg);
  REQUIRE(r2.metrics.collisions == 1);
  REQUIRE(r2.metrics.min_clearance <= S(0));
  REQUIRE(r2.metrics.mean_abs_error == Approx(S(0.6)).margin(1e-5));
}

TEMPLATE_TEST_CASE("The runner stops at a non-finite command and reports it", "[sim][bad-input]", float, double) {
  using S = TestType;
  const auto path = shapes::line<S>(S(50)).value();
  auto plant = sim::Plant<Unicycle<S>>::create(pathctl_test::ideal_plant<Unicycle<S>>(), {}, S(0.02)).value();
  Scripted<Unicycle<S>> c;
  c.cmd = {S(1), S(0)};
  c.nan_at = 30;
  const auto r = sim::run(c, plant, path, {});
  REQUIRE_FALSE(r.metrics.completed);
  REQUIRE(r.metrics.nan_count == 1);
  REQUIRE(r.metrics.final_status == Status::numerical_error);
  REQUIRE(r.metrics.stop_reason.find("non-finite") != std::string::npos);
  REQUIRE(r.trace.size() == 31);
  // A stalled controller is stopped too.
  Scripted<Unicycle<S>> still;
  auto plant2 = sim::Plant<Unicycle<S>>::create(pathctl_test::ideal_plant<Unicycle<S>>(), {}, S(0.02)).value();
  sim::RunConfig<S> cfg;
  cfg.stall_time = S(2);
  const auto r2 = sim::run(still, plant2, path, cfg);
  REQUIRE(r2.metrics.stop_reason == "stalled");
}

TEMPLATE_TEST_CASE("The runner drives sub-paths in order with fresh states", "[sim][runner]", float, double) {
  using S = TestType;
  const std::vector<Vec2<S>> wp{{0, 0}, {3, 0}, {6, 0}, {4, 0}, {2, 0}};
  const auto subs = split_at_cusps<S>(wp).value();
  REQUIRE(subs.size() == 2);
  auto plant = sim::Plant<Unicycle<S>>::create(pathctl_test::ideal_plant<Unicycle<S>>(), {}, S(0.02)).value();
  typename PurePursuit<Unicycle<S>>::Params pp;
  pp.cruise.speed = S(0.8);
  const auto r = sim::run(PurePursuit<Unicycle<S>>(pathctl_test::robot<Unicycle<S>>(), pp), plant, subs, {});
  REQUIRE(r.metrics.completed);
  REQUIRE(r.metrics.distance == Approx(S(10)));
  REQUIRE(plant.true_state().pose.x == Approx(S(2)).margin(0.1));
  bool reversed = false;
  for (const auto& row : r.trace) reversed = reversed || (row.subpath == 1 && row.speed < S(-0.3));
  REQUIRE(reversed);
}

TEST_CASE("Traces export to CSV with a header", "[sim][csv]") {
  const auto path = shapes::line<double>(5).value();
  auto plant = sim::Plant<SkidSteer<double>>::create(pathctl_test::ideal_plant<SkidSteer<double>>(), {}, 0.02).value();
  const auto r = sim::run(PurePursuit<SkidSteer<double>>(pathctl_test::robot<SkidSteer<double>>()), plant, path, {});
  const std::string file = "test_sim_trace.csv";
  REQUIRE(r.write_csv(file));
  std::ifstream f(file);
  std::string header, first;
  std::getline(f, header);
  std::getline(f, first);
  REQUIRE(header.rfind("t,x,y,theta,x_meas,y_meas,theta_meas,v_left,v_right,v_cmd", 0) == 0);
  int commas = 0;
  for (char ch : first) commas += ch == ',';
  int hcommas = 0;
  for (char ch : header) hcommas += ch == ',';
  REQUIRE(commas == hcommas);
  std::remove(file.c_str());
}

TEST_CASE("Scenarios have the thesis's lengths and valid plants", "[sim][scenarios]") {
  namespace sc = pathctl::sim::scenarios;
  using I = IcrParams<double>;
  REQUIRE(sc::reference<double>().length() == Approx(5 * 22.15).epsilon(1e-4));
  REQUIRE(sc::summit_field<double>().length() == Approx(159.83).epsilon(1e-4));
  REQUIRE(sc::summit_lemniscate<double>(I::vinyl(), I::vinyl()).length() == Approx(110.77).epsilon(1e-4));
  REQUIRE(sc::rmp440<double>(false).length() == Approx(98.65).epsilon(1e-4));
  REQUIRE(sc::rmp440<double>(true).length() == Approx(98.65).epsilon(1e-4));
  REQUIRE(sc::rmp440_large<double>().length() == Approx(400.14).epsilon(1e-4));
  REQUIRE(sc::chapter5_oval<double>().length() == Approx(99.15).epsilon(1e-4));
  REQUIRE(sc::chapter5_oval<double>().obstacles.size() == 3);
  const auto ref = sc::reference<double>();
  REQUIRE(ref.rate_hz == 50);
  REQUIRE(ref.plant.delay_periods == 1);
  REQUIRE(ref.plant.tau[0] == 0.15);
  REQUIRE(ref.plant.truth.limits().max_tread_speed == 3.0);
  REQUIRE(ref.max_omega == 1.5);
  REQUIRE(ref.plant.pose_sigma_xy == 0);
  REQUIRE(sc::rmp440<double>(true).plant.truth.limits().max_tread_speed == 8.0);
  REQUIRE(sc::reference<double>(I::vinyl(), I::grass()).plant.truth.params().y_icr_r == -0.35);
  REQUIRE(ref.make_plant().ok());
  const auto u = sc::u_curve(sim::robots::gloin<Bicycle<double>>(), sim::robots::gloin_footprint<double>(true));
  REQUIRE(u.make_plant().ok());
  REQUIRE(u.obstacles.size() == 1);
  // The planted obstacle is outside the apex of the curve, clear of the path.
  REQUIRE(u.route.front().project_global(u.obstacles.front().center).distance == Approx(0.6).margin(1e-3));
}

TEST_CASE("A comparison reports every run and writes pictures", "[sim][comparison]") {
  sim::Experiment<Unicycle<double>> ex;
  ex.scenario = sim::scenarios::lemniscate(pathctl_test::robot<Unicycle<double>>(), Footprint<double>{}, 1);
  ex.speeds = {0.5, 1.0};
  ex.controllers.push_back({"pp", [](const sim::Scenario<Unicycle<double>>& s, double v) {
                              PurePursuit<Unicycle<double>>::Params p;
                              p.cruise.speed = v;
                              return sim::AnyController<Unicycle<double>>("pp", PurePursuit<Unicycle<double>>(s.nominal, p));
                            },
                            "pure pursuit, the test's variant"});
  sim::Comparison cmp(".");
  cmp.run(ex);
  REQUIRE(cmp.rows().size() == 2);
  for (const auto& r : cmp.rows()) {
    REQUIRE(r.m.completed);
    REQUIRE(r.m.laps == Approx(1.0).epsilon(1e-3));
    REQUIRE(r.m.mean_abs_error < 0.05);
  }
  REQUIRE(cmp.rows()[1].m.mean_speed > cmp.rows()[0].m.mean_speed);
  const auto files = cmp.write_pictures();
  REQUIRE(files.size() == 3);
  for (const auto& f : files) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    REQUIRE(ss.str().rfind("<svg", 0) == 0);
    REQUIRE(ss.str().find("</svg>") != std::string::npos);
    std::remove(f.c_str());
  }
}

namespace {
std::size_t count_of(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("Figures: a non-finite point breaks the line, captions wrap, panels stay separate", "[sim][svg][issue20]") {
  sim::Figure f("t", "x", "y", false);
  const double nan = std::nan("");
  f.line({0, 1, 2, nan, 3, 4}, {0, 1, 0, nan, 1, 0}, "#000", 1.0, "broken");
  f.line({0, 1}, {0, 1}, "#111", 1.0, "whole");
  f.points({1.0}, {2.0}, "#222", 3.0, "did not complete", true);
  f.text(1.0, 1.0, "obstacle");
  f.caption(std::string(300, 'a') + " " + std::string(50, 'b'));
  const std::string svg = f.str();
  CHECK(count_of(svg, "<polyline") == 3);  // two strokes for the broken line, one for the other
  CHECK(svg.find("nan") == std::string::npos);
  CHECK(svg.find(">obstacle</text>") != std::string::npos);
  CHECK(count_of(svg, "<path d=") == 2);  // the hollow marker's cross, in the plot and in the legend
  CHECK(count_of(svg, "font-size=\"11\"") == 2);  // the caption in two lines
  const std::string both = sim::panels({f, f}, 2, "two", "caption");
  CHECK(count_of(both, "<svg ") == 3);
  CHECK(both.find("id=\"plot0\"") != std::string::npos);
  CHECK(both.find("id=\"plot1\"") != std::string::npos);
  CHECK(both.find("url(#plot1)") != std::string::npos);
  CHECK(both.find("\"plot\"") == std::string::npos);
}

TEST_CASE("Plant terrain changes switch the true model at their time", "[sim][plant]") {
  using S = double;
  sim::PlantParams<SkidSteer<S>> pp;
  pp.truth = sim::robots::summit_xl(IcrParams<S>::grass());
  pp.changes = {{1.0, sim::robots::summit_xl(IcrParams<S>::gravel())}};
  auto plant = sim::Plant<SkidSteer<S>>::create(pp, pp.truth.make_state({}), 0.02).value();
  const TreadSpeeds<S> cmd{0.5, 1.5};
  for (int k = 0; k < 40; ++k) plant.step(cmd);
  const S w_grass = plant.true_twist().omega;
  REQUIRE(plant.truth().params().y_icr_l == Approx(IcrParams<S>::grass().y_icr_l));
  for (int k = 0; k < 40; ++k) plant.step(cmd);
  const S w_gravel = plant.true_twist().omega;
  REQUIRE(plant.truth().params().y_icr_l == Approx(IcrParams<S>::gravel().y_icr_l));
  // Same treads, other ICR: another yaw rate (omega = (v_r - v_l) / (y_l - y_r) scaled by alpha).
  const auto expect = [&](const IcrParams<S>& p) {
    return sim::robots::summit_xl(p).body_twist(SkidSteer<S>::State{}, cmd).omega;
  };
  REQUIRE(w_grass == Approx(expect(IcrParams<S>::grass())).epsilon(1e-6));
  REQUIRE(w_gravel == Approx(expect(IcrParams<S>::gravel())).epsilon(1e-6));
  REQUIRE(std::abs(w_grass - w_gravel) > 1e-3);
  // Out-of-order change times are rejected with a message.
  pp.changes.push_back({0.5, pp.truth});
  REQUIRE(pp.check().code == Status::invalid_params);
}

TEST_CASE("Moving obstacles are scanned and counted as collisions; the target's body is not scanned", "[sim][runner]") {
  using S = double;
  const auto path = shapes::line<S>(20.0).value();
  sim::PlantParams<Unicycle<S>> pp;
  pp.truth = pathctl_test::robot<Unicycle<S>>();
  auto plant = sim::Plant<Unicycle<S>>::create(pp, pp.truth.make_state({}), 0.02).value();
  sim::RunConfig<S> cfg;
  cfg.max_time = 30;
  // A pedestrian crossing the line at x = 6 when a 1 m/s robot gets there.
  cfg.moving_obstacles = [](S t, std::vector<sim::Obstacle<S>>& out) {
    out.push_back(sim::Obstacle<S>::circle({6.0, 1.0 * (t - 6.0)}, 0.3));
  };
  std::size_t max_scan = 0;
  struct Probe {
    PurePursuit<Unicycle<S>> pp;
    std::size_t* max_scan;
    using State = PurePursuit<Unicycle<S>>::State;
    using Output = PurePursuit<Unicycle<S>>::Output;
    Output operator()(const Observation<S>& o, const Polyline<S>& p, State& st) const {
      if (o.obstacles) *max_scan = std::max(*max_scan, o.obstacles->size());
      return pp(o, p, st);
    }
  };
  PurePursuit<Unicycle<S>>::Params ppar;
  ppar.cruise.speed = 1.0;
  const Probe probe{PurePursuit<Unicycle<S>>(pathctl_test::robot<Unicycle<S>>(), ppar), &max_scan};
  const auto r = sim::run(probe, plant, path, cfg);
  REQUIRE(max_scan > 0);
  REQUIRE(r.metrics.collisions == 1);
  // As the target's body it still collides but is not in the scan.
  cfg.target_body = cfg.moving_obstacles;
  cfg.moving_obstacles = nullptr;
  max_scan = 0;
  auto plant2 = sim::Plant<Unicycle<S>>::create(pp, pp.truth.make_state({}), 0.02).value();
  const auto r2 = sim::run(probe, plant2, path, cfg);
  REQUIRE(max_scan == 0);
  REQUIRE(r2.metrics.collisions == 1);
}

TEST_CASE("Adversarial scenarios are the courses their names say", "[sim][scenarios][issue13]") {
  const auto robot = pathctl_test::robot<Unicycle<double>>();
  const auto all = sim::scenarios::adversarial(robot, Footprint<double>{});
  REQUIRE(all.size() == 17);
  auto get = [&](const std::string& n) -> const sim::Scenario<Unicycle<double>>& {
    for (const auto& s : all) {
      if (s.name == n) return s;
    }
    FAIL("no scenario " << n);
    return all.front();
  };
  for (const auto& s : all) {
    INFO(s.name);
    REQUIRE(!s.route.empty());
    CHECK(s.start.is_finite());
    CHECK(s.make_plant().ok());
    CHECK(s.max_time >= 60 + 2.5 * s.length() - 1e-9);
  }
  CHECK(get("figure8_60m_5laps").length() == Approx(300).epsilon(1e-3));
  CHECK(get("oval_overlaid_5x").length() == Approx(5 * shapes::oval<double>(8, 3).value().length()).epsilon(1e-6));
  {
    const auto& p = get("near_closed_loop").route.front();
    CHECK(p.length() == Approx(76).epsilon(1e-3));
    CHECK(std::hypot(p.back().x - p.front().x, p.back().y - p.front().y) == Approx(2.2).epsilon(0.01));
  }
  {
    // The pushed loop: the near-closed loop with a 3 m localisation jump
    // back, beside the path's end, for 1.5 s from t = 2 s.
    const auto& sc = get("pushed_near_closed_loop");
    CHECK(sc.route.front().length() == Approx(76).epsilon(1e-3));
    REQUIRE(sc.plant.jumps.size() == 1);
    const auto& j = sc.plant.jumps.front();
    CHECK(j.start == 2.0);
    CHECK(j.duration == 1.5);
    CHECK(std::hypot(j.offset.x, j.offset.y) == Approx(3.0));
    const auto& p = sc.route.front();
    // At t = 2 s the robot is about 1.4 m along (it starts at rest): the
    // measured pose is then nearer to the path's end than to its start.
    const Vec2<double> pushed{sc.start.x + 1.4 * std::cos(sc.start.theta) + j.offset.x,
                              sc.start.y + 1.4 * std::sin(sc.start.theta) + j.offset.y};
    CHECK(p.project_global(pushed).s > 70.0);
  }
  {
    const auto& p = get("runs_back_beside").route.front();
    CHECK(p.back().y == Approx(0.5).margin(1e-3));  // the return leg runs 0.5 m beside the outgoing one
    CHECK(std::abs(wrap_angle(p.back().theta - 3.14159265358979)) < 1e-3);
  }
  for (const auto& [n, v] : {std::pair<const char*, double>{"sine_110m_1e3", 1e3}, {"sine_110m_1e5", 1e5},
                             {"sine_110m_1e6", 1e6}}) {
    const auto& p = get(n).route.front();
    INFO(n << ": " << p.size() << " vertices, " << p.length() << " m");
    CHECK(double(p.size()) > 0.9 * v);
    CHECK(double(p.size()) < 1.1 * v);
    CHECK(p.length() == Approx(110).epsilon(0.05));
  }
  CHECK(get("noisy_waypoints_1km").length() == Approx(1000).epsilon(0.1));
  const auto& cusps = get("cusps").route;
  REQUIRE(cusps.size() == 3);
  CHECK(cusps[0].direction() == Direction::forward);
  CHECK(cusps[1].direction() == Direction::reverse);
  CHECK(cusps[2].direction() == Direction::forward);
  CHECK(get("start_beyond_end").start.x == Approx(23));
  const auto& loop = get("start_near_end_of_loop");
  CHECK(std::hypot(loop.start.x - loop.route.front().back().x, loop.start.y - loop.route.front().back().y) < 1.05);
}

TEST_CASE("Regression: a robot that re-acquires its own pass is not called stalled", "[sim][issue13][defects]") {
  // start_off_path_5m puts the Summit XL 1 m from the oval's far straight
  // and 5 m from its own start: the first projection lands on the far
  // straight (s = 15.2 m), the robot turns towards its start and the
  // projection re-acquires s = 2.2 m. The runner measured progress as the
  // largest s so far, so the next 15 s showed "no progress" and it stopped
  // HBZ as "stalled" (seen failing before the fix); progress is now summed
  // from continuous motion along the reference only.
  const auto robot = sim::robots::summit_xl(IcrParams<double>::grass());
  for (const auto& sc : sim::scenarios::adversarial(robot, sim::robots::summit_xl_footprint<double>())) {
    if (sc.name != "start_off_path_5m") continue;
    Hbz<SkidSteer<double>>::Params p;
    p.v_max = 1.0;
    p.max_omega = sc.max_omega;
    auto plant = sc.make_plant();
    REQUIRE(plant.ok());
    sim::RunConfig<double> cfg = sc.run_config();
    cfg.record_trace = false;
    const auto r = sim::run(sim::AnyController<SkidSteer<double>>("HBZ", Hbz<SkidSteer<double>>(sc.nominal, p)),
                            plant.value(), sc.route, cfg);
    INFO(r.metrics.stop_reason);
    CHECK(r.metrics.completed);
  }
}
