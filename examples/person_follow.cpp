// SPDX-License-Identifier: MIT
// pathctl_person_follow: the outdoor person-following system of thesis
// chapter 5 in the simulator. A jogger runs a 1,217 m park route with speed
// changes (running, walking, a stop at a crossing); trees, benches and bins
// stand beside the route and pedestrians cross it just behind the jogger.
// The Summit XL plant (tread lag 0.15 s, one period of delay) drives on
// grass, then gravel, macadam and grass again while the controller keeps its
// grass model. The system is TargetFollower: A* to the jogger at 1 Hz, the
// local planner at 5 Hz and HbzFollow (eqs. 5.2-5.4, desired distance 3 m)
// at 50 Hz. Prints, per section of the route, the following-distance error
// (jogger's minus robot's arc length on the route, minus 3 m), the speeds
// and the clearance; writes the map and the time plots as SVG.
//   pathctl_person_follow [OUT_DIR]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/sim.hpp"

using namespace pathctl;
using S = double;

namespace {

constexpr S kDistance = 3.0;  // desired following distance l [m]
constexpr S kDt = 0.02;

struct Section {
  S from, to;       // route arc length [m]
  S speed;          // jogger speed [m/s]
  const char* what;
};

// The jogger's plan: speed by route section, and one stop.
const std::vector<Section> kSections = {
    {0, 250, 2.2, "jog"},   {250, 450, 2.5, "run"},     {450, 520, 1.2, "walk"}, {520, 800, 2.4, "jog"},
    {800, 950, 1.6, "slow"}, {950, 1080, 3.0, "sprint"}, {1080, 1e9, 2.0, "cool down"},
};
constexpr S kStopAt = 700;   // a crossing: the jogger waits here [m]
constexpr S kStopFor = 6.0;  // [s]

S jogger_speed(S s) {
  for (const auto& sec : kSections) {
    if (s >= sec.from && s < sec.to) return sec.speed;
  }
  return 0;
}

Polyline<S> park_route() {
  shapes::Builder<S> b(0.05);
  b.straight(120).arc(15, pi<S>() / 2).straight(60).arc(10, -pi<S>() / 3).straight(90).arc(12, 2 * pi<S>() / 3);
  b.straight(110).arc(20, pi<S>() / 2).straight(140).arc(8, -pi<S>() / 2).straight(70).arc(18, pi<S>() * 0.75);
  b.straight(160).arc(14, pi<S>() / 2).straight(80).arc(9, -pi<S>() / 2).straight(60).arc(16, pi<S>() / 2);
  b.straight(120);
  return Polyline<S>::create_from_samples(b.samples()).value();
}

// The jogger's arc length at every control period.
std::vector<S> jogger_timeline(const Polyline<S>& route, S start_s, S wait) {
  std::vector<S> s{start_s};
  S stopped = 0;
  S t = 0;
  while (s.back() < route.length() - 0.5) {
    t += kDt;
    S v = t < wait ? 0 : jogger_speed(s.back());
    if (s.back() >= kStopAt && stopped < kStopFor) {
      stopped += kDt;
      v = 0;
    }
    s.push_back(std::min(route.length(), s.back() + v * kDt));
  }
  return s;
}

// Time at which the jogger first reaches s.
S time_at(const std::vector<S>& tl, S s) {
  const auto it = std::lower_bound(tl.begin(), tl.end(), s);
  return kDt * S(it - tl.begin());
}

Vec2<S> offset(const PathPoint<S>& p, S lateral) {
  return {p.x - lateral * std::sin(p.theta), p.y + lateral * std::cos(p.theta)};
}

struct Crossing {
  S s;       // where on the route
  S t0;      // time of crossing the route centre [s]
  S speed;   // walking speed [m/s]
};

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "person-follow-out";
  std::filesystem::create_directories(out);
  const Polyline<S> route = park_route();
  const std::vector<S> tl = jogger_timeline(route, kDistance + 1.0, 2.0);

  // Static obstacles beside the route: trees (0.6 m), benches (1.8 x 0.6 m),
  // bins (0.5 m); 1.3-1.9 m from the centre line, both sides.
  std::vector<sim::Obstacle<S>> obstacles;
  for (S s = 40; s < route.length() - 30; s += 37) {
    const PathPoint<S> p = route.at(s);
    const int k = static_cast<int>(s / 37);
    const S side = (k % 2) ? 1 : -1;
    const S lat = side * (1.3 + 0.15 * S(k % 5));
    if (k % 3 == 0) {
      obstacles.push_back(sim::Obstacle<S>::box(offset(p, lat + side * 0.3), 1.8, 0.6, p.theta));
    } else {
      obstacles.push_back(sim::Obstacle<S>::box(offset(p, lat), k % 3 == 1 ? 0.6 : 0.5, k % 3 == 1 ? 0.6 : 0.5, p.theta));
    }
  }
  // Pedestrians crossing just after the jogger passed (so in front of the robot).
  std::vector<Crossing> crossings;
  for (S s : {180.0, 430.0, 610.0, 905.0, 1130.0, 1380.0}) {
    crossings.push_back({s, time_at(tl, s) + 0.6, 1.3});
  }

  sim::Scenario<SkidSteer<S>> sc = sim::scenarios::reference<S>();
  sc.name = "person_follow";
  sc.route = {route};
  sc.lap_length = 0;
  sc.obstacles = obstacles;
  sc.start = {route.at(0).x, route.at(0).y, route.at(0).theta};
  sc.max_time = S(tl.size()) * kDt + 10;
  // Terrain changes (controller keeps its grass model).
  const S t_gravel = time_at(tl, 400), t_macadam = time_at(tl, 900), t_grass = time_at(tl, 1200);
  sc.plant.changes = {{t_gravel, sim::robots::summit_xl(IcrParams<S>::gravel())},
                      {t_macadam, sim::robots::summit_xl(IcrParams<S>::macadam())},
                      {t_grass, sim::robots::summit_xl(IcrParams<S>::grass())}};
  sc.plant.pose_sigma_xy = 0.01;
  sc.plant.pose_sigma_theta = 0.004;

  auto cfg = sc.run_config();
  cfg.target = [&](S t) {
    const std::size_t i = std::min(tl.size() - 1, static_cast<std::size_t>(std::max<S>(0, t) / kDt + 0.5));
    const S s = tl[i];
    const S v = i + 1 < tl.size() ? (tl[i + 1] - tl[i]) / kDt : 0;
    const PathPoint<S> p = route.at(s);
    return TargetObservation<S>{true, {p.x, p.y, p.theta}, v};
  };
  cfg.moving_obstacles = [&](S t, std::vector<sim::Obstacle<S>>& o) {
    for (const auto& c : crossings) {
      const S lat = c.speed * (t - c.t0);
      if (std::abs(lat) < 8) o.push_back(sim::Obstacle<S>::circle(offset(route.at(c.s), lat), 0.3));
    }
  };
  cfg.target_body = [&](S t, std::vector<sim::Obstacle<S>>& o) {
    const auto tg = cfg.target(t);
    o.push_back(sim::Obstacle<S>::circle(tg.pose.position(), 0.3));
  };

  // The system.
  LocalPlanner<SkidSteer<S>>::Params lp;
  lp.footprint = sc.footprint;
  HbzFollow<SkidSteer<S>>::Params fp;
  fp.hbz.v_max = 3.0;
  fp.hbz.max_omega = sc.max_omega;
  fp.distance = kDistance;
  TargetFollower<SkidSteer<S>>::Params tp;
  tp.astar.robot_radius = sc.footprint.width / 2;
  const TargetFollower<SkidSteer<S>> system(LocalPlanner<SkidSteer<S>>(lp), HbzFollow<SkidSteer<S>>(sc.nominal, fp), tp);

  auto plant = sc.make_plant().value();
  const auto res = sim::run(system, plant, sc.route, cfg);
  const auto& m = res.metrics;

  // Following error along the route, per section.
  struct Acc {
    double sum_abs = 0, max_abs = 0, v = 0, vj = 0, clear = 1e9;
    long n = 0;
  };
  std::vector<Acc> acc(kSections.size());
  std::vector<double> tt, ef, vr, vj, cl;
  double all_abs = 0, all_max = 0;
  long all_n = 0;
  int fallback_steps = 0;
  for (std::size_t k = 0; k < res.trace.size(); ++k) {
    const auto& row = res.trace[k];
    const auto tg = cfg.target(row.t);
    const std::size_t i = std::min(tl.size() - 1, static_cast<std::size_t>(row.t / kDt + 0.5));
    const double e = double(tl[i] - row.s - kDistance);
    fallback_steps += row.status == Status::fallback ? 1 : 0;
    tt.push_back(row.t);
    ef.push_back(e);
    vr.push_back(row.speed);
    vj.push_back(tg.speed);
    cl.push_back(std::min<double>(row.clearance, 3.0));
    if (row.t < 10) continue;  // start-up: the jogger waits 2 s, the robot accelerates
    std::size_t sec = 0;
    while (sec + 1 < kSections.size() && !(row.s < kSections[sec].to)) ++sec;
    Acc& a = acc[sec];
    a.sum_abs += std::abs(e);
    a.max_abs = std::max(a.max_abs, std::abs(e));
    a.v += row.speed;
    a.vj += tg.speed;
    a.clear = std::min<double>(a.clear, row.clearance);
    ++a.n;
    all_abs += std::abs(e);
    all_max = std::max(all_max, std::abs(e));
    ++all_n;
  }

  std::printf("pathctl person following: jogger on a %.0f m park route, Summit XL plant, l = %.1f m\n",
              double(route.length()), kDistance);
  std::printf("terrain: grass, gravel from %.0f s, macadam from %.0f s, grass from %.0f s (controller: grass)\n",
              double(t_gravel), double(t_macadam), double(t_grass));
  std::printf("%zu static obstacles, %zu crossing pedestrians; the jogger stops %.0f s at %.0f m\n\n",
              obstacles.size(), crossings.size(), kStopFor, kStopAt);
  std::printf("%-11s %12s %9s %9s %12s %12s %10s\n", "section", "route [m]", "v_jog", "v_robot", "mean|e_f|",
              "max|e_f|", "clearance");
  for (std::size_t k = 0; k < kSections.size(); ++k) {
    const Acc& a = acc[k];
    if (a.n == 0) continue;
    char range[32];
    std::snprintf(range, sizeof range, "%.0f-%.0f", double(kSections[k].from),
                  std::min<double>(kSections[k].to, route.length()));
    std::printf("%-11s %12s %7.2f   %7.2f   %10.2f m %10.2f m %8.2f m\n", kSections[k].what, range,
                a.vj / double(a.n), a.v / double(a.n), a.sum_abs / double(a.n), a.max_abs, a.clear);
  }
  std::printf("\nall (after 10 s): mean |following error| %.2f m, max %.2f m; mean speed %.2f m/s, max %.2f m/s\n",
              all_n ? all_abs / double(all_n) : 0.0, all_max, double(m.mean_speed), double(m.max_speed));
  std::printf("min clearance %.2f m, collisions %d, distance driven %.0f m of %.0f m, stop: %s\n",
              double(m.min_clearance), m.collisions, double(m.distance), double(route.length()), m.stop_reason.c_str());
  std::printf("stops (local planner blocked, waiting): %d, %.1f s in total\n", m.stops, double(m.blocked_steps) * kDt);
  std::printf("steps on a fallback path (straight global line or tree path): %.1f %%\n",
              res.trace.empty() ? 0.0 : 100.0 * fallback_steps / double(res.trace.size()));

  // Pictures.
  {
    sim::Figure fig("Person following: route, obstacles and the robot", "x [m]", "y [m]", true, 1100, 900);
    std::vector<double> rx, ry, px, py;
    for (Index i = 0; i < route.size(); i += 10) {
      rx.push_back(route.vertex(i).x);
      ry.push_back(route.vertex(i).y);
    }
    fig.line(rx, ry, "#bbbbbb", 3.0, "jogger's route");
    for (const auto& r : res.trace) {
      px.push_back(r.true_pose.x);
      py.push_back(r.true_pose.y);
    }
    fig.line(px, py, sim::palette(0), 1.0, "robot");
    for (std::size_t k = 0; k < obstacles.size(); ++k) {
      sim::draw_obstacle(fig, obstacles[k], "#444444", k == 0 ? "obstacle" : "");
    }
    for (std::size_t k = 0; k < crossings.size(); ++k) {
      const auto a = offset(route.at(crossings[k].s), -6), b = offset(route.at(crossings[k].s), 6);
      fig.line({a.x, b.x}, {a.y, b.y}, sim::palette(3), 1.0, k == 0 ? "pedestrian crossing" : "", "4,3");
    }
    fig.save(out + "/person_follow_map.svg");
  }
  {
    sim::Figure fig("Following-distance error (jogger's minus robot's arc length, minus 3 m)", "t [s]", "e_f [m]",
                    false, 1100, 420);
    fig.line(tt, ef, sim::palette(0), 1.0, "e_f");
    fig.include(0, 0);
    fig.save(out + "/person_follow_error.svg");
  }
  {
    sim::Figure fig("Speed profile", "t [s]", "v [m/s]", false, 1100, 420);
    fig.line(tt, vj, "#999999", 1.5, "jogger");
    fig.line(tt, vr, sim::palette(0), 1.0, "robot");
    fig.include(0, 0);
    fig.save(out + "/person_follow_speed.svg");
  }
  {
    sim::Figure fig("Clearance to the nearest obstacle or person (capped at 3 m)", "t [s]", "clearance [m]", false, 1100,
                    420);
    fig.line(tt, cl, sim::palette(1), 1.0, "footprint clearance");
    fig.include(0, 0);
    fig.save(out + "/person_follow_clearance.svg");
  }
  std::printf("wrote %s/person_follow_{map,error,speed,clearance}.svg\n", out.c_str());
  return m.collisions == 0 && m.distance > 0.95 * route.length() ? 0 : 1;
}
