# SPDX-License-Identifier: MIT
"""pathctl: path-following control of wheeled mobile robots, from Python.

The C++ library (header-only, templated on the model) is bound in double
precision by the extension module ``pathctl._pathctl``. Each controller
exists once per model it supports (``Hbz_SkidSteer``, ``PurePursuit_Bicycle``,
...); the factories here pick the instantiation from the model::

    import numpy as np, pathctl as pc
    robot = pc.presets.summit_xl(pc.IcrParams.grass())
    hbz = pc.Hbz(robot, v_max=1.5, gains={"zeta": 20.0})
    path = pc.shapes.lemniscate(22.15, laps=2)
    sc = pc.sim.scenarios.reference()
    run = sc.run(pc.Hbz(sc.nominal, v_max=1.0))
    run.metrics.mean_abs_error, run.trace["x"], run.trace["error"]

Parameters take the C++ field names and defaults as keyword arguments
(nested structures as objects or dicts); an out-of-range value raises
ValueError naming the field; arrays of points are (N, 2) float arrays.
Whole runs, batches (``sim.run_many``), fits and tuning run in C++ with the
GIL released. Units are SI and radians throughout (docs/python.md).
"""

from . import _pathctl
from ._pathctl import *  # noqa: F401,F403
from ._pathctl import shapes, presets, sim  # noqa: F401

__version__ = _pathctl.version

#: Controller families and the models each is bound for.
CONTROLLERS = {}
for _name in dir(_pathctl):
    _obj = getattr(_pathctl, _name)
    if isinstance(_obj, type) and hasattr(_obj, "family") and hasattr(_obj, "model_type"):
        CONTROLLERS.setdefault(_obj.family, {})[_obj.model_type.name] = _obj
del _name, _obj


def controller_class(family, model):
    """The bound class of law `family` (e.g. "Hbz") for `model` (an instance or a model class)."""
    models = CONTROLLERS.get(family)
    if models is None:
        raise ValueError("unknown controller family %r (known: %s)" % (family, ", ".join(sorted(CONTROLLERS))))
    name = model.name if hasattr(model, "name") else str(model)
    cls = models.get(name)
    if cls is None:
        raise TypeError("%s is not available for the %s model (available: %s)"
                        % (family, name, ", ".join(sorted(models))))
    return cls


def make_controller(family, model, params=None, **fields):
    """Controller `family` on `model` with `params` (its Params) or keyword fields
    (C++ names and defaults; nested structures as objects or dicts)."""
    cls = controller_class(family, model)
    if params is None:
        params = cls.Params(**fields)
    elif fields:
        raise TypeError("give either params or keyword fields, not both")
    elif not isinstance(params, cls.Params):
        raise TypeError("params must be %s.Params, got %s" % (cls.__name__, type(params).__name__))
    if hasattr(cls, "from_model"):  # compositions: the default planner and follower for the model
        return cls.from_model(model, params)
    return cls(model, params)


def PlannedFollower(planner, follower, params=None, **fields):
    """A local planner (LocalPlanner_<Model>) and its follower as one controller (section 5.2)."""
    cls = controller_class("PlannedFollower", follower.model)
    if not isinstance(follower, cls.follower_type):
        raise TypeError("PlannedFollower on %s takes a %s follower" % (follower.model.name, cls.follower_name))
    return cls(planner, follower, params if params is not None else cls.Params(**fields))


def LocalPlanner(model, params=None, **fields):
    """The chapter-5 local planner for `model` (LocalPlanner_<Model>)."""
    cls = globals()["LocalPlanner_" + type(model).__name__]
    return cls(params if params is not None else cls.Params(**fields), model)


def _factory(family):
    def make(model, params=None, **fields):
        return make_controller(family, model, params, **fields)

    make.__name__ = family
    models = ", ".join(sorted(CONTROLLERS[family]))
    first = next(iter(CONTROLLERS[family].values()))
    make.__doc__ = "%s on a model (%s).\n\n%s\n\nParams fields: %s" % (
        family, models, first.__doc__ or "", ", ".join(first.Params.field_names))
    return make


for _family in list(CONTROLLERS):
    if _family != "PlannedFollower":
        globals()[_family] = _factory(_family)
del _family


def params_of(family, model, **fields):
    """The Params of law `family` for `model`, from keyword fields."""
    return controller_class(family, model).Params(**fields)


def _model_key(obj):
    return type(obj).__name__


def observation(pose, twist=None, dt=0.02, steering=0.0):
    """An Observation: pose (Pose2 or (x, y, theta)), twist (Twist2 or (vx, vy, omega)), dt [s], steering [rad]."""
    o = Observation()
    o.pose = pose if isinstance(pose, Pose2) else Pose2(*pose)
    if twist is not None:
        o.twist = twist if isinstance(twist, Twist2) else Twist2(*twist)
    o.dt = dt
    o.steering = steering
    return o


def _sim_attr(prefix, model):
    name = "%s_%s" % (prefix, _model_key(model))
    for mod in (sim, sim.scenarios):
        if hasattr(mod, name):
            return getattr(mod, name)
    raise TypeError("no %s for model %s" % (prefix, _model_key(model)))


def plant_params(truth, **fields):
    """PlantParams for the model of `truth` with keyword fields (tau, delay_periods, noise, seed, ...)."""
    p = _sim_attr("PlantParams", truth)(**fields)
    p.truth = truth
    return p


def plant(truth, start=(0.0, 0.0, 0.0), dt=0.02, **fields):
    """A simulated plant of `truth` at pose `start`, control period dt [s], plant fields by keyword."""
    p = plant_params(truth, **fields)
    pose = start if isinstance(start, Pose2) else Pose2(*start)
    return _sim_attr("Plant", truth)(p, truth.make_state(pose), dt)


def scenario(model, **fields):
    """An empty Scenario for the model of `model` (nominal and plant truth set to it), fields by keyword."""
    sc = _sim_attr("Scenario", model)(**fields)
    sc.nominal = model
    pp = sc.plant
    pp.truth = model
    sc.plant = pp
    return sc


def experiment(scenario, controllers, speeds, label=""):
    """A comparison experiment: `controllers` is a list of (name, make) or (name, make, note), where
    make(scenario, speed) returns a controller."""
    key = type(scenario).__name__.split("_", 1)[1]
    entry = getattr(sim, "ControllerEntry_" + key)
    entries = [e if isinstance(e, entry) else entry(*e) for e in controllers]
    return getattr(sim, "Experiment_" + key)(scenario, entries, list(speeds), label)
