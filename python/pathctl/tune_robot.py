# SPDX-License-Identifier: MIT
"""Tune for my robot: tune each law's gains for a robot described in a JSON
file, rank the laws on evaluation paths disjoint from the tuning paths, and
export each tuned parameter set as JSON (read back with load_params, with
validation) and as a C++ snippet.

    python3 -m pathctl.tune_robot robot.json [--laws hbz,slpinl,pure_pursuit]
        [--tune-path u_curve:3,1.5 --tune-path sine:1,8,16] [--eval-path lemniscate:22.15]
        [--speeds 0.5,1.0] [--budget 60] [--seed 1] [--threads 0] [--out tuned/]

The robot file (docs/tuning.md, "Tune for my robot"):

    {"name": "my_robot", "model": "skid_steer",
     "params": {"x_icr": 0.28, "y_icr_l": 0.39, "y_icr_r": -0.49, "alpha_l": 0.9, "alpha_r": 0.91},
     "limits": {"max_tread_speed": 3.0, "max_accel": 4.0},
     "plant": {"tau": [0.15, 0.15], "delay_periods": 1},
     "rate_hz": 50, "max_omega": 1.5, "footprint": {"length": 0.7, "width": 0.6}}

"model" is skid_steer, unicycle or bicycle; "params" and "limits" are the
model's fields (skid_steer: the ICR parameters, as pathctl_icr_calibrate
prints them); "plant" takes the simulator's PlantParams fields (lag tau per
command channel [s], delay_periods, substeps, noise sigmas, seed); rate_hz
[Hz] is the control rate, max_omega [rad/s] the yaw-rate limit the laws
get. A path is a named shape (line:L, arc:R,ANGLE, u_curve:STRAIGHT,R,
oval:STRAIGHT,R, rectangle:W,H,R, lemniscate:LAP, sine:AMP,WAVELENGTH,LENGTH;
lengths [m], angles [rad]) or a CSV file of waypoints x,y [m] (smoothed).
"""
import argparse
import json
import math
import os
import sys

import pathctl as pc

#: law key -> (display name, controller family, {model kind: tune.laws factory name})
LAWS = {
    "hbz": ("HBZ", "Hbz", {"skid_steer": "hbz"}),
    "slpinl": ("SLPINL", "Slpinl", {"skid_steer": "slpinl_skid_steer", "unicycle": "slpinl_unicycle"}),
    "pbr": ("PBR", "Pbr", {"skid_steer": "pbr"}),
    "pure_pursuit": ("PurePursuit", "PurePursuit", {"skid_steer": "pure_pursuit_skid_steer",
                                                     "unicycle": "pure_pursuit_unicycle",
                                                     "bicycle": "pure_pursuit_bicycle"}),
    "orth_exp": ("OrthExp", "OrthExp", {"skid_steer": "orth_exp_skid_steer", "unicycle": "orth_exp_unicycle",
                                        "bicycle": "orth_exp_bicycle"}),
    "stanley": ("Stanley", "Stanley", {"bicycle": "stanley_bicycle"}),
    "input_scaling": ("InputScaling", "InputScaling", {"unicycle": "input_scaling_unicycle",
                                                       "bicycle": "input_scaling_bicycle"}),
    "ackermann_pid": ("AckermannPid", "AckermannPid", {"bicycle": "ackermann_pid_bicycle"}),
}

MODELS = {"skid_steer": "SkidSteer", "unicycle": "Unicycle", "bicycle": "Bicycle"}

ROBOT_KEYS = {"name", "model", "params", "limits", "plant", "rate_hz", "max_omega", "footprint"}


class RobotFileError(ValueError):
    """A robot, path or parameter file that cannot be used; the message names the file and the field."""


def _fields(where, cls, values):
    """cls(**values) with errors naming `where` and the field."""
    if not isinstance(values, dict):
        raise RobotFileError("%s: expected an object of fields, got %s" % (where, type(values).__name__))
    try:
        obj = cls(**values)
    except TypeError as e:
        raise RobotFileError("%s: %s" % (where, e)) from None
    if hasattr(obj, "validate"):
        msg = obj.validate()
        if msg:
            raise RobotFileError("%s.%s" % (where, msg))
    return obj


def _read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as e:
        raise RobotFileError("%s: cannot read: %s" % (path, e.strerror)) from None
    except json.JSONDecodeError as e:
        raise RobotFileError("%s: not JSON: %s (line %d, column %d)" % (path, e.msg, e.lineno, e.colno)) from None


def load_robot(path):
    """The robot of a JSON file: (name, model kind, model, plant fields dict, rate [Hz], max_omega [rad/s], footprint)."""
    spec = _read_json(path)
    if not isinstance(spec, dict):
        raise RobotFileError("%s: expected a JSON object" % path)
    unknown = sorted(set(spec) - ROBOT_KEYS)
    if unknown:
        raise RobotFileError("%s: unknown key %s (keys: %s)" % (path, unknown[0], ", ".join(sorted(ROBOT_KEYS))))
    for key in ("model", "params", "limits"):
        if key not in spec:
            raise RobotFileError("%s: '%s' is required" % (path, key))
    kind = spec["model"]
    if kind not in MODELS:
        raise RobotFileError("%s: model: '%s' is not one of %s" % (path, kind, ", ".join(MODELS)))
    cls = getattr(pc, MODELS[kind])
    params = _fields("%s: params" % path, cls.Params, spec["params"])
    limits = _fields("%s: limits" % path, cls.Limits, spec["limits"])
    try:
        model = cls(params, limits)
    except ValueError as e:
        raise RobotFileError("%s: %s" % (path, e)) from None
    rate = spec.get("rate_hz", 50.0)
    max_omega = spec.get("max_omega", 1.5)
    for key, v in (("rate_hz", rate), ("max_omega", max_omega)):
        if not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
            raise RobotFileError("%s: %s = %r: must be a number > 0" % (path, key, v))
    footprint = _fields("%s: footprint" % path, pc.Footprint, spec.get("footprint", {}))
    plant = spec.get("plant", {})
    if not isinstance(plant, dict):
        raise RobotFileError("%s: plant: expected an object of fields" % path)
    try:
        pp = pc.plant_params(model, **plant)
    except TypeError as e:
        raise RobotFileError("%s: plant: %s" % (path, e)) from None
    msg = pp.validate()
    if msg:
        raise RobotFileError("%s: plant.%s" % (path, msg))
    return spec.get("name", os.path.splitext(os.path.basename(path))[0]), kind, model, plant, float(rate), \
        float(max_omega), footprint


def load_path(text):
    """A Polyline from a named shape 'kind:a,b,...' or a CSV file of waypoints x,y."""
    shapes = {"line": (pc.shapes.line, 1), "arc": (pc.shapes.arc, 2), "u_curve": (pc.shapes.u_curve, 2),
              "oval": (pc.shapes.oval, 2), "rectangle": (pc.shapes.rounded_rectangle, 3),
              "lemniscate": (pc.shapes.lemniscate, 1), "sine": (pc.shapes.sine, 3)}
    kind, _, args = text.partition(":")
    if kind in shapes and not os.path.exists(text):
        fn, n = shapes[kind]
        try:
            values = [float(a) for a in args.split(",")] if args else []
        except ValueError:
            raise RobotFileError("path %s: the arguments must be numbers" % text) from None
        if len(values) != n:
            raise RobotFileError("path %s: %s takes %d numbers, %d given" % (text, kind, n, len(values)))
        try:
            return fn(*values)
        except ValueError as e:
            raise RobotFileError("path %s: %s" % (text, e)) from None
    try:
        with open(text) as f:
            rows = []
            for i, line in enumerate(f, 1):
                line = line.strip()
                if not line or line.startswith("#"):
                    continue
                parts = line.split(",")
                try:
                    rows.append((float(parts[0]), float(parts[1])))
                except (ValueError, IndexError):
                    if rows or i > 1:
                        raise RobotFileError("%s:%d: expected x,y [m], got '%s'" % (text, i, line)) from None
    except OSError as e:
        raise RobotFileError("path %s: not a shape (%s) and not a readable file: %s"
                             % (text, ", ".join(shapes), e.strerror)) from None
    try:
        return pc.smooth_path(rows, spacing=0.05)
    except ValueError as e:
        raise RobotFileError("%s: %s" % (text, e)) from None


def make_scenario(model, plant, rate, max_omega, footprint, path, name):
    sc = pc.scenario(model, name=name, rate_hz=rate, max_omega=max_omega, footprint=footprint)
    pp = pc.plant_params(model, **plant)
    sc.plant = pp
    sc.route = [path]
    p0 = path.vertex(0)
    sc.start = pc.Pose2(p0.x, p0.y, p0.theta)
    sc.max_time = max(60.0, 4.0 * path.length / 0.2)
    return sc


def set_dotted(obj, name, value):
    parts = name.split(".")
    for p in parts[:-1]:
        obj = getattr(obj, p)
    setattr(obj, parts[-1], value)


def tuned_params(family, model, law, gains):
    """The family's default Params for `model` with the tuned gains (dotted field names) applied."""
    p = pc.params_of(family, model)
    for g, x in zip(law.gains, gains):
        set_dotted(p, g.name, x)
    p.check()
    return p


def save_params(path, family, model_kind, params, extra=None):
    """Write Params as JSON: {"family", "model", "params": {...}} (read back with load_params)."""
    doc = {"family": family, "model": model_kind, "params": params.to_dict()}
    doc.update(extra or {})

    def plain(v):
        if isinstance(v, dict):
            return {k: plain(x) for k, x in v.items()}
        if hasattr(v, "name") and hasattr(v, "value") and not isinstance(v, (int, float)):
            return v.name  # an enum: its name
        if hasattr(v, "to_dict"):
            return plain(v.to_dict())
        return v

    with open(path, "w") as f:
        json.dump(plain(doc), f, indent=2)
        f.write("\n")


def load_params(path):
    """The Params of a file written by save_params (or by hand), validated: (family, model kind, Params).
    Errors name the file and the field."""
    doc = _read_json(path)
    if not isinstance(doc, dict):
        raise RobotFileError("%s: expected a JSON object" % path)
    for key in ("family", "model", "params"):
        if key not in doc:
            raise RobotFileError("%s: '%s' is required" % (path, key))
    if doc["model"] not in pc.CONTROLLERS.get(doc["family"], {}):
        raise RobotFileError("%s: no law %s for model %s" % (path, doc["family"], doc["model"]))
    cls = pc.CONTROLLERS[doc["family"]][doc["model"]].Params

    def build(target, values, where):
        for k, v in values.items():
            if k not in type(target).field_names:
                raise RobotFileError("%s: %s%s is not a field of %s" % (path, where, k, type(target).__qualname__))
            cur = getattr(target, k)
            if isinstance(v, dict) and hasattr(cur, "to_dict"):
                build(cur, v, where + k + ".")
            else:
                if isinstance(v, str) and hasattr(type(cur), "__members__"):
                    if v not in type(cur).__members__:
                        raise RobotFileError("%s: %s%s = '%s': one of %s" % (path, where, k, v,
                                                                              ", ".join(type(cur).__members__)))
                    v = type(cur).__members__[v]
                try:
                    setattr(target, k, v)
                except TypeError as e:
                    raise RobotFileError("%s: %s%s: %s" % (path, where, k, e)) from None
    p = cls()
    build(p, doc["params"], "")
    msg = p.validate()
    if msg:
        raise RobotFileError("%s: params.%s" % (path, msg))
    return doc["family"], doc["model"], p


def cpp_snippet(family, model_kind, law, gains):
    """C++ lines that set the tuned gains on the law's default Params."""
    model = {"skid_steer": "SkidSteer<double>", "unicycle": "Unicycle<double>", "bicycle": "Bicycle<double>"}[model_kind]
    lines = ["// %s tuned by pathctl.tune_robot (%s); the other fields keep their defaults." % (family, law.name),
             "pathctl::%s<pathctl::%s>::Params p;" % (family, model)]
    for g, x in zip(law.gains, gains):
        lines.append("p.%s = %.6g;  // tuned in [%g, %g], default %g" % (g.name, x, g.lo, g.hi, g.initial))
    return "\n".join(lines) + "\n"


def ranking_svg(path, rows, eval_scenarios, runs):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax_bar, ax_path) = plt.subplots(1, 2, figsize=(12, 4.8))
    names = [r["law"] for r in rows]
    ax_bar.barh(names[::-1], [r["mean_abs_error"] for r in rows][::-1], color="tab:blue", label="mean |e|")
    ax_bar.barh(names[::-1], [r["default_mean_abs_error"] for r in rows][::-1], color="none", edgecolor="k",
                label="mean |e| at the defaults")
    ax_bar.set_xlabel("mean |e| over the evaluation runs [m]")
    ax_bar.legend(fontsize=8)
    sc = eval_scenarios[0]
    ref = sc.route[0].points()
    ax_path.plot(ref[:, 0], ref[:, 1], color="0.75", lw=4, label="path")
    for r in rows[:3]:
        tr = runs[r["law"]]
        ax_path.plot(tr["x"], tr["y"], lw=1, label=r["law"])
    ax_path.set_aspect("equal")
    ax_path.legend(fontsize=8)
    ax_path.set_title("best three on %s" % sc.name)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m pathctl.tune_robot", description=__doc__.split("\n\n")[0])
    ap.add_argument("robot", help="robot description (JSON)")
    ap.add_argument("--laws", default="", help="comma-separated: %s (default: every law for the model)"
                    % ", ".join(LAWS))
    ap.add_argument("--tune-path", action="append", default=[], help="tuning path (repeatable)")
    ap.add_argument("--eval-path", action="append", default=[], help="evaluation path (repeatable)")
    ap.add_argument("--speeds", default="0.5,1.0", help="commanded speeds [m/s], comma-separated")
    ap.add_argument("--budget", type=int, default=60, help="evaluations per law (the same for every law)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--threads", type=int, default=0, help="0: every core")
    ap.add_argument("--out", default="tuned", help="output directory")
    a = ap.parse_args(argv)
    if not pc.have_tune:
        print("pathctl.tune_robot: the tuner is not built (NLopt: Debian libnlopt-cxx-dev)", file=sys.stderr)
        return 2
    try:
        name, kind, model, plant, rate, max_omega, footprint = load_robot(a.robot)
        laws = [k.strip() for k in a.laws.split(",") if k.strip()] or [k for k, v in LAWS.items() if kind in v[2]]
        for k in laws:
            if k not in LAWS:
                raise RobotFileError("--laws: unknown law '%s' (laws: %s)" % (k, ", ".join(LAWS)))
            if kind not in LAWS[k][2]:
                raise RobotFileError("--laws: %s is not available for the %s model" % (k, kind))
        try:
            speeds = [float(v) for v in a.speeds.split(",")]
        except ValueError:
            raise RobotFileError("--speeds: expected numbers, got '%s'" % a.speeds) from None
        if not speeds or any(not math.isfinite(v) or v <= 0 for v in speeds):
            raise RobotFileError("--speeds: every speed must be > 0 m/s")
        tune_specs = a.tune_path or ["u_curve:3,1.5", "sine:1,8,16"]
        eval_specs = a.eval_path or ["lemniscate:22.15", "rectangle:12,8,1.5"]
        overlap = sorted(set(tune_specs) & set(eval_specs))
        if overlap:
            raise RobotFileError("the tuning and evaluation paths must be disjoint: %s is both" % overlap[0])
        tune_sc = [make_scenario(model, plant, rate, max_omega, footprint, load_path(t), "tune %s" % t)
                   for t in tune_specs]
        eval_sc = [make_scenario(model, plant, rate, max_omega, footprint, load_path(t), "eval %s" % t)
                   for t in eval_specs]
    except RobotFileError as e:
        print("pathctl.tune_robot: %s" % e, file=sys.stderr)
        return 2

    case = getattr(pc.tune, "Case_" + MODELS[kind])
    tune_cases = [case(s, v) for s in tune_sc for v in speeds]
    eval_cases = [case(s, v) for s in eval_sc for v in speeds]
    os.makedirs(a.out, exist_ok=True)
    opt = pc.tune.Options(max_evaluations=a.budget, seed=a.seed, threads=a.threads)
    rows, best_runs = [], {}
    print("robot %s (%s), %d tuning and %d evaluation runs per gain set, budget %d per law"
          % (name, kind, len(tune_cases), len(eval_cases), a.budget))
    for key in laws:
        display, family, factories = LAWS[key]
        law = getattr(pc.tune.laws, factories[kind])()
        res = pc.tune.tune(law, tune_cases, options=opt)
        ev = pc.tune.evaluate(law, res.gains, eval_cases, threads=a.threads)
        ev0 = pc.tune.evaluate(law, res.defaults, eval_cases, threads=a.threads)
        params = tuned_params(family, model, law, res.gains)
        save_params(os.path.join(a.out, key + ".json"), family, kind, params,
                    {"tuned": {g.name: x for g, x in zip(law.gains, res.gains)}, "robot": name})
        with open(os.path.join(a.out, key + ".hpp"), "w") as f:
            f.write(cpp_snippet(family, kind, law, res.gains))
        rows.append({"law": law.name, "key": key, "cost": ev.cost, "mean_abs_error": ev.mean_abs_error,
                     "max_abs_error": ev.max_abs_error, "mean_speed": ev.mean_speed, "completed": ev.completed,
                     "smooth": ev.smooth, "runs": ev.runs, "default_mean_abs_error": ev0.mean_abs_error,
                     "default_completed": ev0.completed, "evaluations": res.evaluations, "wall": res.wall_seconds})
        best_runs[law.name] = eval_sc[0].run(law.make(eval_sc[0], speeds[-1], res.gains)).trace
    rows.sort(key=lambda r: (-(r["completed"] == r["runs"] and r["smooth"] == r["runs"]), r["cost"]))
    print("\nranking on the evaluation paths (%s) at %s m/s" % (", ".join(eval_specs), a.speeds))
    print("%-14s %8s %8s %8s %7s %6s %6s %12s %6s %7s" % ("law", "J", "|e|mean", "|e|max", "v_mean", "done",
                                                         "smooth", "|e| default", "evals", "wall_s"))
    for r in rows:
        print("%-14s %8.3f %8.3f %8.3f %7.2f %3d/%-2d %3d/%-2d %12.3f %6d %7.1f"
              % (r["law"], r["cost"], r["mean_abs_error"], r["max_abs_error"], r["mean_speed"], r["completed"],
                 r["runs"], r["smooth"], r["runs"], r["default_mean_abs_error"], r["evaluations"], r["wall"]))
    with open(os.path.join(a.out, "ranking.json"), "w") as f:
        json.dump(rows, f, indent=2)
    ranking_svg(os.path.join(a.out, "ranking.svg"), rows, eval_sc, best_runs)
    print("\nwrote %s: ranking.svg, ranking.json, <law>.json (pathctl.tune_robot.load_params reads it back) and "
          "<law>.hpp (C++)" % a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
