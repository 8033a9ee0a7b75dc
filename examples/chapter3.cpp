// SPDX-License-Identifier: MIT
// pathctl_chapter3: the chapter 3 experiment in the simulator. The U-curve
// with an obstacle planted outside its apex, driven five times (five noise
// seeds) by the orthogonal-exponential approach with a constant speed v_n
// (the original approach of Mojaev and Zell) and with the heuristic
// longitudinal control of eq. 3.10 (the thesis's proposal), for the
// omnidirectional robot (v_n 1.3 m/s, looking at the obstacle), the
// bi-steerable robot (0.7 m/s) and the Ackermann robot (0.6 m/s). Prints
// tables in the form of Tables 3.1-3.3 (e_max, e_avg, sigma, v_max, v_avg
// averaged over the runs, and the change in percent) with the obstacle
// hits, and writes the driven paths of the runs as SVG.
//   pathctl_chapter3 [OUT_DIR]
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/sim.hpp"

using namespace pathctl;

namespace {

struct Row {
  double e_max = 0, e_avg = 0, sigma = 0, v_max = 0, v_avg = 0;
  double clearance = 1e9;
  int hits = 0, runs = 0;
};

template <class Model, class Law>
Row drive(const sim::Scenario<Model>& base, const Law& law, sim::Figure& fig, const char* colour, const char* label) {
  Row row;
  for (int run = 0; run < 5; ++run) {
    sim::Scenario<Model> sc = base;
    sc.plant.pose_sigma_xy = 0.01;
    sc.plant.pose_sigma_theta = 0.005;
    sc.plant.seed = 100 + std::uint64_t(run);
    auto plant = sc.make_plant().value();
    const auto r = sim::run(law, plant, sc.route, sc.run_config());
    const auto& m = r.metrics;
    row.e_max += m.max_abs_error / 5;
    row.e_avg += m.mean_error / 5;
    row.sigma += m.std_error / 5;
    row.v_max += m.max_speed / 5;
    row.v_avg += m.mean_speed / 5;
    row.hits += m.collisions > 0 ? 1 : 0;
    row.clearance = std::min(row.clearance, m.min_clearance);
    ++row.runs;
    std::vector<double> x, y;
    for (const auto& t : r.trace) {
      x.push_back(t.true_pose.x);
      y.push_back(t.true_pose.y);
    }
    fig.line(x, y, colour, 1.0, run == 0 ? label : "");
  }
  return row;
}

void print(const char* title, const Row& a, const Row& b) {
  auto pct = [](double o, double p, bool lower_better) {
    const double d = std::abs(o) > 1e-12 ? (o - p) / std::abs(o) * 100.0 : 0.0;
    return lower_better ? d : -d;
  };
  std::printf("\n%s\n", title);
  std::printf("%-10s %10s %10s %10s %10s %10s %6s %10s\n", "", "e_max[cm]", "e_avg[cm]", "sigma[cm]", "v_max[m/s]",
              "v_avg[m/s]", "hits", "clear[cm]");
  std::printf("%-10s %10.2f %10.2f %10.2f %10.2f %10.2f %4d/5 %10.1f\n", "original", 100 * a.e_max, 100 * a.e_avg,
              100 * a.sigma, a.v_max, a.v_avg, a.hits, 100 * a.clearance);
  std::printf("%-10s %10.2f %10.2f %10.2f %10.2f %10.2f %4d/5 %10.1f\n", "proposed", 100 * b.e_max, 100 * b.e_avg,
              100 * b.sigma, b.v_max, b.v_avg, b.hits, 100 * b.clearance);
  std::printf("%-10s %10.1f %10.1f %10.1f %10.1f %10.1f\n", "Delta[%]", pct(a.e_max, b.e_max, true),
              pct(std::abs(a.e_avg), std::abs(b.e_avg), true), pct(a.sigma, b.sigma, true),
              std::abs(pct(a.v_max, b.v_max, true)), std::abs(pct(a.v_avg, b.v_avg, true)));
}

template <class Model>
void experiment(const char* title, const char* file, const sim::Scenario<Model>& sc, double v_n,
                const std::string& out) {
  typename OrthExp<Model>::Params p;
  p.cruise.speed = v_n;
  p.heading_mode = HeadingMode::look_at;
  p.look_at = sc.look_at;
  const OrthExp<Model> original(sc.nominal, p);
  const auto proposed = with_speed_policy(original, HeuristicSpeed<double>{});
  sim::Figure fig(std::string(title) + ": five runs, original (red) and proposed (blue)", "x [m]", "y [m]", true);
  std::vector<double> rx, ry;
  for (const auto& q : sc.route.front().points()) {
    rx.push_back(q.x);
    ry.push_back(q.y);
  }
  fig.line(rx, ry, "#000000", 2.0, "reference", "6,4");
  for (std::size_t k = 0; k < sc.obstacles.size(); ++k) {
    sim::draw_obstacle(fig, sc.obstacles[k], "#b22222", k == 0 ? "obstacle (0.3 m box)" : "", "obstacle");
  }
  const Row a = drive(sc, original, fig, "#d62728", "original (constant v_n)");
  const Row b = drive(sc, proposed, fig, "#1f77b4", "proposed (eq. 3.10)");
  print(title, a, b);
  fig.save(out + "/" + file);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : ".";
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  namespace sc = sim::scenarios;
  namespace rb = sim::robots;
  std::printf("pathctl chapter 3: U-curve with a planted obstacle, five runs each (averages)\n");
  experiment("omnidirectional (Table 3.1), v_n = 1.3 m/s", "chapter3_omni.svg",
             sc::u_curve(rb::arnie<double>(), rb::arnie_footprint<double>()), 1.3, out);
  experiment("bi-steerable (Table 3.2), v_n = 0.7 m/s", "chapter3_bi_steer.svg",
             sc::u_curve(rb::gloin<BiSteer<double>>(), rb::gloin_footprint<double>(false)), 0.7, out);
  experiment("Ackermann (Table 3.3), v_n = 0.6 m/s", "chapter3_ackermann.svg",
             sc::u_curve(rb::gloin<Bicycle<double>>(), rb::gloin_footprint<double>(true)), 0.6, out);
  std::printf("\npictures: %s/chapter3_*.svg\n", out.c_str());
  return 0;
}
