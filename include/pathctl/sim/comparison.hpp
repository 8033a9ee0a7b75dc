// SPDX-License-Identifier: MIT
// pathctl::sim - controller comparisons: run sets of controllers over
// scenarios and a sweep of commanded speeds, print tables shaped like the
// thesis's Tables 3.1-3.3 and 4.1-4.2, write traces and pictures.
//
// Used by examples/compare.cpp (any selection) and examples/demo.cpp (the
// flagship selection); controllers join by adding a ControllerEntry.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "pathctl/sim/any_controller.hpp"
#include "pathctl/sim/parallel.hpp"
#include "pathctl/sim/runner.hpp"
#include "pathctl/sim/scenarios.hpp"
#include "pathctl/sim/svg.hpp"

namespace pathctl {
namespace sim {

/// A named way to build a controller for a scenario at a commanded speed.
template <class Model>
struct ControllerEntry {
  std::string name;  ///< display name: a plain name (variants as "LAW, what differs")
  std::function<AnyController<Model>(const Scenario<Model>&, double speed)> make;  ///< builds the controller for a scenario and a commanded speed [m/s]
  std::string note;  ///< what the variant is, one short sentence for the figures' caption ("" for none)
};

/// One scenario with the controllers and commanded speeds to compare.
template <class Model>
struct Experiment {
  Scenario<Model> scenario;  ///< the scenario
  std::vector<ControllerEntry<Model>> controllers;  ///< the laws compared
  std::vector<double> speeds;  ///< commanded speeds [m/s]
  std::string label;  ///< table caption; the scenario name when empty
};

/// One run of a comparison.
struct ResultRow {
  std::string experiment;  ///< experiment name
  std::string controller;  ///< controller name
  double v_cmd{0};  ///< commanded speed [m/s]
  Metrics<double> m;  ///< metrics of the run
  std::vector<double> x;  ///< decimated true trajectory, x [m]
  std::vector<double> y;  ///< decimated true trajectory, y [m]
  std::vector<double> s;  ///< arc length of each sample [m]
  std::vector<double> e;  ///< cross-track error of each sample [m]
};

/// Collects the runs of experiments and reports them.
class Comparison {
 public:
  /// Traces go to `out_dir` (CSV per run) when `write_traces`; pictures are
  /// written by `write_pictures`.
  explicit Comparison(std::string out_dir = ".", bool write_traces = false)
      : out_(std::move(out_dir)), traces_(write_traces) {}

  /// Run every controller of `ex` at every speed on the scenario's plant.
  template <class Model>
  void run(const Experiment<Model>& ex) {
    run(ex, [](const Scenario<Model>& sc) { return sc.make_plant(); });
  }

  /// The same on the plants `make_plant(scenario)` returns (a Result of
  /// sim::Plant or of any plant with its interface: the physics plant of
  /// sim/mujoco_plant.hpp), one fresh plant per run.
  template <class Model, class MakePlant>
  void run(const Experiment<Model>& ex, MakePlant&& make_plant) {
    using S = typename Model::Scalar;
    const std::string label = ex.label.empty() ? ex.scenario.name : ex.label;
    order_.push_back(label);
    std::vector<double> rx, ry;
    for (const auto& sub : ex.scenario.route) {
      for (const auto& q : sub.points()) {
        rx.push_back(double(q.x));
        ry.push_back(double(q.y));
      }
    }
    reference_[label] = {rx, ry};
    for (const auto& o : ex.scenario.obstacles) {
      Obstacle<double> d;
      d.kind = o.kind == Obstacle<S>::Kind::circle ? Obstacle<double>::Kind::circle : Obstacle<double>::Kind::box;
      d.center = {double(o.center.x), double(o.center.y)};
      d.radius = double(o.radius);
      d.half_x = double(o.half_x);
      d.half_y = double(o.half_y);
      d.angle = double(o.angle);
      obstacles_[label].push_back(d);
    }
    for (const auto& entry : ex.controllers) {
      if (!entry.note.empty()) notes_[label][entry.name] = entry.note;
    }
    // One job per (controller, speed), on threads_ threads; the rows keep
    // the order of the sequential loop, so output does not depend on it.
    const std::size_t nv = ex.speeds.size(), jobs = ex.controllers.size() * nv;
    std::vector<ResultRow> rows(jobs);
    parallel_for(jobs, threads_, [&](std::size_t j) {
      const auto& entry = ex.controllers[j / nv];
      const double v = ex.speeds[j % nv];
      ResultRow& row = rows[j];
      row.experiment = label;
      row.controller = entry.name;
      row.v_cmd = v;
      auto plant = make_plant(ex.scenario);
      if (!plant) {
        row.m.stop_reason = "plant: " + plant.message();
        return;
      }
      const AnyController<Model> c = entry.make(ex.scenario, v);
      RunConfig<S> cfg = ex.scenario.run_config();
      const RunResult<S> r = sim::run(c, plant.value(), ex.scenario.route, cfg);
      row.m = convert(r.metrics);
      const std::size_t step = std::max<std::size_t>(1, r.trace.size() / 1200);
      for (std::size_t i = 0; i < r.trace.size(); i += step) {
        row.x.push_back(double(r.trace[i].true_pose.x));
        row.y.push_back(double(r.trace[i].true_pose.y));
        row.s.push_back(double(r.trace[i].s));
        row.e.push_back(double(r.trace[i].error));
      }
      if (traces_) {
        char name[256];
        std::snprintf(name, sizeof name, "%s/%s_%s_%.2f.csv", out_.c_str(), label.c_str(), entry.name.c_str(), v);
        r.write_csv(sanitize(name));
      }
    });
    for (auto& row : rows) rows_.push_back(std::move(row));
  }

  /// Run the jobs of run() on `n` threads (0: the machine's cores; the
  /// default 1 runs them in the calling thread). The controllers' make()
  /// and the plant factory are then called from several threads at once.
  void set_threads(unsigned n) noexcept { threads_ = n; }

  /// Every result row so far.
  const std::vector<ResultRow>& rows() const { return rows_; }

  /// Print one table per experiment: commanded speed, mean/max speed,
  /// mean/max |e|, signed mean and sigma of e, laps, completion, collisions.
  void print_tables(std::FILE* f) const {
    for (const auto& label : order_) {
      std::fprintf(f, "\n%s\n", label.c_str());
      std::fprintf(f, "%-22s %6s %7s %7s %8s %8s %8s %8s %6s %5s %4s %s\n", "controller", "v_cmd",
                   "v_mean", "v_max", "|e|mean", "|e|max", "e_avg", "sigma", "laps", "done", "hit", "note");
      for (const auto& r : rows_) {
        if (r.experiment != label) continue;
        const auto& m = r.m;
        char laps[16] = "-";
        if (m.laps > 0) std::snprintf(laps, sizeof laps, "%.2f", m.laps);
        std::fprintf(f, "%-22s %6.2f %7.2f %7.2f %8.3f %8.3f %8.3f %8.3f %6s %5s %4d %s\n",
                     r.controller.c_str(), r.v_cmd, m.mean_speed, m.max_speed, m.mean_abs_error,
                     m.max_abs_error, m.mean_error, m.std_error, laps, m.completed ? "yes" : "no",
                     m.collisions, m.completed ? "" : m.stop_reason.c_str());
      }
    }
  }

  /// Write, per experiment: the driven paths at the highest commanded
  /// speed (one panel per controller, over the reference, obstacles
  /// labelled), the error along the path at that speed (the line broken
  /// where the reported progress jumps, e.g. a re-acquisition), and mean |e|
  /// against mean speed per controller (runs that did not complete drawn as
  /// crossed-out circles, the line broken there). Returns the files written.
  std::vector<std::string> write_pictures() const {
    std::vector<std::string> files;
    for (const auto& label : order_) {
      std::vector<std::string> ctrls;
      double vmax = 0;
      for (const auto& r : rows_) {
        if (r.experiment != label) continue;
        if (std::find(ctrls.begin(), ctrls.end(), r.controller) == ctrls.end()) ctrls.push_back(r.controller);
        vmax = std::max(vmax, r.v_cmd);
      }
      const std::string caption = caption_of(label, ctrls);
      std::vector<Figure> panels_of_paths, panels_of_error;
      double emin = 0, emax = 0;  // one error range for every panel
      for (const auto& r : rows_) {
        if (r.experiment != label || r.v_cmd != vmax) continue;
        for (double e : r.e) {
          if (std::isfinite(e)) {
            emin = std::min(emin, e);
            emax = std::max(emax, e);
          }
        }
      }
      Figure sweep(label + ": error against mean speed", "mean speed [m/s]", "mean |e| [m]", false);
      sweep.caption(caption);
      sweep.include(0, 0);
      bool any_incomplete = false;
      for (std::size_t i = 0; i < ctrls.size(); ++i) {
        std::vector<double> sx, sy, fx, fy;
        for (const auto& r : rows_) {
          if (r.experiment != label || r.controller != ctrls[i]) continue;
          const bool done = r.m.completed;
          sx.push_back(done ? r.m.mean_speed : std::nan(""));
          sy.push_back(done ? r.m.mean_abs_error : std::nan(""));
          if (!done && std::isfinite(r.m.mean_speed) && std::isfinite(r.m.mean_abs_error)) {
            fx.push_back(r.m.mean_speed);
            fy.push_back(r.m.mean_abs_error);
          }
          if (r.v_cmd == vmax) {
            const std::string title =
                ctrls[i] + ": " +
                (done ? "mean |e| " + fmt3(r.m.mean_abs_error) + " m, max " + fmt3(r.m.max_abs_error) + " m"
                      : "did not complete (" + short_stop_reason(r.m.stop_reason) + ")");
            Figure panel(title, "x [m]", "y [m]", true, 600, 460);
            draw_world(panel, label);
            panel.line(r.x, r.y, palette(i), 1.4, "driven");
            panels_of_paths.push_back(std::move(panel));
            Figure ep(title, "s [m]", "e [m]", false, 600, 300);
            ep.include(r.s.empty() ? 0.0 : r.s.front(), emin);
            ep.include(r.s.empty() ? 0.0 : r.s.front(), emax);
            const auto se = broken_at_jumps(r.s, r.e);
            ep.line(se.first, se.second, palette(i), 1.0, "");
            panels_of_error.push_back(std::move(ep));
          }
        }
        sweep.line(sx, sy, palette(i), 1.5, ctrls[i]);
        sweep.points(sx, sy, palette(i), 3.0, "");
        if (!fx.empty()) {
          sweep.points(fx, fy, palette(i), 3.0, "", true);
          any_incomplete = true;
        }
      }
      if (any_incomplete) sweep.points({}, {}, "#555555", 3.0, "run did not complete (lost, stalled or timed out)", true);
      const std::string base = sanitize(out_ + "/" + label + "_");
      const std::string paths_svg =
          panels(panels_of_paths, panels_of_paths.size() <= 4 ? 2 : 3,
                 label + ": driven paths at " + fmt(vmax) + " m/s commanded", caption);
      if (save_svg(paths_svg, base + "paths.svg")) files.push_back(base + "paths.svg");
      const std::string error_svg =
          panels(panels_of_error, panels_of_error.size() <= 4 ? 2 : 3,
                 label + ": cross-track error along the path at " + fmt(vmax) + " m/s commanded (gaps: progress jumps)",
                 caption);
      if (save_svg(error_svg, base + "error.svg")) files.push_back(base + "error.svg");
      if (sweep.save(base + "sweep.svg")) files.push_back(base + "sweep.svg");
    }
    return files;
  }

 private:
  template <class S>
  static Metrics<double> convert(const Metrics<S>& a) {
    Metrics<double> m;  ///< metrics of the run
    m.mean_abs_error = double(a.mean_abs_error);
    m.rms_error = double(a.rms_error);
    m.max_abs_error = double(a.max_abs_error);
    m.mean_error = double(a.mean_error);
    m.std_error = double(a.std_error);
    m.mean_speed = double(a.mean_speed);
    m.max_speed = double(a.max_speed);
    m.time = double(a.time);
    m.distance = double(a.distance);
    m.progress = double(a.progress);
    m.laps = double(a.laps);
    m.completed = a.completed;
    m.min_clearance = double(a.min_clearance);
    m.collisions = a.collisions;
    m.nan_count = a.nan_count;
    m.lost_steps = a.lost_steps;
    m.final_status = a.final_status;
    m.stop_reason = a.stop_reason;
    return m;
  }
  static std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", v);
    return b;
  }
  static std::string fmt3(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3f", v);
    return b;
  }
  // The caption of an experiment's figures: what each variant is.
  std::string caption_of(const std::string& label, const std::vector<std::string>& ctrls) const {
    std::string c;
    const auto it = notes_.find(label);
    if (it == notes_.end()) return c;
    for (const auto& n : ctrls) {
      const auto k = it->second.find(n);
      if (k == it->second.end()) continue;
      c += (c.empty() ? "" : "; ") + n + ": " + k->second;
    }
    return c;
  }
  // The reference path (dashed) and the obstacles, each labelled.
  void draw_world(Figure& f, const std::string& label) const {
    const auto& ref = reference_.at(label);
    f.line(ref.first, ref.second, "#000000", 2.0, "reference", "6,4");
    const auto it = obstacles_.find(label);
    if (it == obstacles_.end()) return;
    for (std::size_t k = 0; k < it->second.size(); ++k) {
      draw_obstacle(f, it->second[k], "#b22222", k == 0 ? "obstacle" : "", "obstacle");
    }
  }
  // (s, e) with a gap (a NaN point) wherever the progress s jumps (more
  // than 1 m, or 20 times the median sample spacing): the plot shows a
  // break, not a diagonal across the picture.
  static std::pair<std::vector<double>, std::vector<double>> broken_at_jumps(const std::vector<double>& s,
                                                                             const std::vector<double>& e) {
    std::vector<double> ds;
    for (std::size_t i = 1; i < s.size(); ++i) ds.push_back(std::abs(s[i] - s[i - 1]));
    double med = 0;
    if (!ds.empty()) {
      std::vector<double> t = ds;
      std::nth_element(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(t.size() / 2), t.end());
      med = t[t.size() / 2];
    }
    const double jump = std::max(1.0, 20 * med);
    std::pair<std::vector<double>, std::vector<double>> out;
    const std::size_t n = std::min(s.size(), e.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0 && std::abs(s[i] - s[i - 1]) > jump) {
        out.first.push_back(std::nan(""));
        out.second.push_back(std::nan(""));
      }
      out.first.push_back(s[i]);
      out.second.push_back(e[i]);
    }
    return out;
  }
  static std::string sanitize(std::string s) {
    for (char& c : s) {
      if (c == ' ' || c == '<' || c == '>' || c == ',' || c == '(' || c == ')') c = '_';
    }
    return s;
  }

  std::string out_;
  bool traces_;
  unsigned threads_{1};
  std::vector<std::string> order_;
  std::vector<ResultRow> rows_;
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> reference_;
  std::map<std::string, std::vector<Obstacle<double>>> obstacles_;
  std::map<std::string, std::map<std::string, std::string>> notes_;
};

}  // namespace sim
}  // namespace pathctl
