// SPDX-License-Identifier: MIT
// pathctl_icr_calibrate: identify the ICR parameters of a skid-steered robot
// from a logged drive (docs/calibration.md).
//
//   pathctl_icr_calibrate LOG.csv [OUT_DIR] [--window SECONDS] [--initial PRESET]
//       Fit the log; print the parameters with their standard deviations,
//       the residual and the curvature bounds (eqs. 4.23, 4.25); write
//       OUT_DIR/icr_calibration.svg: the measured trajectory against the
//       tread speeds integrated with the fitted and with the initial
//       parameters. Exit status: 0 fitted and well determined, 3 fitted but
//       not determined by this log (drive more turns), 2 bad input (the
//       message says what and where), 1 usage.
//   pathctl_icr_calibrate --simulate PRESET OUT.csv [--straight] [--minutes M]
//       Write the log of the documented manoeuvre driven by the simulated
//       robot (Summit XL, or RMP 440 for preset rmp440) on that terrain
//       (tread lag 0.15 s, pose noise 1 cm / 0.3 deg, encoder noise 2 cm/s,
//       a 0.58 m localisation jump), to try the tool.
//   pathctl_icr_calibrate --evaluate [OUT_DIR]
//       The evidence of docs/calibration.md: for every preset, simulate,
//       fit, run the online IcrEkf on the same log, and drive the reference
//       lemniscate with HBZ told the true, the fitted, the EKF's and the
//       default parameters.
//
// CSV columns (header required, any order, extra columns ignored): t [s],
// v_left [m/s], v_right [m/s], x [m], y [m], theta [rad].
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/sim.hpp"

using namespace pathctl;
using S = double;

namespace {

bool preset(const std::string& name, IcrParams<S>& p) {
  if (name == "grass") p = IcrParams<S>::grass();
  else if (name == "vinyl") p = IcrParams<S>::vinyl();
  else if (name == "macadam") p = IcrParams<S>::macadam();
  else if (name == "gravel") p = IcrParams<S>::gravel();
  else if (name == "corridor") p = IcrParams<S>::corridor();
  else if (name == "rmp440") p = IcrParams<S>::rmp440();
  else if (name.rfind("differential:", 0) == 0) p = IcrParams<S>::differential(std::atof(name.c_str() + 13));
  else return false;
  return true;
}

SkidSteer<S> robot_for(const std::string& name, const IcrParams<S>& p) {
  return name == "rmp440" ? sim::robots::rmp440(p) : sim::robots::summit_xl(p);
}

std::vector<IcrLogSample<S>> simulate(const SkidSteer<S>& truth, bool straight, S minutes, std::uint64_t seed = 1) {
  return sim::simulated_calibration_log(truth, straight, minutes, seed);
}

// Dead reckoning of the log with parameters p, restarted from the measured
// pose every `anchor` seconds (one polyline per piece); returns the RMS
// position error against the measured poses.
double integrate(const std::vector<IcrLogSample<S>>& log, const IcrParams<S>& p, S anchor,
                 std::vector<std::vector<double>>& xs, std::vector<std::vector<double>>& ys) {
  Pose2<S> q = log.front().pose;
  S t0 = log.front().t;
  xs.push_back({q.x});
  ys.push_back({q.y});
  double sum = 0;
  for (std::size_t i = 1; i < log.size(); ++i) {
    const auto& a = log[i - 1];
    const auto& b = log[i];
    if (b.t - t0 >= anchor) {
      q = a.pose;
      t0 = a.t;
      xs.push_back({q.x});
      ys.push_back({q.y});
    }
    const auto n = detail::icr_step<S, S>(q.x, q.y, q.theta, p.x_icr, p.y_icr_l, p.y_icr_r, p.alpha_l, p.alpha_r,
                                          (a.v_left + b.v_left) / 2, (a.v_right + b.v_right) / 2, b.t - a.t);
    q = {n[0], n[1], wrap_angle(n[2])};
    xs.back().push_back(q.x);
    ys.back().push_back(q.y);
    sum += double(sq(q.x - b.pose.x) + sq(q.y - b.pose.y));
  }
  return std::sqrt(sum / double(log.size() - 1));
}

void print_fit(const IcrFitResult<S>& f) {
  const auto& p = f.params;
  const auto& s = f.sigma;
  auto sd = [](double v) {
    char b[32];
    if (!std::isfinite(v) || v > 1e3) return std::string("(undetermined)");
    std::snprintf(b, sizeof b, "%.4f", v);
    return std::string(b);
  };
  std::printf("  x_icr   = %8.4f m  +- %s\n", p.x_icr, sd(s[0]).c_str());
  std::printf("  y_icr_l = %8.4f m  +- %s\n", p.y_icr_l, sd(s[1]).c_str());
  std::printf("  y_icr_r = %8.4f m  +- %s\n", p.y_icr_r, sd(s[2]).c_str());
  std::printf("  alpha_l = %8.4f    +- %s\n", p.alpha_l, sd(s[3]).c_str());
  std::printf("  alpha_r = %8.4f    +- %s\n", p.alpha_r, sd(s[4]).c_str());
  std::printf("  curvature bounds (eqs. 4.23, 4.25): c_max = %.3f +- %.3f 1/m, c_min = %.3f +- %.3f 1/m\n", f.c_max,
              f.sigma_c_max, f.c_min, f.sigma_c_min);
  std::printf("  residual: %.4f m RMS position, %.4f rad RMS heading (start: %.4f m); %d windows (%d skipped), "
              "%.1f %% of samples down-weighted\n",
              f.rms_position, f.rms_heading, f.rms_position_initial, f.windows, f.windows_skipped,
              100.0 * f.downweighted);
}

int calibrate(const std::string& file, const std::string& out, const IcrFitOptions<S>& opt) {
  std::ifstream in(file);
  if (!in) {
    std::fprintf(stderr, "error: cannot open %s\n", file.c_str());
    return 2;
  }
  auto log = read_icr_log_csv<S>(in);
  if (!log) {
    std::fprintf(stderr, "error: %s: %s\n", file.c_str(), log.message().c_str());
    return 2;
  }
  auto r = fit_icr(log.value(), opt);
  if (!r) {
    std::fprintf(stderr, "error: %s: %s\n", file.c_str(), r.message().c_str());
    return 2;
  }
  const auto& f = r.value();
  std::printf("pathctl ICR calibration of %s (%zu samples, %.1f s)\n", file.c_str(), log.value().size(),
              log.value().back().t - log.value().front().t);
  print_fit(f);
  std::filesystem::create_directories(out);
  sim::Figure fig("Measured trajectory and the tread speeds integrated with the ICR model (restarted every 10 s)",
                  "x [m]", "y [m]", true, 1000, 800);
  std::vector<double> mx, my;
  for (const auto& s : log.value()) {
    mx.push_back(s.pose.x);
    my.push_back(s.pose.y);
  }
  std::vector<std::vector<double>> fx, fy, ix, iy;
  const double e_fit = integrate(log.value(), f.params, 10, fx, fy);
  const double e_init = integrate(log.value(), opt.initial, 10, ix, iy);
  fig.line(mx, my, "#888888", 2.5, "measured");
  for (std::size_t k = 0; k < fx.size(); ++k) fig.line(fx[k], fy[k], sim::palette(0), 1.2, k ? "" : "fitted parameters");
  for (std::size_t k = 0; k < ix.size(); ++k) {
    fig.line(ix[k], iy[k], sim::palette(3), 1.0, k ? "" : "initial parameters", "5,3");
  }
  fig.save(out + "/icr_calibration.svg");
  std::printf("  dead reckoning restarted every 10 s: RMS position error %.3f m with the fitted, %.3f m with the "
              "initial parameters\n",
              e_fit, e_init);
  std::printf("wrote %s/icr_calibration.svg\n", out.c_str());
  if (!f.well_determined) {
    std::printf("warning: the log does not determine the parameters (%s); drive circles of several radii both "
                "ways and figure eights (docs/calibration.md)\n",
                f.at_bound ? "a parameter ended at its bound" : "a standard deviation is above 10 %");
    return 3;
  }
  return 0;
}

// HBZ on the reference lemniscate, told `told`, driven on `truth`.
sim::Metrics<S> hbz_run(const IcrParams<S>& truth, const IcrParams<S>& told) {
  auto sc = sim::scenarios::reference<S>(truth, told);
  Hbz<SkidSteer<S>>::Params hp;
  hp.v_max = 2.0;
  hp.max_omega = sc.max_omega;
  hp.gains.zeta = sc.hbz_zeta;
  auto plant = sc.make_plant().value();
  auto cfg = sc.run_config();
  cfg.record_trace = false;
  return sim::run(Hbz<SkidSteer<S>>(sc.nominal, hp), plant, sc.route, cfg).metrics;
}

int evaluate(const std::string& out) {
  const char* names[] = {"grass", "vinyl", "macadam", "gravel", "corridor", "rmp440"};
  std::printf("pathctl ICR fit: 3-minute calibration drive per preset (lag 0.15 s, pose noise 1 cm / 0.3 deg,\n"
              "encoder noise 2 cm/s, one 0.58 m localisation jump)\n\n");
  std::printf("%-9s %-6s %8s %8s %8s %8s %8s %9s %7s\n", "terrain", "", "x_icr", "y_icr_l", "y_icr_r", "alpha_l",
              "alpha_r", "RMS [m]", "time");
  struct Row {
    std::string name;
    IcrParams<S> truth, fit, ekf;
  };
  std::vector<Row> rows;
  std::uint64_t seed = 11;
  for (const char* n : names) {
    IcrParams<S> t;
    preset(n, t);
    const SkidSteer<S> truth = robot_for(n, t);
    const auto log = simulate(truth, false, 3, seed++);
    const auto t0 = std::chrono::steady_clock::now();
    auto r = fit_icr(log);
    const auto t1 = std::chrono::steady_clock::now();
    if (!r) {
      std::fprintf(stderr, "%s: %s\n", n, r.message().c_str());
      return 2;
    }
    const auto& f = r.value();
    // The online EKF on the same log (its model has alpha = 1, eq. 4.55).
    const IcrEkf<S> ekf;
    auto st = ekf.init(log.front().pose);
    for (std::size_t i = 1; i < log.size(); ++i) {
      ekf.predict(st, {log[i - 1].v_left, log[i - 1].v_right}, log[i].t - log[i - 1].t);
      (void)ekf.update(st, log[i].pose);
    }
    const IcrParams<S> e = ekf.icr(st);
    std::printf("%-9s %-6s %8.3f %8.3f %8.3f %8.3f %8.3f\n", n, "true", t.x_icr, t.y_icr_l, t.y_icr_r, t.alpha_l,
                t.alpha_r);
    std::printf("%-9s %-6s %8.3f %8.3f %8.3f %8.3f %8.3f %9.4f %5.0f ms\n", "", "fit", f.params.x_icr, f.params.y_icr_l,
                f.params.y_icr_r, f.params.alpha_l, f.params.alpha_r, f.rms_position,
                std::chrono::duration<double, std::milli>(t1 - t0).count());
    std::printf("%-9s %-6s %8.3f %8.3f %8.3f %8.3f %8.3f   (sigma)\n", "", "+-", f.sigma[0], f.sigma[1], f.sigma[2],
                f.sigma[3], f.sigma[4]);
    std::printf("%-9s %-6s %8.3f %8.3f %8.3f %8.3f %8.3f\n", "", "EKF", e.x_icr, e.y_icr_l, e.y_icr_r, e.alpha_l,
                e.alpha_r);
    rows.push_back({n, t, f.params, e});
  }
  std::printf("\nHBZ on the reference lemniscate (5 laps, V_m 2 m/s, Summit XL plant on that terrain; the RMP 440\n"
              "preset on the Summit XL body), told the true, fitted, EKF or default (grass) parameters:\n");
  std::printf("%-9s %14s %14s %14s %14s\n", "terrain", "true", "fitted", "EKF", "default grass");
  std::printf("%-9s %14s %14s %14s %14s\n", "", "|e| mean/max", "|e| mean/max", "|e| mean/max", "|e| mean/max");
  for (const auto& r : rows) {
    const auto a = hbz_run(r.truth, r.truth), b = hbz_run(r.truth, r.fit), c = hbz_run(r.truth, r.ekf),
               d = hbz_run(r.truth, IcrParams<S>::grass());
    auto cell = [](const sim::Metrics<S>& m) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.3f/%.3f%s", m.mean_abs_error, m.max_abs_error, m.completed ? "" : "*");
      return std::string(buf);
    };
    std::printf("%-9s %14s %14s %14s %14s\n", r.name.c_str(), cell(a).c_str(), cell(b).c_str(), cell(c).c_str(),
                cell(d).c_str());
  }
  std::printf("(* run not completed)\n");
  // A straight-only drive: what the fit says when it cannot know.
  {
    auto r = fit_icr(simulate(sim::robots::summit_xl(IcrParams<S>::grass()), true, 2, 99));
    if (r) {
      std::printf("\nstraight-line-only drive on grass: well determined: %s\n", r.value().well_determined ? "yes" : "no");
      print_fit(r.value());
    }
  }
  (void)out;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::fprintf(stderr,
                 "usage: pathctl_icr_calibrate LOG.csv [OUT_DIR] [--window S] [--initial PRESET]\n"
                 "       pathctl_icr_calibrate --simulate PRESET OUT.csv [--straight] [--minutes M]\n"
                 "       pathctl_icr_calibrate --evaluate\n"
                 "CSV columns: t, v_left, v_right, x, y, theta (header line required)\n");
    return 1;
  }
  if (args[0] == "--evaluate") return evaluate(args.size() > 1 ? args[1] : "calibration-out");
  if (args[0] == "--simulate") {
    if (args.size() < 3) {
      std::fprintf(stderr, "usage: pathctl_icr_calibrate --simulate PRESET OUT.csv [--straight] [--minutes M]\n");
      return 1;
    }
    IcrParams<S> p;
    if (!preset(args[1], p)) {
      std::fprintf(stderr, "error: unknown preset '%s' (grass, vinyl, macadam, gravel, corridor, rmp440)\n",
                   args[1].c_str());
      return 1;
    }
    bool straight = false;
    S minutes = 3;
    for (std::size_t i = 3; i < args.size(); ++i) {
      if (args[i] == "--straight") straight = true;
      if (args[i] == "--minutes" && i + 1 < args.size()) minutes = std::atof(args[++i].c_str());
    }
    const auto log = simulate(robot_for(args[1], p), straight, minutes);
    std::ofstream o(args[2]);
    o << "t,v_left,v_right,x,y,theta\n";
    o.precision(9);
    for (const auto& s : log) o << s.t << ',' << s.v_left << ',' << s.v_right << ',' << s.pose.x << ',' << s.pose.y << ',' << s.pose.theta << '\n';
    std::printf("wrote %zu samples to %s\n", log.size(), args[2].c_str());
    return o ? 0 : 2;
  }
  std::string out = "calibration-out";
  IcrFitOptions<S> opt;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--window" && i + 1 < args.size()) {
      opt.window = std::atof(args[++i].c_str());
    } else if (args[i] == "--initial" && i + 1 < args.size()) {
      if (!preset(args[++i], opt.initial)) {
        std::fprintf(stderr, "error: unknown preset '%s'\n", args[i].c_str());
        return 1;
      }
    } else if (args[i].rfind("--", 0) == 0) {
      std::fprintf(stderr, "error: unknown option %s\n", args[i].c_str());
      return 1;
    } else {
      out = args[i];
    }
  }
  return calibrate(args[0], out, opt);
}
