// SPDX-License-Identifier: MIT
// Validation with static messages (issues 14 and 19): every Params, model,
// footprint and speed structure names the first field that breaks its
// documented range, the rule and the value, without allocating; valid() is
// validate().ok(); a law's validation() names "model" or "params" first.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/sim.hpp"
#include "sim_support.hpp"

using namespace pathctl;

// Issue 40: a law cannot be built without its robot. Not default
// constructible means that neither `Law c;` nor `Law{}` compiles; a law
// from a model (and from a model and Params) does.
template <class Law, class Model>
constexpr bool needs_robot() {
  return !std::is_default_constructible<Law>::value && std::is_constructible<Law, Model>::value &&
         std::is_constructible<Law, Model, typename Law::Params>::value;
}
template <class S>
constexpr bool every_law_needs_robot() {
  return needs_robot<Hbz<SkidSteer<S>>, SkidSteer<S>>() && needs_robot<HbzDynamic<SkidSteer<S>>, SkidSteer<S>>() &&
         needs_robot<HbzFollow<SkidSteer<S>>, SkidSteer<S>>() && needs_robot<Pbr<SkidSteer<S>>, SkidSteer<S>>() &&
         needs_robot<Slpinl<SkidSteer<S>>, SkidSteer<S>>() && needs_robot<Slpinl<Unicycle<S>>, Unicycle<S>>() &&
         needs_robot<Stanley<Bicycle<S>>, Bicycle<S>>() && needs_robot<Stanley<BiSteer<S>>, BiSteer<S>>() &&
         needs_robot<PurePursuit<Omni<S>>, Omni<S>>() && needs_robot<PurePursuit<Bicycle<S>>, Bicycle<S>>() &&
         needs_robot<InputScaling<Unicycle<S>>, Unicycle<S>>() && needs_robot<OrthExp<Omni<S>>, Omni<S>>() &&
         needs_robot<AckermannPid<Bicycle<S>>, Bicycle<S>>() && needs_robot<Ofc<Unicycle<S>>, Unicycle<S>>() &&
         needs_robot<Dwa<Unicycle<S>>, Unicycle<S>>() && needs_robot<PotentialField<Omni<S>>, Omni<S>>();
}
static_assert(every_law_needs_robot<double>(), "a law is default constructible: it must need its robot (issue 40)");
static_assert(every_law_needs_robot<float>(), "a law is default constructible: it must need its robot (issue 40)");

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// `edit(p)` breaks one field of a default `P`; validate() must name `field`
// (and `within`, outermost first, if given) and valid() must be false.
template <class P, class Edit>
void expect_field(Edit edit, const char* field, const char* within0 = "", const char* within1 = "") {
  P p = pathctl_test::valid_default<P>();
  REQUIRE(p.validate().ok());
  REQUIRE(p.valid());
  edit(p);
  const Validation v = p.validate();
  INFO("expected " << field << ", got " << v.field << " (" << v.owner << ")");
  CHECK(v.status == Status::invalid_params);
  CHECK(std::string(v.field) == field);
  CHECK(std::string(v.within[0]) == within0);
  CHECK(std::string(v.within[1]) == within1);
  CHECK(std::strlen(v.rule) > 0);
  CHECK(!p.valid());
}

}  // namespace

TEMPLATE_TEST_CASE("validate(): each Params names the broken field", "[validation]", float, double) {
  using S = TestType;
  const S nan = static_cast<S>(kNaN);
  expect_field<GoalApproach<S>>([&](auto& p) { p.tolerance = S(0); }, "tolerance");
  expect_field<GoalApproach<S>>([&](auto& p) { p.max_decel = nan; }, "max_decel");
  expect_field<Cruise<S>>([&](auto& p) { p.speed = S(-1); }, "speed");
  expect_field<Cruise<S>>([&](auto& p) { p.goal.min_speed = S(-1); }, "min_speed", "goal");
  expect_field<HeuristicSpeed<S>>([&](auto& p) { p.sample_spacing = S(1e-6); }, "sample_spacing");
  expect_field<HeuristicSpeed<S>>([&](auto& p) { p.lookahead = S(2000); }, "lookahead");
  expect_field<SpeedLimit<S>>([&](auto& p) { p.fraction = S(1.5); }, "fraction");
  expect_field<Footprint<S>>([&](auto& p) { p.width = S(0); }, "width");

  using HbzP = typename Hbz<SkidSteer<S>>::Params;
  expect_field<HbzP>([&](auto& p) { p.gains.zeta = S(0); }, "zeta", "gains");
  expect_field<HbzP>([&](auto& p) { p.gains.theta_a = S(2); }, "theta_a", "gains");
  expect_field<HbzP>([&](auto& p) { p.omega_margin = S(1.5); }, "omega_margin");
  expect_field<HbzP>([&](auto& p) { p.goal.tolerance = nan; }, "tolerance", "goal");
  expect_field<typename HbzDynamic<SkidSteer<S>>::Params>([&](auto& p) { p.tau_d = S(0); }, "tau_d");
  expect_field<typename HbzFollow<SkidSteer<S>>::Params>([&](auto& p) { p.min_gap = p.distance; }, "min_gap");
  expect_field<typename HbzFollow<SkidSteer<S>>::Params>([&](auto& p) { p.hbz.gains.gamma = S(-1); },
                                                         "gamma", "hbz", "gains");
  expect_field<typename Slpinl<SkidSteer<S>>::Params>([&](auto& p) { p.k_delta = nan; }, "k_delta");
  expect_field<typename Pbr<SkidSteer<S>>::Params>([&](auto& p) { p.k2 = S(0); }, "k2");
  expect_field<typename Pbr<SkidSteer<S>>::Params>([&](auto& p) { p.ekf.r_xy = S(0); }, "r_xy", "ekf");
  expect_field<typename PurePursuit<Unicycle<S>>::Params>([&](auto& p) { p.lookahead_max = S(0.1); },
                                                          "lookahead_max");
  expect_field<typename PurePursuit<Unicycle<S>>::Params>([&](auto& p) { p.cruise.goal.max_decel = S(0); },
                                                          "max_decel", "cruise", "goal");
  expect_field<typename Stanley<Bicycle<S>>::Params>([&](auto& p) { p.k_soft = S(0); }, "k_soft");
  expect_field<typename InputScaling<Unicycle<S>>::Params>([&](auto& p) { p.k = nan; }, "k");
  expect_field<typename OrthExp<Unicycle<S>>::Params>([&](auto& p) { p.kd = S(-1); }, "kd");
  expect_field<typename AckermannPid<Bicycle<S>>::Params>([&](auto& p) { p.k1 = p.k2 = S(0); }, "k2");
  expect_field<typename AckermannPid<Bicycle<S>>::Params>([&](auto& p) { p.pid.tau_d = S(-1); }, "tau_d", "pid");
  expect_field<typename Pid<S>::Params>([&](auto& p) { p.out_max = p.out_min; }, "out_max");
  expect_field<typename Ofc<Unicycle<S>>::Params>([&](auto& p) { p.max_omega = S(0); }, "max_omega");
  expect_field<typename Dwa<Unicycle<S>>::Params>([&](auto& p) { p.samples_w = 2; }, "samples_w");
  expect_field<typename Dwa<Unicycle<S>>::Params>([&](auto& p) { p.footprint.length = nan; }, "length",
                                                  "footprint");
  expect_field<typename PotentialField<Unicycle<S>>::Params>([&](auto& p) { p.horizon = S(500); }, "horizon");
  expect_field<typename IcrEkf<S>::Params>([&](auto& p) { p.y_icr_l0 = p.y_icr_r0; }, "y_icr_l0");
  expect_field<typename LocalPlanner<Bicycle<S>>::Params>([&](auto& p) { p.depth = 0; }, "depth");
  expect_field<typename LocalPlanner<Bicycle<S>>::Params>([&](auto& p) { p.weights.obstacle = S(-1); }, "weights.obstacle");
  expect_field<typename KinematicAStar<S>::Params>([&](auto& p) { p.heading_bins = 4; }, "heading_bins");
  expect_field<IcrParams<S>>([&](auto& p) { p.y_icr_l = p.y_icr_r; }, "y_icr_l");
}

TEST_CASE("validate(): models, laws and the host message", "[validation]") {
  IcrParams<double> ip = IcrParams<double>::grass();
  ip.alpha_r = 0.0;
  const SkidSteer<double> skid = pathctl_test::robot_with<SkidSteer<double>>(ip);
  CHECK(!skid.valid());
  CHECK(std::string(skid.validate().field) == "alpha_r");
  CHECK(std::string(skid.validate().within[0]) == "params");
  CHECK(skid.check().message == "params.alpha_r (IcrParams) = 0: must be finite and > 0");

  Bicycle<double>::Limits lim = pathctl_test::robot<Bicycle<double>>().limits();
  lim.max_steer = 2.0;
  const Bicycle<double> car({0.5}, lim);
  CHECK(car.check().message == "limits.max_steer (Bicycle) = 2: must be in (0, pi/2)");
  CHECK(!pathctl_test::robot_with<Unicycle<double>>({-1.0}).valid());
  Omni<double>::Limits ol = pathctl_test::robot<Omni<double>>().limits();
  ol.max_omega = 0.0;
  CHECK(std::string(Omni<double>({}, ol).validate().field) == "limits.max_omega");

  // A law: the model first, then the parameters, with the law's own name.
  const Hbz<SkidSteer<double>> bad_model(skid);
  const Validation vm = bad_model.validation();
  CHECK(!bad_model.valid());
  CHECK(std::string(vm.within[0]) == "model");
  CHECK(std::string(vm.within[1]) == "params");
  CHECK(std::string(vm.field) == "alpha_r");
  CHECK(to_error(vm).message == "model.params.alpha_r (IcrParams) = 0: must be finite and > 0");

  PurePursuit<Bicycle<double>>::Params pp;
  pp.cruise.goal.max_decel = kNaN;
  const PurePursuit<Bicycle<double>> law(pathctl_test::robot<Bicycle<double>>(), pp);
  CHECK(to_error(law.validation()).message ==
        "params.cruise.goal.max_decel (GoalApproach) = nan: must be finite and > 0");
  // A valid law reports ok, and its steps are normal.
  const PurePursuit<Bicycle<double>> good(pathctl_test::robot<Bicycle<double>>(), {});
  CHECK(good.validation().ok());
  CHECK(good.valid());
  // An invalid law still answers every step with invalid_params and a stop.
  PurePursuit<Bicycle<double>>::State st;
  const auto path = shapes::line<double>(5.0).value();
  const auto out = law(Observation<double>{}, path, st);
  CHECK(out.status == Status::invalid_params);
  CHECK(out.command.v == 0.0);
}

// Issue 14.2: parameters that cannot be silently wrong.
TEST_CASE("A command reduced by a model limit is flagged; dt has no silent default", "[issue14][limited]") {
  const auto path = shapes::line<double>(20.0).value();
  Observation<double> o;
  o.pose = {0.0, 0.05, 0.0};
  o.dt = 0.02;
  // A Bicycle limited to 1.5 m/s asked for 8 m/s: driven at 1.5 with the flag.
  PurePursuit<Bicycle<double>>::Params fast;
  fast.cruise.speed = 8.0;
  Bicycle<double>::Limits lim = pathctl_test::robot<Bicycle<double>>().limits();
  lim.max_speed = 1.5;
  const Bicycle<double> car({0.5}, lim);
  PurePursuit<Bicycle<double>>::State s1;
  const auto a = PurePursuit<Bicycle<double>>(car, fast)(o, path, s1);
  CHECK(a.status == Status::ok);
  CHECK(a.diag.limited);
  CHECK(a.command.v == Approx(1.5));
  // Within the limits: not flagged.
  PurePursuit<Bicycle<double>>::Params slow;
  slow.cruise.speed = 1.0;
  PurePursuit<Bicycle<double>>::State s2;
  const auto b = PurePursuit<Bicycle<double>>(car, slow)(o, path, s2);
  CHECK(b.status == Status::ok);
  CHECK(!b.diag.limited);
  // HBZ: v_max above the tread limit.
  Hbz<SkidSteer<double>>::Params hp;
  hp.v_max = 5.0;
  const SkidSteer<double> skid = pathctl_test::robot_with<SkidSteer<double>>(IcrParams<double>::grass());
  Hbz<SkidSteer<double>>::State hs;
  CHECK(Hbz<SkidSteer<double>>(skid, hp)(o, path, hs).diag.limited);
  // Observation::dt left unset is invalid input, not 0.02 s.
  Observation<double> unset;
  unset.pose = o.pose;
  CHECK(std::isnan(unset.dt));
  PurePursuit<Bicycle<double>>::State s3;
  CHECK(PurePursuit<Bicycle<double>>(car, slow)(unset, path, s3).status == Status::invalid_input);
}

// Issue 14.2 "no silent robot": a model has no default numbers. A
// default-constructed model is no robot; every law, planner and plant built
// on it refuses to run and says so; an unset field is named.
TEST_CASE("No default robot: a default-constructed model is refused everywhere, naming the field", "[validation][issue14]") {
  const auto robot_field = [](const Validation& v) { return std::string(v.field); };
  CHECK(robot_field(SkidSteer<double>{}.validate()) == "robot");
  CHECK(robot_field(Unicycle<double>{}.validate()) == "robot");
  CHECK(robot_field(Bicycle<double>{}.validate()) == "robot");
  CHECK(robot_field(BiSteer<float>{}.validate()) == "robot");
  CHECK(robot_field(Omni<double>{}.validate()) == "robot");
  CHECK(SkidSteer<double>{}.check().message.find("preset") != std::string::npos);

  // The law: invalid_params with the safe command, and validation() names model.robot.
  const auto path = shapes::line<double>(10.0).value();
  Observation<double> o;
  o.dt = 0.02;
  {
    const Hbz<SkidSteer<double>> law{SkidSteer<double>{}};  // the "no robot" placeholder, passed explicitly
    Hbz<SkidSteer<double>>::State st;
    const auto out = law(o, path, st);
    CHECK(out.status == Status::invalid_params);
    CHECK(out.command.left == 0.0);
    CHECK(out.command.right == 0.0);
    CHECK(std::string(law.validation().within[0]) == "model");
    CHECK(std::string(law.validation().field) == "robot");
  }
  {
    const Stanley<Bicycle<double>> law{Bicycle<double>{}};
    Stanley<Bicycle<double>>::State st;
    CHECK(law(o, path, st).status == Status::invalid_params);
    CHECK(std::string(law.validation().field) == "robot");
  }
  {
    const PurePursuit<Omni<double>> law{Omni<double>{}};
    PurePursuit<Omni<double>>::State st;
    CHECK(law(o, path, st).status == Status::invalid_params);
  }
  // A model built from numbers with one number left out names it.
  Bicycle<double>::Limits lim;
  lim.max_speed = 8.0;
  lim.max_steer = 0.5;
  lim.max_accel = 2.0;  // max_steer_rate left out
  const Bicycle<double> car({2.5}, lim);
  CHECK(std::string(car.validate().field) == "limits.max_steer_rate");
  CHECK(std::string(car.validate().rule).find("given") == 0);
  IcrParams<double> icr = IcrParams<double>::grass();
  icr.alpha_r = unset<double>();
  CHECK(std::string(SkidSteer<double>(icr, presets::summit_xl(IcrParams<double>::grass()).limits()).validate().field) ==
        "alpha_r");
  // A planner on a steered model without a robot refuses to plan.
  CHECK_FALSE(LocalPlanner<Bicycle<double>>({}, Bicycle<double>{}).valid());
  CHECK(LocalPlanner<Bicycle<double>>({}, presets::gloin<Bicycle<double>>()).valid());
  // The presets are robots.
  CHECK(presets::summit_xl(IcrParams<double>::grass()).valid());
  CHECK(presets::rmp440<float>().valid());
  CHECK(presets::arnie<double>().valid());
  CHECK(presets::lab<Unicycle<double>>().valid());
  CHECK(presets::lab<BiSteer<float>>().valid());
}

TEST_CASE("PlantParams::validate() names the field of every rule", "[validation][issue14][sim]") {
  using P = sim::PlantParams<SkidSteer<double>>;
  const auto field = [](const P& p) {
    const Validation v = p.validate();
    return std::string(v.within[0]) + (v.within[0][0] ? "." : "") + v.field;
  };
  P p;
  CHECK(field(p) == "truth.robot");  // no default robot in the simulator either
  CHECK(sim::Plant<SkidSteer<double>>::create(p, {}, 0.02).status() == Status::invalid_params);
  p.truth = presets::summit_xl(IcrParams<double>::grass());
  REQUIRE(p.validate().ok());
  const auto with = [&](auto set) {
    P q = p;
    set(q);
    return field(q);
  };
  CHECK(with([](P& q) { q.tau[1] = -0.1; }) == "tau");
  CHECK(with([](P& q) { q.delay_periods = -1; }) == "delay_periods");
  CHECK(with([](P& q) { q.substeps = 0; }) == "substeps");
  CHECK(with([](P& q) { q.pose_sigma_xy = std::nan(""); }) == "pose_sigma_xy");
  CHECK(with([](P& q) { q.pose_sigma_theta = -1; }) == "pose_sigma_theta");
  CHECK(with([](P& q) { q.twist_sigma_v = -1; }) == "twist_sigma_v");
  CHECK(with([](P& q) { q.twist_sigma_omega = -1; }) == "twist_sigma_omega");
  CHECK(with([](P& q) { q.slip_x = -1; }) == "slip_x");
  CHECK(with([](P& q) { q.slip_y = std::nan(""); }) == "slip_y");
  CHECK(with([](P& q) { q.jumps.push_back({std::nan(""), 1.0, {}}); }) == "jumps.start");
  CHECK(with([](P& q) { q.jumps.push_back({1.0, -1.0, {}}); }) == "jumps.duration");
  CHECK(with([](P& q) { q.jumps.push_back({1.0, 1.0, {std::nan(""), 0.0, 0.0}}); }) == "jumps.offset");
  CHECK(with([&](P& q) { q.changes = {{2.0, p.truth}, {1.0, p.truth}}; }) == "changes.time");
  CHECK(with([](P& q) { q.changes.push_back({1.0, SkidSteer<double>{}}); }) == "changes.truth.robot");
  CHECK(with([](P& q) { q.truth = SkidSteer<double>(IcrParams<double>::grass(), {}); }) == "truth.limits.max_tread_speed");
  P q = p;
  q.substeps = 0;
  CHECK(q.check().message.find("substeps") != std::string::npos);
}

TEST_CASE("RunConfig::validate() names the field; sim::run refuses a bad configuration", "[validation][issue14][sim]") {
  using C = sim::RunConfig<double>;
  CHECK(C{}.validate().ok());
  const auto field = [](auto set) {
    C c;
    set(c);
    const Validation v = c.validate();
    return std::string(v.within[0]) + (v.within[0][0] ? "." : "") + v.field;
  };
  CHECK(field([](C& c) { c.max_time = 0; }) == "max_time");
  CHECK(field([](C& c) { c.stall_time = std::nan(""); }) == "stall_time");
  CHECK(field([](C& c) { c.lap_length = -1; }) == "lap_length");
  CHECK(field([](C& c) { c.sensor_range = 0; }) == "sensor_range");
  CHECK(field([](C& c) { c.scan_spacing = 0; }) == "scan_spacing");
  CHECK(field([](C& c) { c.max_scan_points = 0; }) == "max_scan_points");
  CHECK(field([](C& c) { c.footprint.width = 0; }) == "footprint.width");
  CHECK(field([](C& c) { c.obstacles.push_back(sim::Obstacle<double>::circle({std::nan(""), 0.0}, 0.3)); }) ==
        "obstacles");
  // The runner stops at once with invalid_params and says why.
  auto plant = sim::Plant<Unicycle<double>>::create(pathctl_test::ideal_plant<Unicycle<double>>(), {}, 0.02).value();
  C bad;
  bad.scan_spacing = -1;
  const auto path = shapes::line<double>(5.0).value();
  const auto r = sim::run(PurePursuit<Unicycle<double>>(presets::lab<Unicycle<double>>(), {}), plant,
                          std::vector<Polyline<double>>{path}, bad);
  CHECK(r.metrics.final_status == Status::invalid_params);
  CHECK(r.metrics.stop_reason.find("scan_spacing") != std::string::npos);
  CHECK(!r.metrics.completed);
}
