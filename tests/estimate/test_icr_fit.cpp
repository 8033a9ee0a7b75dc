// SPDX-License-Identifier: MIT
// Tests for estimate/icr_fit.hpp: recovery of the true ICR parameters from
// simulated calibration drives on every terrain preset (noise, lag, a pose
// jump), honest uncertainty on a straight-only drive, the Jacobian against
// finite differences, and bad logs and CSV files.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <sstream>

#include "pathctl/sim/sim.hpp"
#include "test_support.hpp"

using namespace pathctl;
using S = double;

namespace {

// A calibration drive of `minutes` on the plant with the given truth (the
// conditions of sim::simulated_calibration_log).
std::vector<IcrLogSample<S>> drive(const SkidSteer<S>& truth, bool straight, S minutes, std::uint64_t seed) {
  return sim::simulated_calibration_log(truth, straight, minutes, seed);
}

}  // namespace

TEST_CASE("The fit recovers the true ICR parameters on every terrain preset", "[icr-fit]") {
  struct Case {
    const char* name;
    SkidSteer<S> truth = pathctl_test::robot<SkidSteer<S>>();
  };
  const Case cases[] = {{"grass", sim::robots::summit_xl(IcrParams<S>::grass())},
                        {"vinyl", sim::robots::summit_xl(IcrParams<S>::vinyl())},
                        {"macadam", sim::robots::summit_xl(IcrParams<S>::macadam())},
                        {"gravel", sim::robots::summit_xl(IcrParams<S>::gravel())},
                        {"corridor", sim::robots::summit_xl(IcrParams<S>::corridor())},
                        {"rmp440", sim::robots::rmp440(IcrParams<S>::rmp440())}};
  std::uint64_t seed = pathctl_test::seed();
  for (const auto& c : cases) {
    INFO(c.name);
    const auto log = drive(c.truth, false, 3, seed++);
    const auto r = fit_icr(log);
    REQUIRE(r);
    const auto& f = r.value();
    const auto& t = c.truth.params();
    const auto& p = f.params;
    // The documented tolerances: 3 % for alpha and y_icr, 0.03 m for x_icr.
    REQUIRE(std::abs(p.x_icr - t.x_icr) < 0.03);
    REQUIRE(std::abs(p.y_icr_l - t.y_icr_l) < 0.03 * std::abs(t.y_icr_l));
    REQUIRE(std::abs(p.y_icr_r - t.y_icr_r) < 0.03 * std::abs(t.y_icr_r));
    REQUIRE(std::abs(p.alpha_l - t.alpha_l) < 0.03 * t.alpha_l);
    REQUIRE(std::abs(p.alpha_r - t.alpha_r) < 0.03 * t.alpha_r);
    REQUIRE(f.well_determined);
    REQUIRE_FALSE(f.at_bound);
    // Standard deviations are small but not zero, and the errors are within
    // a few of them plus the 1 cm systematic floor of the 50 Hz sampling.
    for (int i = 0; i < 5; ++i) REQUIRE(f.sigma[std::size_t(i)] > 0);
    REQUIRE(std::abs(p.alpha_l - t.alpha_l) < 5 * f.sigma[3] + 0.01);
    REQUIRE(std::abs(p.y_icr_l - t.y_icr_l) < 5 * f.sigma[1] + 0.01);
    // The pose jump was down-weighted, and the fitted model explains the
    // log better than the start did or as well.
    REQUIRE(f.downweighted > 0);
    REQUIRE(f.rms_position <= f.rms_position_initial + 1e-9);
    // Curvature bounds eqs. 4.23 and 4.25 agree with the model's.
    const SkidSteer<S> fitted(p, c.truth.limits());
    REQUIRE(f.c_max == Approx(fitted.max_curvature()));
    REQUIRE(f.c_min == Approx(fitted.min_curvature()));
    REQUIRE(f.sigma_c_max > 0);
  }
}

TEST_CASE("A straight-line-only drive gives large uncertainty, not a confident answer", "[icr-fit]") {
  const auto truth = sim::robots::summit_xl(IcrParams<S>::grass());
  const auto log = drive(truth, true, 2, pathctl_test::seed());
  const auto r = fit_icr(log);
  REQUIRE(r);
  const auto& f = r.value();
  REQUIRE_FALSE(f.well_determined);
  // The track (y_icr) is not observable without turning: its relative
  // standard deviation is large or a parameter sits at its bound.
  const double rel_yl = f.sigma[1] / std::abs(f.params.y_icr_l);
  const double rel_yr = f.sigma[2] / std::abs(f.params.y_icr_r);
  REQUIRE((f.at_bound || std::max(rel_yl, rel_yr) > 0.5));
  // Even undetermined, the result is a valid vehicle (found by fuzzing: exp
  // of the reparametrisation used to round y_icr_l to 0).
  REQUIRE(f.params.y_icr_l >= 1e-3);
  REQUIRE(f.params.y_icr_r <= -1e-3);
  REQUIRE((f.params.alpha_l > 0 && f.params.alpha_l <= 1.5 && f.params.alpha_r > 0 && f.params.alpha_r <= 1.5));
  // And a good drive of the same robot is determined: the test can fail.
  const auto good = fit_icr(drive(truth, false, 3, pathctl_test::seed() + 7));
  REQUIRE(good);
  REQUIRE(good.value().well_determined);
}

TEST_CASE("The fit's Jacobian equals finite differences of its residuals", "[icr-fit][derivatives]") {
  const auto truth = sim::robots::summit_xl(IcrParams<S>::vinyl());
  auto log = drive(truth, false, 0.5, 3);
  log.resize(400);
  IcrFitOptions<S> o;
  std::vector<detail_icr::Window> w{{0, 100}, {100, 250}, {250, 400}};
  const int m = 3 * (99 + 149 + 149);
  std::vector<S> weight(static_cast<std::size_t>(m / 3), 1.0);
  detail_icr::Problem<S> prob(log, w, o, weight, m);
  Eigen::VectorXd u(5);
  u << 0.2, std::log(0.45), std::log(0.4), 0.5, 0.7;
  Eigen::MatrixXd J(m, 5);
  REQUIRE(prob.df(u, J) == 0);
  for (int c = 0; c < 5; ++c) {
    const double h = 1e-6;
    Eigen::VectorXd up = u, um = u, fp(m), fm(m);
    up(c) += h;
    um(c) -= h;
    prob(up, fp);
    prob(um, fm);
    const Eigen::VectorXd fd = (fp - fm) / (2 * h);
    REQUIRE((fd - J.col(c)).cwiseAbs().maxCoeff() < 1e-6 * (1 + J.col(c).cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("Bad logs give a clear error", "[icr-fit][bad-input]") {
  std::vector<IcrLogSample<S>> log;
  auto r = fit_icr(log);
  REQUIRE_FALSE(r);
  REQUIRE(r.error().code == Status::invalid_input);
  REQUIRE(r.message().find("no samples") != std::string::npos);
  log.push_back({0, 1, 1, {}});
  REQUIRE(fit_icr(log).message().find("at least 10") != std::string::npos);
  for (int i = 1; i < 20; ++i) log.push_back({S(0.02) * i, 1, 1, {S(0.02) * i, 0, 0}});
  // Constant time.
  auto same = log;
  same[5].t = same[4].t;
  REQUIRE(fit_icr(same).message().find("time does not increase at sample 5") != std::string::npos);
  // NaN.
  auto bad = log;
  bad[7].v_left = std::numeric_limits<S>::quiet_NaN();
  REQUIRE(fit_icr(bad).message().find("sample 7 is not finite") != std::string::npos);
  // Standing still: nothing to fit.
  std::vector<IcrLogSample<S>> still;
  for (int i = 0; i < 200; ++i) still.push_back({S(0.02) * i, 0, 0, {}});
  auto rs = fit_icr(still);
  REQUIRE_FALSE(rs);
  REQUIRE(rs.error().code == Status::not_found);
  // Bad options.
  IcrFitOptions<S> o;
  o.window = 0;
  REQUIRE(fit_icr(log, o).error().code == Status::invalid_params);
}

TEST_CASE("CSV logs: header checked, clear errors", "[icr-fit][csv][bad-input]") {
  auto parse = [](const std::string& s) {
    std::istringstream in(s);
    return read_icr_log_csv<S>(in);
  };
  {
    auto r = parse("# comment\ntheta,t,x,y,v_left,v_right,extra\n0.1,0,1,2,0.5,0.6,9\n0.2,0.02,1.1,2,0.5,0.6,9\n");
    REQUIRE(r);
    REQUIRE(r.value().size() == 2);
    REQUIRE(r.value()[1].t == 0.02);
    REQUIRE(r.value()[1].pose.theta == 0.2);
    REQUIRE(r.value()[0].v_right == 0.6);
  }
  REQUIRE(parse("").message().find("empty") != std::string::npos);
  REQUIRE(parse("t,v_left,v_right,x,y\n0,0,0,0,0\n").message().find("missing column(s) theta") != std::string::npos);
  REQUIRE(parse("time,v_left,v_right,x,y,theta\n").message().find("missing column(s) t") != std::string::npos);
  REQUIRE(parse("t,v_left,v_right,x,y,theta\n").message().find("no data rows") != std::string::npos);
  REQUIRE(parse("t,v_left,v_right,x,y,theta\n0,0,0,0,0,0\n0,0,0,0,0,0\n").message().find("line 3: time does not increase") !=
          std::string::npos);
  REQUIRE(parse("t,v_left,v_right,x,y,theta\n0,nan,0,0,0,0\n").message().find("column v_left") != std::string::npos);
  REQUIRE(parse("t,v_left,v_right,x,y,theta\n0,1,2,abc,0,0\n").message().find("'abc' is not a finite number") !=
          std::string::npos);
  REQUIRE(parse("t,v_left,v_right,x,y,theta\n0,1,2,3\n").message().find("no value for column y") != std::string::npos);
}

TEST_CASE("The fit converges to the same optimum from poor starts", "[icr-fit]") {
  const auto truth = sim::robots::summit_xl(IcrParams<S>::macadam());
  const auto log = drive(truth, false, 3, pathctl_test::seed() + 3);
  const auto ref = fit_icr(log);
  REQUIRE(ref);
  REQUIRE(ref.value().linear_start);
  for (const IcrParams<S>& start : {IcrParams<S>::differential(0.6), IcrParams<S>::rmp440(), IcrParams<S>{-0.5, 1.0, -0.2, 0.5, 1.2}}) {
    IcrFitOptions<S> o;
    o.linear_start = false;
    o.initial = start;
    const auto r = fit_icr(log, o);
    REQUIRE(r);
    REQUIRE_FALSE(r.value().linear_start);
    const auto& a = r.value().params;
    const auto& b = ref.value().params;
    REQUIRE(a.x_icr == Approx(b.x_icr).margin(1e-4));
    REQUIRE(a.y_icr_l == Approx(b.y_icr_l).margin(1e-4));
    REQUIRE(a.y_icr_r == Approx(b.y_icr_r).margin(1e-4));
    REQUIRE(a.alpha_l == Approx(b.alpha_l).margin(1e-4));
    REQUIRE(a.alpha_r == Approx(b.alpha_r).margin(1e-4));
    REQUIRE(r.value().rms_position_initial > r.value().rms_position);
  }
}
