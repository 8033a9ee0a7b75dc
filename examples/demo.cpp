// pathctl demo: pure pursuit drives each kinematic model twice around the
// 22.15 m lemniscate of Bernoulli from an offset start, prints a table of
// cross-track errors and writes a picture of path and driven trajectories.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/svg.hpp"

using namespace pathctl;

namespace {

struct Row {
  std::string model;
  double mean_err, max_err, mean_speed, time;
  bool goal;
  std::vector<double> x, y;
};

template <class Model>
Row drive(const Model& m, const Polyline<double>& path, double speed) {
  typename PurePursuit<Model>::Params p;
  p.speed = speed;
  const PurePursuit<Model> controller(m, p);
  typename PurePursuit<Model>::State st;
  auto x = m.make_state({0.4, -0.3, -0.3});
  Row r{Model::name, 0, 0, 0, 0, false, {}, {}};
  double sum = 0, vsum = 0;
  int n = 0, steps = 0;
  const double dt = 0.02;
  for (; steps < 200000; ++steps) {
    Observation<double> o;
    o.pose = x.pose;
    o.steering = steering_of(x);
    o.dt = dt;
    const auto out = controller(o, path, st);
    r.x.push_back(x.pose.x);
    r.y.push_back(x.pose.y);
    if (out.status == Status::goal_reached) {
      r.goal = true;
      break;
    }
    const double e = std::abs(out.diag.y_e);
    sum += e;
    r.max_err = std::max(r.max_err, e);
    vsum += std::abs(m.body_twist(x, out.command).vx);
    ++n;
    x = m.integrate(x, out.command, dt);
  }
  r.mean_err = n ? sum / n : 0;
  r.mean_speed = n ? vsum / n : 0;
  r.time = steps * dt;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out_dir = argc > 1 ? argv[1] : ".";
  const auto path = shapes::lemniscate<double>(22.15, 2).value();
  std::vector<Row> rows;
  rows.push_back(drive(Unicycle<double>{}, path, 1.0));
  rows.push_back(drive(SkidSteer<double>{}, path, 1.0));
  rows.push_back(drive(Bicycle<double>{}, path, 1.0));
  rows.push_back(drive(BiSteer<double>{}, path, 1.0));
  rows.push_back(drive(Omni<double>{}, path, 1.0));

  std::printf("pathctl %s demo: pure pursuit, 2 laps of a 22.15 m lemniscate, 1.0 m/s, 50 Hz\n",
              version());
  std::printf("%-12s %10s %10s %12s %8s %6s\n", "model", "mean|e| m", "max|e| m", "mean v m/s",
              "time s", "goal");
  for (const auto& r : rows) {
    std::printf("%-12s %10.3f %10.3f %12.2f %8.1f %6s\n", r.model.c_str(), r.mean_err, r.max_err,
                r.mean_speed, r.time, r.goal ? "yes" : "NO");
  }
  sim::Figure fig("Pure pursuit on every model", "x [m]", "y [m]", true);
  std::vector<double> px, py;
  for (const auto& q : path.points()) {
    px.push_back(q.x);
    py.push_back(q.y);
  }
  fig.line(px, py, "#000000", 3.0, "reference", "6,4");
  for (std::size_t i = 0; i < rows.size(); ++i) fig.line(rows[i].x, rows[i].y, sim::palette(i), 1.2, rows[i].model);
  const std::string file = out_dir + "/demo_pure_pursuit.svg";
  if (!fig.save(file)) {
    std::fprintf(stderr, "cannot write %s\n", file.c_str());
    return 1;
  }
  std::printf("picture: %s\n", file.c_str());
  for (const auto& r : rows) {
    if (!r.goal) return 1;
  }
  return 0;
}
