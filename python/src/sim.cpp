// SPDX-License-Identifier: MIT
// pathctl Python bindings - the simulator: plants, the closed-loop runner
// (traces as dicts of numpy arrays), scenarios, parallel batches of runs
// and the comparison runner. Runs execute in C++ with the GIL released.

#include "bind.hpp"
#include "pathctl/sim/parallel.hpp"

namespace pathctl_py {

namespace {

/// A run as Python sees it: metrics, command channel names, the trace as arrays.
struct PyRun {
  sim::RunResult<S> r;
};

py::dict trace_arrays(const sim::RunResult<S>& r) {
  using Row = sim::TraceRow<S>;
  const auto& t = r.trace;
  py::dict d;
  d["t"] = column(t, [](const Row& x) { return x.t; });
  d["x"] = column(t, [](const Row& x) { return x.true_pose.x; });
  d["y"] = column(t, [](const Row& x) { return x.true_pose.y; });
  d["theta"] = column(t, [](const Row& x) { return x.true_pose.theta; });
  d["x_meas"] = column(t, [](const Row& x) { return x.measured_pose.x; });
  d["y_meas"] = column(t, [](const Row& x) { return x.measured_pose.y; });
  d["theta_meas"] = column(t, [](const Row& x) { return x.measured_pose.theta; });
  for (std::size_t c = 0; c < r.channel_names.size() && c < 3; ++c)
    d[r.channel_names[c].c_str()] = column(t, [c](const Row& x) { return x.command[c]; });
  d["v_cmd"] = column(t, [](const Row& x) { return x.v_cmd; });
  d["omega_cmd"] = column(t, [](const Row& x) { return x.omega_cmd; });
  d["speed"] = column(t, [](const Row& x) { return x.speed; });
  d["s"] = column(t, [](const Row& x) { return x.s; });
  d["progress"] = column(t, [](const Row& x) { return x.progress; });
  d["error"] = column(t, [](const Row& x) { return x.error; });
  d["theta_e"] = column(t, [](const Row& x) { return x.theta_e; });
  d["lyapunov"] = column(t, [](const Row& x) { return x.lyapunov; });
  d["clearance"] = column(t, [](const Row& x) { return x.clearance; });
  const auto n = static_cast<py::ssize_t>(t.size());
  py::array_t<int> sub(n), st(n);
  auto ws = sub.mutable_unchecked<1>(), wt = st.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    ws(i) = t[static_cast<std::size_t>(i)].subpath;
    wt(i) = static_cast<int>(t[static_cast<std::size_t>(i)].status);
  }
  d["subpath"] = sub;
  d["status"] = st;
  return d;
}

/// A route argument: one Polyline or a list of them (sub-paths in order).
std::vector<Polyline<S>> route_from(const py::handle& h) {
  if (py::isinstance<Polyline<S>>(h)) return {h.cast<Polyline<S>>()};
  try {
    return h.cast<std::vector<Polyline<S>>>();
  } catch (const py::cast_error&) {
    throw py::type_error("route: expected a Polyline or a list of Polyline");
  }
}

/// Comparison::run without the GIL (make() takes it when it is a Python function).
template <class Model>
void comparison_run(sim::Comparison& c, const sim::Experiment<Model>& e) {
  py::gil_scoped_release release;
  c.run(e);
}

template <class Model>
void bind_sim_model(py::module_& m, py::module_& sc) {
  using PP = sim::PlantParams<Model>;
  using Plant = sim::Plant<Model>;
  using Sc = sim::Scenario<Model>;
  using A = sim::AnyController<Model>;
  const std::string mn = model_name<Model>();

  {
    using TC = sim::TruthChange<Model>;
    py::class_<TC>(m, ("TruthChange_" + mn).c_str(), "A change of the true model (terrain) at a time [s].")
        .def(py::init([](S t, const Model& truth) { return TC{t, truth}; }), py::arg("time"), py::arg("truth"))
        .def_readwrite("time", &TC::time, "time of the change [s]")
        .def_readwrite("truth", &TC::truth, "the true model from then on");
  }
  bind_struct<PP>(m, ("PlantParams_" + mn).c_str(),
                  "The true robot of a simulation: model, lag, delay, substeps, noise, slip, localisation jumps.",
                  [](auto& b) { fields_PlantParams(b); });
  py::class_<Plant>(m, ("Plant_" + mn).c_str(),
                    "The simulated robot: true model with saturation, first-order lag, delay and seeded noise.")
      .def(py::init([](const PP& p, const typename Model::State& initial, S dt) {
             return value_or_raise(Plant::create(p, initial, dt), "Plant");
           }),
           py::arg("params"), py::arg("initial"), py::arg("dt"),
           "A plant at state `initial`, stepped every `dt` [s]; ValueError names an invalid field.")
      .def("step", &Plant::step, py::arg("command"), "Advance one control period with a native command.")
      .def("observe", &Plant::observe, "The observation a controller gets (measured pose, twist, steering, dt).")
      .def_property_readonly("true_state", &Plant::true_state, "The true state.")
      .def_property_readonly("true_twist", &Plant::true_twist, "The true body twist.")
      .def_property_readonly("measured", &Plant::measured, "The last measurement.")
      .def_property_readonly("applied", &Plant::applied, "The command applied after lag and delay.")
      .def_property_readonly("time", &Plant::time, "Simulated time [s].")
      .def_property_readonly("dt", &Plant::dt, "Control period [s].")
      .def_property_readonly("params", &Plant::params, "The plant parameters.");

  m.def(
      "run",
      [](const A& c, Plant& plant, py::handle route, const sim::RunConfig<S>& cfg) {
        if (!c) throw py::value_error("run: empty controller");
        auto r = route_from(route);
        PyRun out;
        {
          py::gil_scoped_release release;
          out.r = sim::run(c, plant, r, cfg);
        }
        return out;
      },
      py::arg("controller"), py::arg("plant"), py::arg("route"), py::arg("config") = sim::RunConfig<S>{},
      "Drive `controller` on `plant` along `route` (a Polyline or a list of sub-paths) until the goal, a "
      "timeout, a stall or a failure; the plant advances. Runs in C++ without the GIL.");

  Struct<Sc> b(sc, ("Scenario_" + mn).c_str(),
               "A named experiment: route, obstacles, the true plant, the model the controller is told, start pose, "
               "footprint, rate and limits.");
  fields_Scenario(b);
  b.cls()
      .def("length", &Sc::length, "Total route length [m].")
      .def("make_plant", [](const Sc& s) { return value_or_raise(s.make_plant(), "Scenario.make_plant"); },
           "The plant at the start pose.")
      .def("run_config", &Sc::run_config, "The runner configuration of this scenario.")
      .def(
          "run",
          [](const Sc& s, const A& c, bool record_trace) {
            if (!c) throw py::value_error("Scenario.run: empty controller");
            PyRun out;
            {
              py::gil_scoped_release release;
              auto plant = s.make_plant();
              if (!plant) {
                out.r.metrics.stop_reason = "plant: " + plant.message();
                out.r.metrics.final_status = plant.status();
              } else {
                auto cfg = s.run_config();
                cfg.record_trace = record_trace;
                out.r = sim::run(c, plant.value(), s.route, cfg);
              }
            }
            return out;
          },
          py::arg("controller"), py::arg("record_trace") = true, "One run of `controller` on this scenario.");
  b.done();

  m.def(
      "run_many",
      [](const std::vector<A>& controllers, py::object scenarios, unsigned threads, bool record_trace) {
        std::vector<Sc> scs;
        if (py::isinstance<Sc>(scenarios)) {
          scs.assign(controllers.size(), scenarios.cast<Sc>());
        } else {
          scs = scenarios.cast<std::vector<Sc>>();
        }
        if (scs.size() != controllers.size())
          throw py::value_error("run_many: one scenario, or one per controller (" + std::to_string(controllers.size()) +
                                " controllers, " + std::to_string(scs.size()) + " scenarios)");
        for (const auto& c : controllers)
          if (!c) throw py::value_error("run_many: empty controller");
        std::vector<PyRun> out(controllers.size());
        {
          py::gil_scoped_release release;
          sim::parallel_for(controllers.size(), threads, [&](std::size_t i) {
            auto plant = scs[i].make_plant();
            if (!plant) {
              out[i].r.metrics.stop_reason = "plant: " + plant.message();
              out[i].r.metrics.final_status = plant.status();
              return;
            }
            auto cfg = scs[i].run_config();
            cfg.record_trace = record_trace;
            out[i].r = sim::run(controllers[i], plant.value(), scs[i].route, cfg);
          });
        }
        return out;
      },
      py::arg("controllers"), py::arg("scenarios"), py::arg("threads") = 0u, py::arg("record_trace") = false,
      "Run each controller on its scenario (or all on one), in parallel on `threads` threads (0: every core), "
      "without the GIL; the results in the order of the controllers. Deterministic: each run has its own plant.");

  {
    using E = sim::ControllerEntry<Model>;
    py::class_<E>(m, ("ControllerEntry_" + mn).c_str(),
                  "A law in a comparison: a name and make(scenario, speed) -> controller.")
        .def(py::init([](std::string name, std::function<A(const Sc&, double)> make, std::string note) {
               return E{std::move(name), std::move(make), std::move(note)};
             }),
             py::arg("name"), py::arg("make"), py::arg("note") = "",
             "`make(scenario, speed)` returns the controller for a scenario and a commanded speed [m/s] (called "
             "once per run, with the GIL).")
        .def_readwrite("name", &E::name)
        .def_readwrite("note", &E::note);
    using X = sim::Experiment<Model>;
    py::class_<X>(m, ("Experiment_" + mn).c_str(), "A scenario, the laws compared and the commanded speeds [m/s].")
        .def(py::init([](const Sc& s, std::vector<E> c, std::vector<double> v, std::string label) {
               return X{s, std::move(c), std::move(v), std::move(label)};
             }),
             py::arg("scenario"), py::arg("controllers"), py::arg("speeds"), py::arg("label") = "")
        .def_readwrite("scenario", &X::scenario)
        .def_readwrite("controllers", &X::controllers)
        .def_readwrite("speeds", &X::speeds)
        .def_readwrite("label", &X::label);
  }
}

}  // namespace

void bind_sim(py::module_& parent) {
  py::module_ m = parent.def_submodule("sim", "The simulator: plants, the runner, scenarios, comparisons.");
  py::module_ sc = m.def_submodule("scenarios", "The thesis's experiments as scenarios (pathctl/sim/scenarios.hpp).");
  // Scenario classes live in sim; the factories in sim.scenarios.
  bind_struct<sim::PoseJump<S>>(m, "PoseJump", "A localisation jump added to the measured pose.",
                                [](auto& b) { fields_PoseJump(b); });
  bind_struct<sim::Measurement<S>>(m, "Measurement", "What the plant measured.", [](auto& b) { fields_Measurement(b); });
  bind_struct<sim::Metrics<S>>(m, "Metrics", "Summary of a run (errors of the true pose, speeds, completion).",
                               [](auto& b) { fields_Metrics(b); });
  bind_struct<sim::RunConfig<S>>(m, "RunConfig",
                                 "Configuration of a run (time limits, obstacles, footprint, sensor). Callbacks "
                                 "(targets, moving obstacles) are not available from Python.",
                                 [](auto& b) { fields_RunConfig(b); });
  py::class_<PyRun>(m, "RunResult", "A run: metrics, trace (dict of numpy arrays), command channel names.")
      .def_property_readonly("metrics", [](const PyRun& r) { return r.r.metrics; }, "The run's Metrics.")
      .def_property_readonly("channel_names", [](const PyRun& r) { return r.r.channel_names; },
                             "Names of the native command channels (trace columns).")
      .def_property_readonly("trace", [](const PyRun& r) { return trace_arrays(r.r); },
                             "Every period as arrays: t [s], x, y, theta (true pose), x_meas, y_meas, theta_meas, "
                             "the command channels, v_cmd [m/s], omega_cmd [rad/s], speed [m/s], s [m], progress "
                             "[m], error [m] (positive left), theta_e [rad], lyapunov, clearance [m], subpath, "
                             "status (int, see Status).")
      .def("__len__", [](const PyRun& r) { return r.r.trace.size(); }, "Number of trace rows.")
      .def("write_csv", [](const PyRun& r, const std::string& path) {
             if (!r.r.write_csv(path)) throw py::value_error("RunResult.write_csv: cannot write " + path);
           }, py::arg("path"), "Write the trace as CSV with a header row.");

  bind_sim_model<SkidSteer<S>>(m, sc);
  bind_sim_model<Unicycle<S>>(m, sc);
  bind_sim_model<Bicycle<S>>(m, sc);
  bind_sim_model<BiSteer<S>>(m, sc);
  bind_sim_model<Omni<S>>(m, sc);

  namespace ss = sim::scenarios;
  sc.def("reference", &ss::reference<S>, py::arg("plant_terrain") = IcrParams<S>::grass(),
         py::arg("controller_terrain") = IcrParams<S>::grass(),
         "The reference: Summit XL, five laps of the 22.15 m lemniscate, 50 Hz, delay 1, lag 0.15 s.");
  sc.def("summit_field", &ss::summit_field<S>, py::arg("plant_terrain") = IcrParams<S>::grass(),
         py::arg("controller_terrain") = IcrParams<S>::grass(), "Summit XL, 159.83 m rounded rectangle.");
  sc.def("summit_lemniscate", &ss::summit_lemniscate<S>, py::arg("plant_terrain"), py::arg("controller_terrain"),
         py::arg("localization_jump") = false, "Summit XL on the 110.77 m five-lap lemniscate (Figures 4.11-4.14).");
  sc.def("rmp440", &ss::rmp440<S>, py::arg("lemniscate"), "RMP 440 on its lemniscate (True) or oval (False).");
  sc.def("rmp440_large", &ss::rmp440_large<S>, "RMP 440 on the thesis's 400 m path.");
  sc.def("chapter5_oval", &ss::chapter5_oval<S>, "The chapter-5 oval with obstacles.");
  sc.def("summit_xl_footprint", &sim::robots::summit_xl_footprint<S>, "Summit XL footprint [m].");
  sc.def("rmp440_footprint", &sim::robots::rmp440_footprint<S>, "RMP 440 footprint [m].");
  sc.def("gloin_footprint", &sim::robots::gloin_footprint<S>, py::arg("rear_axle_reference"), "Gloin footprint [m].");
  sc.def("arnie_footprint", &sim::robots::arnie_footprint<S>, "Arnie footprint [m].");
  auto generic = [&](auto tag) {
    using Model = decltype(tag);
    sc.def("u_curve", &ss::u_curve<Model>, py::arg("robot"), py::arg("footprint"), "The chapter-6 U-curve for any robot.");
    sc.def("lemniscate", &ss::lemniscate<Model>, py::arg("robot"), py::arg("footprint"), py::arg("laps") = 2,
           "The lemniscate for any robot.");
    sc.def("sine", &ss::sine<Model>, py::arg("robot"), py::arg("footprint"), "The sine path for any robot.");
    sc.def("adversarial", &ss::adversarial<Model>, py::arg("robot"), py::arg("footprint"),
           "The adversarial suite every controller must pass (docs/simulation.md).");
  };
  generic(SkidSteer<S>{});
  generic(Unicycle<S>{});
  generic(Bicycle<S>{});
  generic(BiSteer<S>{});
  generic(Omni<S>{});

  bind_struct<sim::ManoeuvreStep<S>>(m, "ManoeuvreStep", "One leg of a calibration manoeuvre: duration [s], v [m/s], kappa [1/m].",
                                     [](auto& b) { fields_ManoeuvreStep(b); });
  m.def("calibration_manoeuvre", &sim::calibration_manoeuvre<S>, py::arg("v_max"), py::arg("minutes") = 3.0,
        "The documented ICR calibration manoeuvre (docs/calibration.md).");
  m.def("straight_manoeuvre", &sim::straight_manoeuvre<S>, py::arg("v_max"), py::arg("minutes") = 2.0,
        "Straight driving only (an ill-conditioned calibration).");

  py::class_<sim::Comparison>(m, "Comparison", "Collects the runs of experiments and prints the thesis-style tables.")
      .def(py::init<std::string, bool>(), py::arg("out_dir") = ".", py::arg("write_traces") = false)
      .def("run", &comparison_run<SkidSteer<S>>, py::arg("experiment"))
      .def("run", &comparison_run<Unicycle<S>>, py::arg("experiment"))
      .def("run", &comparison_run<Bicycle<S>>, py::arg("experiment"))
      .def("run", &comparison_run<BiSteer<S>>, py::arg("experiment"))
      .def("run", &comparison_run<Omni<S>>, py::arg("experiment"),
           "Run every controller of the experiment at every speed (C++, the GIL released except in make()).")
      .def("rows", [](const sim::Comparison& c) {
             py::list out;
             for (const auto& r : c.rows()) {
               py::dict d;
               d["experiment"] = r.experiment;
               d["controller"] = r.controller;
               d["v_cmd"] = r.v_cmd;
               d["metrics"] = r.m;
               d["x"] = py::array_t<double>(static_cast<py::ssize_t>(r.x.size()), r.x.data());
               d["y"] = py::array_t<double>(static_cast<py::ssize_t>(r.y.size()), r.y.data());
               d["s"] = py::array_t<double>(static_cast<py::ssize_t>(r.s.size()), r.s.data());
               d["e"] = py::array_t<double>(static_cast<py::ssize_t>(r.e.size()), r.e.data());
               out.append(d);
             }
             return out;
           }, "Every result row: experiment, controller, v_cmd [m/s], metrics, decimated x, y, s, e [m] arrays.")
      .def("tables", [](const sim::Comparison& c) {
             char* buf = nullptr;
             std::size_t len = 0;
             std::FILE* f = open_memstream(&buf, &len);
             c.print_tables(f);
             std::fclose(f);
             std::string s(buf, len);
             std::free(buf);
             return s;
           }, "The tables as text (as pathctl_compare prints them).");
}

}  // namespace pathctl_py
