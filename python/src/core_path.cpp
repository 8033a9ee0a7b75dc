// SPDX-License-Identifier: MIT
// pathctl Python bindings - core types, statuses, the controller contract's
// observation and diagnostics, speed policies, footprints and obstacles,
// paths (Polyline from numpy arrays, vectorised queries), shapes and
// smooth_path.
#include "bind.hpp"

namespace pathctl_py {

std::vector<Vec2<S>> points_from(const py::handle& h, const char* what) {
  py::array_t<S, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<S, py::array::c_style | py::array::forcecast>::ensure(h);
  } catch (const py::error_already_set&) {
    a = {};
  }
  if (!a) throw py::type_error(std::string(what) + ": expected an (N, 2) array of floats [m]");
  if (a.ndim() != 2 || a.shape(1) != 2) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape(i));
    throw py::value_error(std::string(what) + ": expected an array of shape (N, 2), got shape " + shape +
                          (a.ndim() == 1 ? ",)" : ")"));
  }
  std::vector<Vec2<S>> p(static_cast<std::size_t>(a.shape(0)));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) p[static_cast<std::size_t>(i)] = {r(i, 0), r(i, 1)};
  return p;
}

py::array_t<S> points_to(const std::vector<Vec2<S>>& p) {
  py::array_t<S> a({static_cast<py::ssize_t>(p.size()), py::ssize_t(2)});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < p.size(); ++i) {
    w(static_cast<py::ssize_t>(i), 0) = p[i].x;
    w(static_cast<py::ssize_t>(i), 1) = p[i].y;
  }
  return a;
}

py::array_t<S, py::array::c_style | py::array::forcecast> vector_from(const py::handle& h, const char* what) {
  auto a = py::array_t<S, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a) throw py::type_error(std::string(what) + ": expected a 1-D array of floats");
  if (a.ndim() != 1) throw py::value_error(std::string(what) + ": expected a 1-D array, got " + std::to_string(a.ndim()) + " dimensions");
  return a;
}

namespace {

/// Result<Polyline> -> Polyline or ValueError.
Polyline<S> path_or_raise(Result<Polyline<S>> r, const char* what) { return value_or_raise(std::move(r), what); }

/// Path points as a dict of arrays s, x, y, theta, kappa, dkappa.
py::dict point_arrays(const std::vector<PathPoint<S>>& pts) {
  py::dict d;
  d["s"] = column(pts, [](const PathPoint<S>& p) { return p.s; });
  d["x"] = column(pts, [](const PathPoint<S>& p) { return p.x; });
  d["y"] = column(pts, [](const PathPoint<S>& p) { return p.y; });
  d["theta"] = column(pts, [](const PathPoint<S>& p) { return p.theta; });
  d["kappa"] = column(pts, [](const PathPoint<S>& p) { return p.kappa; });
  d["dkappa"] = column(pts, [](const PathPoint<S>& p) { return p.dkappa; });
  return d;
}

void bind_enums(py::module_& m) {
  py::enum_<Status>(m, "Status", "Outcome of a control step, a construction or a query (pathctl/core/status.hpp).")
      .value("ok", Status::ok)
      .value("goal_reached", Status::goal_reached)
      .value("invalid_input", Status::invalid_input)
      .value("invalid_params", Status::invalid_params)
      .value("empty_path", Status::empty_path)
      .value("degenerate_path", Status::degenerate_path)
      .value("lost", Status::lost)
      .value("singular", Status::singular)
      .value("numerical_error", Status::numerical_error)
      .value("not_found", Status::not_found)
      .value("fallback", Status::fallback)
      .value("blocked", Status::blocked)
      .value("io_error", Status::io_error)
      .value("capacity_exceeded", Status::capacity_exceeded)
      .value("unreachable_goal", Status::unreachable_goal)
      .value("infeasible_path", Status::infeasible_path);
  m.def("is_operational", &is_operational, py::arg("status"),
        "True for ok, lost and fallback: the command is a normal command.");
  m.def("status_name", [](Status s) { return std::string(to_string(s)); }, py::arg("status"),
        "The short, stable name of a status.");
  py::enum_<Direction>(m, "Direction", "Driving direction along a path.")
      .value("forward", Direction::forward)
      .value("reverse", Direction::reverse);
  py::enum_<TightTurnMode>(m, "TightTurnMode", "What a car-like law does at a turn tighter than it can drive.")
      .value("cut", TightTurnMode::cut)
      .value("stop", TightTurnMode::stop);
  py::enum_<SpeedSource>(m, "SpeedSource", "Speed that sizes a look-ahead: measured or commanded.")
      .value("measured", SpeedSource::measured)
      .value("commanded", SpeedSource::commanded);
  py::enum_<OmegaSource>(m, "OmegaSource", "Yaw rate on the right-hand side of HBZ's eq. 4.15.")
      .value("implicit", OmegaSource::implicit)
      .value("previous_command", OmegaSource::previous_command)
      .value("measured", OmegaSource::measured);
  py::enum_<HeadingMode>(m, "HeadingMode", "What an omnidirectional robot's heading follows (OrthExp).")
      .value("fixed", HeadingMode::fixed)
      .value("along_path", HeadingMode::along_path)
      .value("look_at", HeadingMode::look_at);
  py::enum_<sim::Obstacle<S>::Kind>(m, "ObstacleKind", "Shape of a simulated obstacle.")
      .value("circle", sim::Obstacle<S>::Kind::circle)
      .value("box", sim::Obstacle<S>::Kind::box);
}

}  // namespace

void bind_core(py::module_& m) {
  bind_enums(m);
  bind_struct<Vec2<S>>(m, "Vec2", "A 2-D vector or point [m].", [](auto& b) { fields_Vec2(b); });
  py::implicitly_convertible<py::tuple, Vec2<S>>();
  py::reinterpret_borrow<py::class_<Vec2<S>>>(class_of<Vec2<S>>())
      .def(py::init([](S x, S y) { return Vec2<S>{x, y}; }), py::arg("x"), py::arg("y"))
      .def(py::init([](py::tuple t) {
        if (t.size() != 2) throw py::value_error("Vec2: expected a tuple (x, y)");
        return Vec2<S>{t[0].cast<S>(), t[1].cast<S>()};
      }))
      .def("norm", &Vec2<S>::norm, "Euclidean norm [m].");
  bind_struct<Pose2<S>>(m, "Pose2", "A planar pose in the world frame: x, y [m], heading theta [rad] CCW from +x.",
                        [](auto& b) { fields_Pose2(b); });
  py::reinterpret_borrow<py::class_<Pose2<S>>>(class_of<Pose2<S>>())
      .def(py::init([](S x, S y, S theta) { return Pose2<S>{x, y, theta}; }), py::arg("x"), py::arg("y"),
           py::arg("theta") = 0.0)
      .def("position", &Pose2<S>::position, "Position [m].")
      .def("is_finite", &Pose2<S>::is_finite);
  bind_struct<Twist2<S>>(m, "Twist2", "A planar body twist: vx, vy [m/s] (body frame), omega [rad/s].",
                         [](auto& b) { fields_Twist2(b); });
  py::reinterpret_borrow<py::class_<Twist2<S>>>(class_of<Twist2<S>>())
      .def(py::init([](S vx, S vy, S omega) { return Twist2<S>{vx, vy, omega}; }), py::arg("vx"), py::arg("vy") = 0.0,
           py::arg("omega") = 0.0);
  m.def("integrate_twist", [](const Pose2<S>& p, const Twist2<S>& t, S dt) { return integrate_twist(p, t, dt); },
        py::arg("pose"), py::arg("twist"), py::arg("dt"),
        "The pose reached with a constant body twist for dt [s] (exact SE(2) exponential).");
  m.def("wrap_angle", [](S a) { return wrap_angle(a); }, py::arg("angle"), "Angle wrapped to [-pi, pi) [rad].");

  bind_struct<ObstacleObservation<S>>(m, "ObstacleObservation", "The nearest obstacle: range [m], bearing [rad] in the body frame.",
                                      [](auto& b) { fields_ObstacleObservation(b); });
  bind_struct<TargetObservation<S>>(m, "TargetObservation", "A followed target: pose and speed [m/s].",
                                    [](auto& b) { fields_TargetObservation(b); });
  bind_struct<WheelObservation<S>>(m, "WheelObservation", "Measured wheel/tread speeds [m/s].",
                                   [](auto& b) { fields_WheelObservation(b); });

  // Obstacle points for the obstacle-aware laws (Dwa, PotentialField) when stepped from Python.
  py::class_<ObstacleSet<S>>(m, "ObstacleSet", "Obstacle points [m] in the world frame with a grid index.")
      .def(py::init([](py::handle pts) {
             auto p = points_from(pts, "ObstacleSet");
             ObstacleSet<S> o;
             o.reserve(std::max<std::size_t>(p.size(), 1));
             for (const auto& q : p) o.add(q);
             o.build();
             return o;
           }),
           py::arg("points"), "The set of an (N, 2) array of points [m], indexed.")
      .def("size", &ObstacleSet<S>::size, "Number of points.")
      .def("distance", &ObstacleSet<S>::distance, py::arg("point"), "Distance to the nearest point [m].");

  {
    Struct<Observation<S>> b(m, "Observation",
                             "What a controller sees at one step: pose, twist, steering, dt, and optionally the "
                             "nearest obstacle, obstacle points, a target and wheel speeds.");
    fields_Observation(b);
    b.cls().def_property(
        "obstacles",
        py::cpp_function([](const Observation<S>& o) { return o.obstacles; }, py::return_value_policy::reference),
        py::cpp_function([](Observation<S>& o, const ObstacleSet<S>* set) { o.obstacles = set; },
                         py::keep_alive<1, 2>()),
        "Obstacle points (an ObstacleSet, kept alive by the observation), or None.");
    b.done();
  }
  bind_struct<Diagnostics<S>>(m, "Diagnostics", "Errors and internal values of one step (Frenet errors, progress, Lyapunov value).",
                              [](auto& b) { fields_Diagnostics(b); });
  bind_struct<GoalApproach<S>>(m, "GoalApproach", "Slow down and stop at the end of the path.",
                               [](auto& b) { fields_GoalApproach(b); });
  bind_struct<TightTurn<S>>(m, "TightTurn", "A car-like law at a turn tighter than it can drive: cut it (bounded) or stop.",
                            [](auto& b) { fields_TightTurn(b); });
  bind_struct<Cruise<S>>(m, "Cruise", "Speed of the geometric laws: desired speed, lateral-acceleration cap, goal approach.",
                         [](auto& b) { fields_Cruise(b); });
  bind_struct<ObstacleFactor<S>>(m, "ObstacleFactor", "Speed factor near obstacles (eq. 5.2).",
                                 [](auto& b) { fields_ObstacleFactor(b); });
  bind_struct<detail::HbzGains<S>>(m, "HbzGains", "Gains of the HBZ family (eqs. 4.15-4.33).",
                                   [](auto& b) { fields_HbzGains(b); });
  bind_struct<typename Pid<S>::Params>(m, "PidParams", "A PID's gains and limits.", [](auto& b) { fields_PidParams(b); });
  bind_struct<typename IcrEkf<S>::Params>(m, "IcrEkfParams", "The ICR EKF of eq. 4.56.",
                                          [](auto& b) { fields_IcrEkfParams(b); });
  bind_struct<Footprint<S>>(m, "Footprint", "Rectangular robot footprint [m].", [](auto& b) { fields_Footprint(b); });
  bind_struct<sim::Obstacle<S>>(m, "Obstacle", "A simulated obstacle: circle or rotated box [m, rad].",
                                [](auto& b) { fields_Obstacle(b); });
  m.attr("version") = PATHCTL_VERSION_STRING;
}

void bind_path(py::module_& m) {
  bind_struct<PathPoint<S>>(m, "PathPoint", "A point on a path: s [m], x, y [m], theta [rad], kappa [1/m], dkappa [1/m^2].",
                            [](auto& b) { fields_PathPoint(b); });
  bind_struct<PolylineOptions<S>>(m, "PolylineOptions", "Options for building a Polyline.",
                                  [](auto& b) { fields_PolylineOptions(b); });
  bind_struct<ProjectionParams<S>>(m, "ProjectionParams", "Parameters of the windowed projection.",
                                   [](auto& b) { fields_ProjectionParams(b); });
  bind_struct<ProjectionHint<S>>(m, "ProjectionHint", "Caller-owned state of the windowed projection.",
                                 [](auto& b) { fields_ProjectionHint(b); });
  bind_struct<Projection<S>>(m, "Projection", "A point projected onto a path.", [](auto& b) { fields_Projection(b); });
  bind_struct<shapes::ShapeOptions<S>>(m, "ShapeOptions", "Spacing [m], origin and direction of a generated shape.",
                                       [](auto& b) { fields_ShapeOptions(b); });

  using P = Polyline<S>;
  py::class_<P>(m, "Polyline",
                "A path through waypoints: arc length, heading, curvature and its derivative at every vertex; "
                "windowed projection (never jumps across a crossing). Build it from an (N, 2) array.")
      .def(py::init([](py::handle pts, const PolylineOptions<S>& opt) {
             return path_or_raise(P::create(points_from(pts, "Polyline"), opt), "Polyline");
           }),
           py::arg("points"), py::arg("options") = PolylineOptions<S>{},
           "The path through an (N, 2) array of waypoints [m]; ValueError when fewer than two distinct finite points.")
      .def_static(
          "from_samples",
          [](py::handle h, const PolylineOptions<S>& opt) {
            auto a = py::array_t<S, py::array::c_style | py::array::forcecast>::ensure(h);
            if (!a || a.ndim() != 2 || a.shape(1) != 5)
              throw py::value_error("Polyline.from_samples: expected an (N, 5) array of x, y, theta, kappa, dkappa");
            auto r = a.unchecked<2>();
            std::vector<PathSample<S>> s(static_cast<std::size_t>(a.shape(0)));
            for (py::ssize_t i = 0; i < a.shape(0); ++i)
              s[static_cast<std::size_t>(i)] = {r(i, 0), r(i, 1), r(i, 2), r(i, 3), r(i, 4)};
            return path_or_raise(P::create_from_samples(s, opt), "Polyline.from_samples");
          },
          py::arg("samples"), py::arg("options") = PolylineOptions<S>{},
          "A path from exact samples: (N, 5) array of x [m], y [m], theta [rad], kappa [1/m], dkappa [1/m^2].")
      .def("__len__", [](const P& p) { return p.size(); }, "Number of vertices.")
      .def_property_readonly("size", [](const P& p) { return p.size(); }, "Number of vertices.")
      .def_property_readonly("segments", [](const P& p) { return p.segments(); }, "Number of segments.")
      .def_property_readonly("length", [](const P& p) { return p.length(); }, "Total arc length [m].")
      .def_property_readonly("direction", [](const P& p) { return p.direction(); }, "Driving direction stored in the path.")
      .def_property_readonly("id", [](const P& p) { return p.id(); }, "Identity of the path (states made on another path are reset).")
      .def_property_readonly("max_abs_curvature", [](const P& p) { return p.max_abs_curvature(); }, "Largest |kappa| [1/m].")
      .def("points", [](const P& p) { return points_to(p.points()); }, "The vertices as an (N, 2) array [m].")
      .def(
          "vertices",
          [](const P& p) {
            std::vector<PathPoint<S>> v;
            v.reserve(p.size());
            for (Index i = 0; i < p.size(); ++i) v.push_back(p.vertex(i));
            return point_arrays(v);
          },
          "Every vertex as a dict of arrays: s [m], x, y [m], theta [rad], kappa [1/m], dkappa [1/m^2].")
      .def("vertex", [](const P& p, Index i) {
             if (i >= p.size()) throw py::index_error("Polyline.vertex: index out of range");
             return p.vertex(i);
           }, py::arg("i"), "Vertex i.")
      .def(
          "at",
          [](const P& p, py::object s) -> py::object {
            if (p.empty()) throw py::value_error("Polyline.at: empty path");
            if (py::isinstance<py::float_>(s) || py::isinstance<py::int_>(s)) return py::cast(p.at(s.cast<S>()));
            auto a = vector_from(s, "Polyline.at");
            std::vector<PathPoint<S>> out;
            out.reserve(static_cast<std::size_t>(a.shape(0)));
            Index hint = P::npos;
            auto r = a.unchecked<1>();
            for (py::ssize_t i = 0; i < a.shape(0); ++i) {
              out.push_back(p.at(r(i), hint));
              hint = out.back().segment;
            }
            return point_arrays(out);
          },
          py::arg("s"),
          "The point at arc length s [m] (clamped); for an array of s, a dict of arrays (s, x, y, theta, kappa, dkappa).")
      .def(
          "project",
          [](const P& p, const Vec2<S>& q, ProjectionHint<S>& hint, const ProjectionParams<S>& prm) {
            if (p.empty()) throw py::value_error("Polyline.project: empty path");
            if (!all_finite(q.x, q.y)) throw py::value_error("Polyline.project: the point is not finite");
            return p.project(q, hint, prm);
          },
          py::arg("point"), py::arg("hint"), py::arg("params") = ProjectionParams<S>{},
          "Windowed projection of one point [m]; the caller-owned hint is updated.")
      .def("hint_at", [](const P& p, S s) { return p.hint_at(s); }, py::arg("s"),
           "A ProjectionHint of this path at arc length s [m]: the next project() searches the window around s "
           "(a hint built field by field lacks the path's identity and is discarded: Projection.hint_discarded).")
      .def(
          "project_many",
          [](const P& p, py::handle pts, const ProjectionParams<S>& prm) {
            if (p.empty()) throw py::value_error("Polyline.project_many: empty path");
            const auto q = points_from(pts, "Polyline.project_many");
            std::vector<Projection<S>> out(q.size());
            {
              py::gil_scoped_release release;
              ProjectionHint<S> hint;
              Projection<S> none;
              none.s = none.lateral = none.theta = none.kappa = none.distance = std::numeric_limits<S>::quiet_NaN();
              for (std::size_t i = 0; i < q.size(); ++i) out[i] = all_finite(q[i].x, q[i].y) ? p.project(q[i], hint, prm) : none;
            }
            py::array_t<bool> re(static_cast<py::ssize_t>(out.size()));
            auto wr = re.mutable_unchecked<1>();
            for (std::size_t i = 0; i < out.size(); ++i) wr(static_cast<py::ssize_t>(i)) = out[i].reacquired;
            py::dict d;
            d["s"] = column(out, [](const Projection<S>& r) { return r.s; });
            d["lateral"] = column(out, [](const Projection<S>& r) { return r.lateral; });
            d["theta"] = column(out, [](const Projection<S>& r) { return r.theta; });
            d["kappa"] = column(out, [](const Projection<S>& r) { return r.kappa; });
            d["distance"] = column(out, [](const Projection<S>& r) { return r.distance; });
            d["reacquired"] = re;
            return d;
          },
          py::arg("points"), py::arg("params") = ProjectionParams<S>{},
          "Project a trajectory, an (N, 2) array of points [m], in order with one windowed hint (as a robot "
          "driving it): a dict of arrays s [m], lateral [m] (positive left), theta [rad], kappa [1/m], "
          "distance [m], reacquired. Non-finite points give NaN.")
      .def(
          "project_global",
          [](const P& p, const Vec2<S>& q) {
            if (p.empty()) throw py::value_error("Polyline.project_global: empty path");
            return p.project_global(q);
          },
          py::arg("point"), "The globally closest point (no hint).")
      .def("__repr__", [](const P& p) {
        char b[96];
        std::snprintf(b, sizeof b, "Polyline(%zu vertices, %.6g m)", static_cast<std::size_t>(p.size()), p.length());
        return std::string(b);
      });

  py::module_ sh = m.def_submodule("shapes", "Analytic paths (pathctl::shapes): exact heading and curvature.");
  using O = shapes::ShapeOptions<S>;
  sh.def("line", [](S l, const O& o) { return path_or_raise(shapes::line(l, o), "shapes.line"); }, py::arg("length"),
         py::arg("options") = O{}, "A straight line of `length` [m] along +x.");
  sh.def("arc", [](S r, S a, const O& o) { return path_or_raise(shapes::arc(r, a, o), "shapes.arc"); },
         py::arg("radius"), py::arg("angle"), py::arg("options") = O{},
         "A circular arc of radius [m] through the signed angle [rad] (positive turns left).");
  sh.def("u_curve", [](S st, S r, const O& o) { return path_or_raise(shapes::u_curve(st, r, o), "shapes.u_curve"); },
         py::arg("straight"), py::arg("radius"), py::arg("options") = O{},
         "A straight [m], a left half-circle of radius [m], and the straight back.");
  sh.def("oval", [](S st, S r, int laps, const O& o) { return path_or_raise(shapes::oval(st, r, laps, o), "shapes.oval"); },
         py::arg("straight"), py::arg("radius"), py::arg("laps") = 1, py::arg("options") = O{},
         "A stadium oval driven counter-clockwise `laps` times: straights [m], half-circles of radius [m].");
  sh.def(
      "rounded_rectangle",
      [](S w, S h, S r, int laps, const O& o) {
        return path_or_raise(shapes::rounded_rectangle(w, h, r, laps, o), "shapes.rounded_rectangle");
      },
      py::arg("width"), py::arg("height"), py::arg("corner_radius"), py::arg("laps") = 1, py::arg("options") = O{},
      "A rectangle [m] with rounded corners [m], driven counter-clockwise.");
  sh.def("lemniscate", [](S lap, int laps, const O& o) { return path_or_raise(shapes::lemniscate(lap, laps, o), "shapes.lemniscate"); },
         py::arg("lap_length"), py::arg("laps") = 1, py::arg("options") = O{},
         "The lemniscate of Bernoulli with one lap of `lap_length` [m], driven `laps` times.");
  sh.def("sine", [](S a, S wl, S xl, const O& o) { return path_or_raise(shapes::sine(a, wl, xl, o), "shapes.sine"); },
         py::arg("amplitude"), py::arg("wavelength"), py::arg("x_length"), py::arg("options") = O{},
         "y = amplitude sin(2 pi x / wavelength) for x in [0, x_length] [m].");
  sh.def("lemniscate_lap_length", [](S a) { return shapes::lemniscate_lap_length(a); }, py::arg("a"),
         "Length of one lap of the lemniscate with half-width a [m].");

  m.def(
      "smooth_path",
      [](py::handle pts, S spacing, const PolylineOptions<S>& opt) {
        return path_or_raise(smooth_path(points_from(pts, "smooth_path"), spacing, opt), "smooth_path");
      },
      py::arg("waypoints"), py::arg("spacing") = 0.05, py::arg("options") = PolylineOptions<S>{},
      "A smooth path through an (N, 2) array of waypoints [m]: natural cubic spline sampled every `spacing` [m].");
  m.def(
      "split_at_cusps",
      [](py::handle pts, Direction first, S cusp_angle, const PolylineOptions<S>& opt) {
        return value_or_raise(split_at_cusps(points_from(pts, "split_at_cusps"), first, cusp_angle, opt), "split_at_cusps");
      },
      py::arg("waypoints"), py::arg("first") = Direction::forward, py::arg("cusp_angle") = deg_to_rad(100.0),
      py::arg("options") = PolylineOptions<S>{},
      "Split waypoints (N, 2) [m] at cusps (turns above cusp_angle [rad]) into sub-paths of alternating direction.");
}

}  // namespace pathctl_py
