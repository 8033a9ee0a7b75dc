// SPDX-License-Identifier: MIT
// pathctl Python bindings - ICR identification (fit_icr, the CSV log
// reader, simulated calibration logs) and, when NLopt was found, the tuner
// (pathctl::tune): laws, cases, objective, options, tune() and evaluate().
#include <fstream>

#include "bind.hpp"

#ifdef PATHCTL_HAVE_TUNE
#include "pathctl/tune/laws.hpp"
#include "pathctl/tune/tune.hpp"
#endif

namespace pathctl_py {

namespace {

using Log = std::vector<IcrLogSample<S>>;

py::dict log_arrays(const Log& log) {
  using L = IcrLogSample<S>;
  py::dict d;
  d["t"] = column(log, [](const L& s) { return s.t; });
  d["v_left"] = column(log, [](const L& s) { return s.v_left; });
  d["v_right"] = column(log, [](const L& s) { return s.v_right; });
  d["x"] = column(log, [](const L& s) { return s.pose.x; });
  d["y"] = column(log, [](const L& s) { return s.pose.y; });
  d["theta"] = column(log, [](const L& s) { return s.pose.theta; });
  return d;
}

/// A log from a dict (or any mapping) of equal-length arrays t, v_left, v_right, x, y, theta.
Log log_from(const py::handle& h) {
  if (!py::isinstance<py::dict>(h) && !py::hasattr(h, "__getitem__"))
    throw py::type_error("ICR log: expected a dict of arrays t, v_left, v_right, x, y, theta");
  const char* names[6] = {"t", "v_left", "v_right", "x", "y", "theta"};
  std::vector<py::array_t<S, py::array::c_style | py::array::forcecast>> cols;
  for (const char* n : names) {
    py::object col;
    try {
      col = h[py::str(n)];
    } catch (const py::error_already_set&) {
      throw py::value_error(std::string("ICR log: missing column '") + n + "' (t, v_left, v_right, x, y, theta)");
    }
    cols.push_back(vector_from(col, n));
  }
  const auto len = cols[0].shape(0);
  for (int i = 1; i < 6; ++i)
    if (cols[static_cast<std::size_t>(i)].shape(0) != len)
      throw py::value_error(std::string("ICR log: column '") + names[i] + "' has " +
                            std::to_string(cols[static_cast<std::size_t>(i)].shape(0)) + " samples, 't' has " +
                            std::to_string(len));
  Log log(static_cast<std::size_t>(len));
  for (py::ssize_t i = 0; i < len; ++i) {
    auto& s = log[static_cast<std::size_t>(i)];
    s.t = cols[0].at(i);
    s.v_left = cols[1].at(i);
    s.v_right = cols[2].at(i);
    s.pose = {cols[3].at(i), cols[4].at(i), cols[5].at(i)};
  }
  return log;
}

#ifdef PATHCTL_HAVE_TUNE
template <class Model>
void bind_tune_model(py::module_& m) {
  using L = tune::Law<Model>;
  using C = tune::Case<Model>;
  const std::string mn = model_name<Model>();
  py::class_<L>(m, ("Law_" + mn).c_str(), "A law as the tuner sees it: its tunable gains and how to build it.")
      .def_readonly("name", &L::name, "display name")
      .def_readonly("gains", &L::gains, "the tunable gains, in the order of gain vectors")
      .def(
          "make",
          [](const L& l, const sim::Scenario<Model>& sc, double speed, const std::vector<double>& x) {
            if (x.size() != l.gains.size())
              throw py::value_error("Law.make: " + std::to_string(l.gains.size()) + " gains expected, " +
                                    std::to_string(x.size()) + " given");
            return l.make(sc, speed, x);
          },
          py::arg("scenario"), py::arg("speed"), py::arg("gains"),
          "The controller for a scenario, a commanded speed [m/s] and gain values.");
  py::class_<C>(m, ("Case_" + mn).c_str(), "A tuning or evaluation case: a scenario at a commanded speed [m/s].")
      .def(py::init([](const sim::Scenario<Model>& s, double v) { return C{s, v}; }), py::arg("scenario"),
           py::arg("speed"))
      .def_readwrite("scenario", &C::scenario)
      .def_readwrite("speed", &C::speed);
  m.def(
      "tune",
      [](const L& law, const std::vector<C>& cases, const tune::Objective& obj, const tune::TuneOptions& opt) {
        tune::TuneResult r;
        {
          py::gil_scoped_release release;
          r = tune::tune(law, cases, obj, opt);
        }
        if (!r.ok()) throw py::value_error("tune: " + r.message);
        return r;
      },
      py::arg("law"), py::arg("cases"), py::arg("objective") = tune::Objective{}, py::arg("options") = tune::TuneOptions{},
      "Search the law's gains on the cases (NLopt: defaults, CRS2-LM, BOBYQA), cases in parallel, without the GIL.");
  m.def(
      "evaluate",
      [](const L& law, const std::vector<double>& x, const std::vector<C>& cases, const tune::Objective& obj,
         unsigned threads) {
        if (x.size() != law.gains.size()) throw py::value_error("evaluate: wrong number of gains");
        py::gil_scoped_release release;
        return tune::evaluate(law, x, cases, obj, threads);
      },
      py::arg("law"), py::arg("gains"), py::arg("cases"), py::arg("objective") = tune::Objective{},
      py::arg("threads") = 0u, "The figures of one gain set over the cases.");
}
#endif

}  // namespace

void bind_estimate(py::module_& m) {
  bind_struct<IcrFitOptions<S>>(m, "IcrFitOptions", "Settings of the ICR fit (windows, bounds, robust rounds).",
                                [](auto& b) { fields_IcrFitOptions(b); });
  bind_struct<IcrFitResult<S>>(m, "IcrFitResult", "The fitted ICR parameters, their uncertainty and residuals.",
                               [](auto& b) { fields_IcrFitResult(b); });
  m.def(
      "fit_icr",
      [](py::handle log, const IcrFitOptions<S>& opt) {
        const Log l = log_from(log);
        Result<IcrFitResult<S>> r = make_error(Status::invalid_input, "");
        {
          py::gil_scoped_release release;
          r = fit_icr(l, opt);
        }
        return value_or_raise(std::move(r), "fit_icr");
      },
      py::arg("log"), py::arg("options") = IcrFitOptions<S>{},
      "Fit the ICR parameters (eqs. 4.1-4.8) to a log: a dict of equal-length arrays t [s], v_left, v_right "
      "[m/s], x, y [m], theta [rad]. ValueError when the log is unusable (with the reason).");
  m.def(
      "read_icr_log_csv",
      [](const std::string& path) {
        std::ifstream f(path);
        if (!f) throw py::value_error("read_icr_log_csv: cannot open " + path);
        return log_arrays(value_or_raise(read_icr_log_csv<S>(f), "read_icr_log_csv(" + path + ")"));
      },
      py::arg("path"), "Read an ICR log CSV (docs/calibration.md format) into a dict of arrays.");
  m.def(
      "simulated_calibration_log",
      [](const SkidSteer<S>& truth, bool straight_only, S minutes, std::uint64_t seed) {
        Log l;
        {
          py::gil_scoped_release release;
          l = sim::simulated_calibration_log(truth, straight_only, minutes, seed);
        }
        return log_arrays(l);
      },
      py::arg("truth"), py::arg("straight_only") = false, py::arg("minutes") = 3.0, py::arg("seed") = 1u,
      "The calibration manoeuvre driven on a simulated robot with noise and a localisation jump, as a log.");
}

void bind_tune(py::module_& parent) {
#ifdef PATHCTL_HAVE_TUNE
  py::module_ m = parent.def_submodule("tune", "The tuner (pathctl::tune, NLopt): one procedure for every law.");
  bind_struct<tune::Gain>(m, "Gain", "One tunable gain: bounds, scale, published default.",
                          [](auto& b) { fields_TuneGain(b); });
  bind_struct<tune::Objective>(m, "Objective", "How runs are scored; the same for every law.",
                               [](auto& b) { fields_TuneObjective(b); });
  bind_struct<tune::TuneOptions>(m, "Options", "Settings of the search (budget, seed, threads).",
                             [](auto& b) { fields_TuneOptions(b); });
  bind_struct<tune::RunFigures>(m, "RunFigures", "Figures of one run.", [](auto& b) { fields_TuneRunFigures(b); });
  bind_struct<tune::Evaluation>(m, "Evaluation", "Figures of one gain set over a set of cases.",
                                [](auto& b) { fields_TuneEvaluation(b); });
  py::reinterpret_borrow<py::class_<tune::Evaluation>>(class_of<tune::Evaluation>())
      .def("feasible", &tune::Evaluation::feasible, "Every run completed within the smoothness limits.");
  bind_struct<tune::TuneResult>(m, "Result", "What the tuner found.", [](auto& b) { fields_TuneResult(b); });
  bind_tune_model<SkidSteer<S>>(m);
  bind_tune_model<Bicycle<S>>(m);
  bind_tune_model<Unicycle<S>>(m);
  py::module_ l = m.def_submodule("laws", "The laws with their declared tunable gains (pathctl/tune/laws.hpp).");
  l.def("hbz", &tune::laws::hbz, py::arg("crab_compensation") = true, "HBZ (Summit XL / RMP 440).");
  l.def("pbr", &tune::laws::pbr, py::arg("curvature_feedforward") = false, "PBR.");
  auto generic = [&](const char* model, auto tag) {
    using Model = decltype(tag);
    const std::string k = model;
    l.def(("slpinl_" + k).c_str(), &tune::laws::slpinl<Model>, "SLPINL.");
    l.def(("pure_pursuit_" + k).c_str(), &tune::laws::pure_pursuit<Model>, "Pure pursuit.");
    l.def(("orth_exp_" + k).c_str(), &tune::laws::orth_exp<Model>, "OrthExp.");
  };
  generic("skid_steer", SkidSteer<S>{});
  generic("unicycle", Unicycle<S>{});
  l.def("pure_pursuit_bicycle", &tune::laws::pure_pursuit<Bicycle<S>>, "Pure pursuit.");
  l.def("orth_exp_bicycle", &tune::laws::orth_exp<Bicycle<S>>, "OrthExp.");
  l.def("stanley_bicycle", &tune::laws::stanley<Bicycle<S>>, "Stanley.");
  l.def("input_scaling_bicycle", &tune::laws::input_scaling<Bicycle<S>>, "InputScaling.");
  l.def("input_scaling_unicycle", &tune::laws::input_scaling<Unicycle<S>>, "InputScaling.");
  l.def("ackermann_pid_bicycle", &tune::laws::ackermann_pid<Bicycle<S>>, "AckermannPid.");
  parent.attr("have_tune") = true;
#else
  parent.attr("have_tune") = false;
#endif
}

}  // namespace pathctl_py
