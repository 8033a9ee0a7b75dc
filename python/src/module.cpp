// SPDX-License-Identifier: MIT
// pathctl Python bindings - the extension module pathctl._pathctl. The
// package pathctl (python/pathctl/__init__.py) re-exports it with factories
// that pick the C++ instantiation from the model (pathctl.Hbz(robot, ...)).
#include "bind.hpp"

PYBIND11_MODULE(_pathctl, m) {
  m.doc() = "pathctl: path-following control of wheeled mobile robots (C++ bindings, double precision).";
  pathctl_py::bind_core(m);
  pathctl_py::bind_path(m);
  pathctl_py::bind_models(m);
  pathctl_py::bind_controllers_skid(m);
  pathctl_py::bind_controllers_other(m);
  pathctl_py::bind_compositions(m);
  pathctl_py::bind_sim(m);
  pathctl_py::bind_estimate(m);
  pathctl_py::bind_tune(m);
}
