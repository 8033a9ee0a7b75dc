// SPDX-License-Identifier: MIT
// The physics plant (sim/mujoco_plant.hpp, issue 16): every vehicle loads and
// drives; with high friction and gentle turns the physics matches the
// kinematic model it approximates; a robot at rest stays put; a slope holds
// or slides as the friction says; terrain strips and bumps act; the ICR fit
// identifies the physics skid-steer well enough to predict held-out drives
// better than the thesis's preset; one closed-loop HBZ lap per skid-steer
// vehicle; bad files and parameters give clear errors; seeded runs repeat.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "pathctl/control/hbz.hpp"
#include "pathctl/estimate/icr_fit.hpp"
#include "pathctl/model/presets.hpp"
#include "pathctl/sim/calibration.hpp"
#include "pathctl/sim/mujoco_plant.hpp"
#include "pathctl/sim/runner.hpp"
#include "pathctl/sim/scenarios.hpp"

using namespace pathctl;
using S = double;

namespace {

template <class Model>
sim::MujocoPlant<Model> make(const Model& truth, const char* vehicle, const sim::Ground& g = {},
                             typename Model::State x0 = {}) {
  sim::MujocoParams<Model> mp;
  mp.drive.truth = truth;
  mp.vehicle = sim::vehicle_file(vehicle);
  mp.ground = g;
  auto r = sim::MujocoPlant<Model>::create(mp, x0, 0.02);
  INFO(r.message());
  REQUIRE(r.ok());
  return std::move(r).value();
}

sim::Ground on(const sim::Terrain& t) {
  sim::Ground g;
  g.terrain = t;
  return g;
}

/// The same command program on the physics plant and on the kinematic
/// sim::Plant of the same model and limits: the largest position and
/// heading difference over the run.
template <class Model, class Program>
std::pair<double, double> twin_difference(const Model& truth, const char* vehicle, const sim::Terrain& t, Program cmd,
                                          double duration) {
  auto phys = make(truth, vehicle, on(t));
  sim::PlantParams<Model> pp;
  pp.truth = truth;
  auto kin = sim::Plant<Model>::create(pp, truth.make_state({}), 0.02).value();
  double dp = 0, dth = 0;
  for (int k = 0; k * 0.02 < duration; ++k) {
    const auto u = cmd(k * 0.02);
    phys.step(u);
    kin.step(u);
    const Pose2<S> a = phys.true_state().pose, b = kin.true_state().pose;
    dp = std::max(dp, std::hypot(a.x - b.x, a.y - b.y));
    dth = std::max(dth, std::abs(angle_diff(a.theta, b.theta)));
  }
  return {dp, dth};
}

}  // namespace

TEST_CASE("Every vehicle loads, stands still at rest and drives straight", "[mujoco]") {
  auto check = [](auto plant, auto cmd, double v) {
    using P = decltype(plant);
    const Pose2<S> p0 = plant.true_state().pose;
    // At rest with a stop command for 5 s: stays put (the servos hold the wheels).
    for (int k = 0; k < 250; ++k) plant.step(typename P::Command{});
    const Pose2<S> p1 = plant.true_state().pose;
    CHECK(std::hypot(p1.x - p0.x, p1.y - p0.y) < 1e-3);
    CHECK(std::abs(angle_diff(p1.theta, p0.theta)) < 1e-3);
    CHECK(std::abs(plant.true_twist().vx) < 1e-3);
    // Straight at v for 6 s: forward, on the line, at the commanded speed.
    for (int k = 0; k < 300; ++k) plant.step(cmd);
    const Pose2<S> p2 = plant.true_state().pose;
    INFO("x " << p2.x << " y " << p2.y << " theta " << p2.theta << " vx " << plant.true_twist().vx);
    CHECK(plant.error().empty());
    CHECK(p2.x - p1.x > 0.8 * 6 * v);
    CHECK(std::abs(p2.y - p1.y) < 0.01);
    CHECK(std::abs(p2.theta) < 0.01);
    CHECK(plant.true_twist().vx == Approx(v).epsilon(0.03));
    // Noise-free sensors report the truth.
    CHECK(plant.measured().pose.x == plant.true_state().pose.x);
    CHECK(plant.observe().dt == Approx(0.02));
  };
  SECTION("Summit XL class") {
    check(make(presets::summit_xl(IcrParams<S>::grass()), "summit_xl"), TreadSpeeds<S>{1.5, 1.5}, 1.5);
  }
  SECTION("RMP 440 class") { check(make(presets::rmp440<S>(), "rmp440"), TreadSpeeds<S>{4.0, 4.0}, 4.0); }
  SECTION("differential drive with casters") {
    check(make(presets::lab<Unicycle<S>>(), "diff_drive"), UnicycleCommand<S>{1.0, 0.0}, 1.0);
  }
  SECTION("car") { check(make(presets::gloin<Bicycle<S>>(), "car"), SteerCommand<S>{0.8, 0.0}, 0.8); }
}

TEST_CASE("A payload adds mass to the base", "[mujoco]") {
  // 30 kg on the Summit XL class (50 kg): the model's total mass is 80 kg,
  // it still reaches its commanded speed and holds braked on a 0.2 rad
  // grass slope (the servos' 25 N m per wheel hold 4 times the load).
  auto total_mass = [](const mjModel* m) {
    double sum = 0;
    for (int b = 1; b < m->nbody; ++b) sum += m->body_mass[b];
    return sum;
  };
  sim::MujocoParams<SkidSteer<S>> mp;
  mp.drive.truth = presets::summit_xl(IcrParams<S>::grass());
  mp.vehicle = sim::vehicle_file("summit_xl");
  auto bare = sim::MujocoPlant<SkidSteer<S>>::create(mp, {}, 0.02);
  REQUIRE(bare.ok());
  mp.payload = 30;
  auto loaded = sim::MujocoPlant<SkidSteer<S>>::create(mp, {}, 0.02);
  REQUIRE(loaded.ok());
  CHECK(total_mass(bare->mj_model()) == Approx(50.0));
  CHECK(total_mass(loaded->mj_model()) == Approx(80.0));
  for (int k = 0; k < 200; ++k) loaded->step(TreadSpeeds<S>{1.5, 1.5});
  CHECK(loaded->true_twist().vx == Approx(1.5).epsilon(0.03));
  mp.ground.slope = 0.2;
  auto slope = sim::MujocoPlant<SkidSteer<S>>::create(mp, {}, 0.02);
  REQUIRE(slope.ok());
  const double x0 = slope->true_state().pose.x;
  for (int k = 0; k < 150; ++k) slope->step(TreadSpeeds<S>{});
  CHECK(std::abs(slope->true_state().pose.x - x0) < 0.01);
}

TEST_CASE("The physics plant in float", "[mujoco][float]") {
  sim::MujocoParams<SkidSteer<float>> mp;
  mp.drive.truth = presets::summit_xl(IcrParams<float>::grass());
  mp.vehicle = sim::vehicle_file("summit_xl");
  auto r = sim::MujocoPlant<SkidSteer<float>>::create(mp, {}, 0.02f);
  REQUIRE(r.ok());
  for (int k = 0; k < 100; ++k) r->step(TreadSpeeds<float>{1.0f, 1.0f});
  CHECK(r->true_state().pose.x > 1.0f);
  CHECK(r->true_twist().vx == Approx(1.0f).epsilon(0.05));
}

TEST_CASE("High friction, gentle turns: the physics matches the kinematic model", "[mujoco]") {
  // Vinyl (mu 0.8), 0.5 m/s, turns of 0.25 rad/s and less, 20 s (about 10 m):
  // the differential drive stays within 5 cm and 0.02 rad of sim::Plant's
  // exact kinematics with the same drive, the car within 10 cm and 0.05 rad
  // (its Ackermann steering, electronic differential and servo lag).
  SECTION("differential drive") {
    const auto d = twin_difference(presets::lab<Unicycle<S>>(), "diff_drive", sim::Terrain::vinyl(),
                                   [](double t) { return UnicycleCommand<S>{0.5, 0.25 * std::sin(0.3 * t)}; }, 20);
    INFO("position " << d.first << " heading " << d.second);
    CHECK(d.first < 0.05);
    CHECK(d.second < 0.02);
  }
  SECTION("car") {
    const auto d = twin_difference(presets::gloin<Bicycle<S>>(), "car", sim::Terrain::vinyl(),
                                   [](double t) { return SteerCommand<S>{0.5, 0.15 * std::sin(0.3 * t)}; }, 20);
    INFO("position " << d.first << " heading " << d.second);
    CHECK(d.first < 0.10);
    CHECK(d.second < 0.05);
  }
}

TEST_CASE("On a slope a braked robot holds or slides as the friction says", "[mujoco]") {
  // A 0.2 rad slope (uphill +x): holding needs mu > tan(0.2) = 0.203. Grass
  // (0.55) holds the Summit XL with its servos at zero speed; ice (0.1)
  // does not: it slides downhill.
  const auto robot = presets::summit_xl(IcrParams<S>::grass());
  for (const auto& t : {sim::Terrain::grass(), sim::Terrain::ice()}) {
    sim::Ground g = on(t);
    g.slope = 0.2;
    auto p = make(robot, "summit_xl", g);
    const double x0 = p.true_state().pose.x;
    for (int k = 0; k < 150; ++k) p.step(TreadSpeeds<S>{});
    const double dx = p.true_state().pose.x - x0;
    INFO(t.name << ": moved " << dx << " m in 3 s");
    if (t.friction > std::tan(g.slope)) {
      CHECK(std::abs(dx) < 0.01);
    } else {
      // Coulomb sliding at g (sin - mu cos) = 0.99 m/s^2 gives 4.4 m in 3 s;
      // MuJoCo's soft friction cone slides a little faster (5.3 m).
      CHECK(dx < -3.0);
      CHECK(dx > -6.5);
    }
  }
}

TEST_CASE("A terrain strip changes the wheels' contact; bumps lift the vehicle", "[mujoco]") {
  const auto robot = presets::summit_xl(IcrParams<S>::grass());
  SECTION("grass to ice at x = 2 m") {
    sim::Ground g = on(sim::Terrain::grass());
    g.strips.push_back({2.0, sim::Terrain::ice()});
    auto p = make(robot, "summit_xl", g);
    CHECK(std::string(p.terrain_at(1.9).name) == "grass");
    CHECK(std::string(p.terrain_at(2.1).name) == "ice");
    const mjModel* m = p.mj_model();
    auto wheel_friction = [&] {
      double lo = 1e9, hi = 0;
      for (int gi = 0; gi < m->ngeom; ++gi) {
        if (m->geom_priority[gi] == 2) {
          lo = std::min(lo, m->geom_friction[3 * gi]);
          hi = std::max(hi, m->geom_friction[3 * gi]);
        }
      }
      return std::make_pair(lo, hi);
    };
    CHECK(wheel_friction().first == Approx(0.55));
    // Drive onto the ice; the turn that grass allows becomes a slide.
    while (p.true_state().pose.x < 3.0 && p.time() < 10) p.step(TreadSpeeds<S>{1.0, 1.0});
    p.step(TreadSpeeds<S>{1.0, 1.0});
    CHECK(wheel_friction().first == Approx(0.1));
    CHECK(wheel_friction().second == Approx(0.1));
  }
  SECTION("5 cm bumps") {
    sim::Ground g = on(sim::Terrain::grass());
    g.bumps.height = 0.05;
    g.bumps.wavelength = 0.8;
    g.bumps.x_min = 1;
    g.bumps.x_max = 9;
    auto p = make(robot, "summit_xl", g);
    const double z0 = p.height();
    double zmax = z0, zmin = z0;
    while (p.true_state().pose.x < 10 && p.time() < 20) {
      p.step(TreadSpeeds<S>{1.0, 1.0});
      zmax = std::max(zmax, p.height());
      zmin = std::min(zmin, p.height());
    }
    INFO("height " << zmin << " .. " << zmax << " at x " << p.true_state().pose.x);
    CHECK(p.error().empty());
    CHECK(p.true_state().pose.x >= 10);
    CHECK(zmax - z0 > 0.01);
    CHECK(zmax - z0 < 0.06);
  }
}

TEST_CASE("The ICR fit on a physics log predicts held-out drives better than the preset", "[mujoco][icr]") {
  // The calibration manoeuvre of docs/calibration.md (2 minutes at up to
  // 1.5 m/s) on the physics Summit XL on grass with pose noise 1 cm /
  // 0.005 rad and encoder noise 2 cm/s; fit_icr; then a held-out drive
  // (other curvatures and speeds) re-integrated over 10 s windows from the
  // logged treads: the fitted model's drift must be under half the
  // preset's (IcrParams::grass(), the thesis's eq. 4.59) and the plain
  // differential drive's.
  auto sc = sim::scenarios::reference<S>();
  sc.plant.pose_sigma_xy = 0.01;
  sc.plant.pose_sigma_theta = 0.005;
  sc.plant.twist_sigma_v = 0.02;
  auto plant = sim::physics_plant(sc, sim::vehicle_file("summit_xl"), on(sim::Terrain::grass()));
  REQUIRE(plant.ok());
  const SkidSteer<S> commander(IcrParams<S>::differential(0.6), sc.plant.truth.limits());
  const auto log = sim::record_calibration_log(plant.value(), commander, sim::calibration_manoeuvre<S>(1.5, 2));
  const auto fit = fit_icr(log);
  INFO(fit.message());
  REQUIRE(fit.ok());
  CHECK(fit->well_determined);
  // Held out: a fresh plant, other curvatures and speeds.
  sc.plant.seed = 7;
  auto held = sim::physics_plant(sc, sim::vehicle_file("summit_xl"), on(sim::Terrain::grass()));
  REQUIRE(held.ok());
  const auto test = sim::record_calibration_log(held.value(), commander, sim::held_out_manoeuvre<S>(1.5));
  const auto drift = [&](const IcrParams<S>& q) {
    return sim::reintegration_drift(SkidSteer<S>(q, sc.plant.truth.limits()), test, 10.0);
  };
  const double fitted = drift(fit->params), preset = drift(IcrParams<S>::grass()),
               diff = drift(IcrParams<S>::differential(0.47));
  INFO("10 s drift: fitted " << fitted << " m, preset " << preset << " m, differential " << diff << " m; fitted y_l "
                             << fit->params.y_icr_l << " y_r " << fit->params.y_icr_r);
  CHECK(fitted < 0.5 * preset);
  CHECK(fitted < 0.5 * diff);
}

TEST_CASE("One closed-loop HBZ lap per skid-steer vehicle", "[mujoco][hbz]") {
  // HBZ with the thesis's gains and the preset ICR parameters (not the
  // physics's) completes the reference lemniscate on the Summit XL at
  // 1 m/s and the RMP 440 oval at 2 m/s.
  auto lap = [](const sim::Scenario<SkidSteer<S>>& sc, const char* vehicle, double v, double max_mean) {
    Hbz<SkidSteer<S>>::Params p;
    p.v_max = v;
    p.max_omega = sc.max_omega;
    p.gains.zeta = sc.hbz_zeta;
    auto plant = sim::physics_plant(sc, sim::vehicle_file(vehicle), on(sim::Terrain::grass()));
    REQUIRE(plant.ok());
    auto cfg = sc.run_config();
    cfg.record_trace = false;
    const auto r = sim::run(Hbz<SkidSteer<S>>(sc.nominal, p), plant.value(), sc.route, cfg);
    INFO(sc.name << " " << r.metrics.stop_reason << " mean " << r.metrics.mean_abs_error << " max "
                 << r.metrics.max_abs_error);
    CHECK(r.metrics.completed);
    CHECK(r.metrics.mean_abs_error < max_mean);
    CHECK(r.metrics.nan_count == 0);
  };
  lap(sim::scenarios::reference<S>(), "summit_xl", 1.0, 0.06);
  lap(sim::scenarios::rmp440<S>(false), "rmp440", 2.0, 0.2);
}

TEST_CASE("Bad vehicle files and parameters give clear errors", "[mujoco][errors]") {
  const auto robot = presets::summit_xl(IcrParams<S>::grass());
  auto error_of = [&](const std::string& file, double dt = 0.02) {
    sim::MujocoParams<SkidSteer<S>> mp;
    mp.drive.truth = robot;
    mp.vehicle = file;
    auto r = sim::MujocoPlant<SkidSteer<S>>::create(mp, {}, dt);
    CHECK_FALSE(r.ok());
    CHECK(r.status() == Status::invalid_params);
    return r.message();
  };
  auto write = [](const char* name, const std::string& text) {
    const std::string path = std::string("mujoco_test_") + name + ".xml";
    std::ofstream(path) << text;
    return path;
  };
  CHECK_THAT(error_of("no/such/file.xml"), Catch::Contains("cannot read vehicle file 'no/such/file.xml'"));
  CHECK_THAT(error_of(write("not_mjcf", "hello")), Catch::Contains("not an MJCF file"));
  const std::string broken = write("broken", "<mujoco><worldbody><body name=\"base\"><geom type=\"sphere\"</mujoco>");
  CHECK_THAT(error_of(broken), Catch::Contains(broken) && Catch::Contains("MJCF error"));
  const std::string nobase =
      write("nobase", "<mujoco><worldbody><body name=\"b\"><freejoint/><geom size=\"0.1\"/></body></worldbody></mujoco>");
  CHECK_THAT(error_of(nobase), Catch::Contains("no body named \"base\""));
  const std::string noact = write(
      "noact", "<mujoco><custom><numeric name=\"wheel_radius\" data=\"0.1\"/></custom><worldbody><body name=\"base\">"
               "<freejoint/><geom size=\"0.1\"/></body></worldbody></mujoco>");
  CHECK_THAT(error_of(noact), Catch::Contains("no joint actuators named \"left*\" and \"right*\""));
  const std::string noradius =
      write("noradius", "<mujoco><worldbody><body name=\"base\"><freejoint/><geom size=\"0.1\"/></body></worldbody></mujoco>");
  CHECK_THAT(error_of(noradius), Catch::Contains("no positive numeric \"wheel_radius\""));
  CHECK_THAT(error_of(sim::vehicle_file("summit_xl"), 0.021), Catch::Contains("not a whole number of physics steps"));
  // Field checks name the field.
  sim::MujocoParams<SkidSteer<S>> mp;
  mp.drive.truth = robot;
  mp.vehicle = sim::vehicle_file("summit_xl");
  mp.ground.terrain.friction = -1;
  CHECK_THAT(to_error(mp.validate()).message, Catch::Contains("friction"));
  mp.ground.terrain.friction = 0.5;
  mp.ground.strips = {{3, sim::Terrain::ice()}, {1, sim::Terrain::grass()}};
  CHECK_THAT(to_error(mp.validate()).message, Catch::Contains("strips.x"));
  mp.ground.strips.clear();
  mp.drive.slip_x = 0.1;
  CHECK_THAT(to_error(mp.validate()).message, Catch::Contains("slip"));
  // The car needs its geometry.
  sim::MujocoParams<Bicycle<S>> mc;
  mc.drive.truth = presets::gloin<Bicycle<S>>();
  mc.vehicle = sim::vehicle_file("summit_xl");
  auto rc = sim::MujocoPlant<Bicycle<S>>::create(mc, {}, 0.02);
  CHECK_THAT(rc.message(), Catch::Contains("no positive numeric \"wheelbase\""));
}

TEST_CASE("Seeded physics runs with noise repeat exactly", "[mujoco]") {
  auto run = [] {
    sim::MujocoParams<SkidSteer<S>> mp;
    mp.drive.truth = presets::summit_xl(IcrParams<S>::grass());
    mp.drive.with_lag(0.1);
    mp.drive.delay_periods = 2;
    mp.drive.pose_sigma_xy = 0.02;
    mp.drive.twist_sigma_v = 0.05;
    mp.drive.seed = 42;
    mp.vehicle = sim::vehicle_file("summit_xl");
    auto p = sim::MujocoPlant<SkidSteer<S>>::create(mp, {}, 0.02).value();
    std::vector<double> out;
    for (int k = 0; k < 200; ++k) {
      p.step(TreadSpeeds<S>{0.8, 1.2});
      out.push_back(p.measured().pose.x);
      out.push_back(p.measured().wheels.left);
      out.push_back(p.true_state().pose.theta);
    }
    return out;
  };
  const auto a = run(), b = run();
  CHECK(a == b);
}
