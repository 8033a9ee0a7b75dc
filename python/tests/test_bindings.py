# SPDX-License-Identifier: MIT
"""Tests of the Python bindings: round trips against the C++ results, numpy
shapes and dtypes, errors, and every controller stepping from Python.

Run by the README's test command (ctest: python_bindings) with
PYTHONPATH=<build>/python and PATHCTL_CPP_REFERENCE=<the C++ reference run>.
"""
import json
import math
import os
import subprocess

import numpy as np
import pytest

import pathctl as pc


def cpp_reference(*args):
    """The C++ program's answer for the same inputs (python/tests/cpp_reference.cpp), as JSON."""
    exe = os.environ.get("PATHCTL_CPP_REFERENCE")
    if not exe:
        pytest.skip("PATHCTL_CPP_REFERENCE is not set (run through ctest)")
    return json.loads(subprocess.run([exe, *args], check=True, capture_output=True, text=True).stdout)


def reference_run(record_trace=True):
    """HBZ at 0.5 m/s on the reference lemniscate cut at 200 s: 10,000 steps (as cpp_reference run)."""
    sc = pc.sim.scenarios.reference()
    sc.max_time = 200.0
    return sc.run(pc.Hbz(sc.nominal, v_max=0.5), record_trace=record_trace)


def reference_hbz_run():
    sc = pc.sim.scenarios.reference()
    return sc.run(pc.Hbz(sc.nominal, v_max=1.0))


# --- round trips against C++ -------------------------------------------------

def test_closed_loop_run_gives_the_identical_trace(tmp_path):
    """The same scenario and law run from Python give the C++ program's trace, every column, bit for bit."""
    csv = tmp_path / "trace.csv"
    ref = cpp_reference("run", str(csv))
    cpp = np.genfromtxt(csv, delimiter=",", names=True)
    r = reference_run()
    tr = r.trace
    assert len(r) == ref["steps"] == 10000 and r.metrics.stop_reason == ref["stop_reason"]
    for name in cpp.dtype.names:
        np.testing.assert_array_equal(tr[name], cpp[name], err_msg=name)
    m = r.metrics
    assert (m.mean_abs_error, m.max_abs_error, m.mean_speed, m.time, m.completed) == (
        ref["mean_abs_error"], ref["max_abs_error"], ref["mean_speed"], ref["time"], ref["completed"])


def test_fit_icr_is_the_cpp_fit():
    """fit_icr from Python on the simulated calibration log gives the C++ fit, bit for bit."""
    ref = cpp_reference("fit")
    log = pc.simulated_calibration_log(pc.presets.summit_xl(pc.IcrParams.grass()), False, 3.0, 1)
    total = 0.0
    for x in log["x"]:  # summed in order, as the C++ program does (np.sum sums pairwise)
        total += float(x)
    assert len(log["t"]) == ref["log_samples"] and total == ref["log_sum_x"]
    fit = pc.fit_icr(log)
    for k in ("x_icr", "y_icr_l", "y_icr_r", "alpha_l", "alpha_r"):
        assert getattr(fit.params, k) == ref[k], k
    assert fit.rms_position == ref["rms_position"] and fit.samples == ref["samples"]


def test_projection_is_the_cpp_projection():
    """project_many gives the C++ windowed projection of the same points in the same order."""
    ref = cpp_reference("project")
    # The points through libm's cos and sin, as the C++ program computes
    # them: numpy's own vectorised cos/sin (AVX-512 on some hosts) may differ
    # in the last bit, and so would the points (seen on 2026-12-21).
    pts = [(0.5 + 0.01 * i) * np.array([math.cos(0.05 * i), math.sin(0.05 * i)]) for i in range(500)]
    out = pc.shapes.lemniscate(22.15, laps=2).project_many(np.array(pts))
    np.testing.assert_array_equal(out["s"], ref["s"])
    np.testing.assert_array_equal(out["lateral"], ref["lateral"])


def test_projection_hint_from_the_path():
    """Issue 40: a hint built field by field is discarded and says so; hint_at(s) gives a warm hint."""
    path = pc.shapes.lemniscate(22.15, laps=1)
    q = path.at(0.0)  # the lemniscate crosses itself at its start, s = 0 and s = L / 2
    crossing = pc.Vec2(q.x, q.y)
    warm = path.hint_at(path.length / 2)
    r = path.project(crossing, warm)
    assert r.valid and not r.hint_discarded and abs(r.s - path.length / 2) < 0.05
    by_hand = pc.ProjectionHint()
    by_hand.s, by_hand.valid = path.length / 2, True
    r = path.project(crossing, by_hand)
    assert r.valid and r.hint_discarded and r.s < 0.05  # a cold start: the earliest pass


@pytest.mark.skipif(not pc.have_tune, reason="the tuner needs NLopt (libnlopt-cxx-dev)")
def test_tuner_is_the_cpp_tuner():
    ref = cpp_reference("tune")
    sc = pc.sim.scenarios.u_curve(pc.presets.gloin(), pc.sim.scenarios.gloin_footprint(True))
    res = pc.tune.tune(pc.tune.laws.stanley_bicycle(), [pc.tune.Case_Bicycle(sc, 0.6)],
                       options=pc.tune.Options(max_evaluations=6, seed=3, threads=1))
    assert res.gains == ref["gains"] and res.best.cost == ref["cost"] and res.evaluations == ref["evaluations"]


def test_structures_round_trip():
    """A structure rebuilt from its to_dict() equals the original, field for field (nested ones too)."""
    p = pc.params_of("Hbz", pc.presets.summit_xl(), v_max=1.7, gains={"zeta": 21.0, "crab_compensation": False})
    q = type(p)(**p.to_dict())
    assert q.to_dict() == p.to_dict() and repr(q) == repr(p)
    pts = np.array([[0.0, 0.0], [1.5, 0.25], [3.0, -1.0]])
    np.testing.assert_array_equal(pc.Polyline(pts).points(), pts)


def test_stepping_from_python_reproduces_the_runner():
    """A loop written in Python (plant, observation, controller, step) gives the runner's commands."""
    robot = pc.presets.lab("unicycle")
    path = pc.shapes.u_curve(4.0, 1.5)
    law = pc.PurePursuit(robot, cruise={"speed": 0.8})
    plant = pc.plant(robot, start=(0.0, 0.3, 0.0), dt=0.02, delay_periods=1)
    state = law.State()
    cmds = []
    for _ in range(300):
        out = law(plant.observe(), path, state)
        assert pc.is_operational(out.status) or out.status == pc.Status.goal_reached
        cmds.append((out.command.v, out.command.omega))
        plant.step(out.command)
    run = pc.sim.run(law, pc.plant(robot, start=(0.0, 0.3, 0.0), dt=0.02, delay_periods=1), path,
                     pc.sim.RunConfig(max_time=6.0))
    np.testing.assert_array_equal(np.array(cmds), np.stack([run.trace["v"], run.trace["omega"]], axis=1))


def test_polyline_queries_match_the_closed_form():
    """Projection, arc length and curvature of a circle agree with the closed form."""
    r = 2.0
    arc = pc.shapes.arc(r, math.pi, pc.ShapeOptions(spacing=0.01))
    assert arc.length == pytest.approx(math.pi * r, rel=1e-5)  # chords of 1 cm
    rng = np.random.default_rng(3)
    ang = rng.uniform(0.1, math.pi - 0.1, 200)
    rad = rng.uniform(1.8, 2.2, 200)
    # The arc starts at the origin heading +x and turns left about (0, r).
    pts = np.stack([rad * np.sin(ang), r - rad * np.cos(ang)], axis=1)
    for p, a, d in zip(pts, ang, rad):
        pr = arc.project_global(pc.Vec2(*p))
        assert pr.s == pytest.approx(a * r, abs=1e-3)  # feet on 1 cm chords: |r - d| * dtheta / 2
        assert pr.lateral == pytest.approx(r - d, abs=1e-4)
        assert pr.kappa == pytest.approx(1.0 / r, rel=1e-3)
    at = arc.at(np.linspace(0, arc.length, 50))
    assert set(at) == {"s", "x", "y", "theta", "kappa", "dkappa"}
    np.testing.assert_allclose(np.hypot(at["x"], at["y"] - r), r, atol=1e-4)


def test_shapes_lengths():
    assert pc.shapes.oval(10.0, 3.0).length == pytest.approx(20 + 2 * math.pi * 3, rel=1e-4)
    assert pc.shapes.line(7.5).length == pytest.approx(7.5)
    assert pc.shapes.lemniscate(22.15, laps=2).length == pytest.approx(44.3, rel=1e-3)
    sp = pc.smooth_path(np.array([[0, 0], [5, 1], [10, 0]]), spacing=0.1)
    assert sp.length > 10 and sp.size > 100


def test_fit_icr_recovers_the_true_parameters():
    truth = pc.presets.summit_xl(pc.IcrParams.grass())
    log = pc.simulated_calibration_log(truth, minutes=3.0)
    assert set(log) == {"t", "v_left", "v_right", "x", "y", "theta"}
    fit = pc.fit_icr(log)
    g = pc.IcrParams.grass()
    for name, tol in (("x_icr", 0.03), ("y_icr_l", 0.03), ("y_icr_r", 0.03), ("alpha_l", 0.02), ("alpha_r", 0.02)):
        assert getattr(fit.params, name) == pytest.approx(getattr(g, name), abs=tol), name
    assert fit.covariance.shape == (5, 5)


def test_icr_log_csv_round_trip(tmp_path):
    truth = pc.presets.summit_xl(pc.IcrParams.grass())
    log = pc.simulated_calibration_log(truth, minutes=1.0)
    f = tmp_path / "log.csv"
    with open(f, "w") as out:
        out.write("t,v_left,v_right,x,y,theta\n")
        for row in zip(*(log[k] for k in ("t", "v_left", "v_right", "x", "y", "theta"))):
            out.write(",".join("%.17g" % v for v in row) + "\n")
    back = pc.read_icr_log_csv(str(f))
    for k in log:
        np.testing.assert_array_equal(back[k], log[k])


def test_run_many_is_parallel_and_deterministic():
    sc = pc.sim.scenarios.summit_field()
    laws = [pc.Hbz(sc.nominal, v_max=v) for v in (0.8, 1.2, 1.6, 2.0)]
    serial = [sc.run(c, record_trace=False).metrics for c in laws]
    batch = pc.sim.run_many(laws, sc, threads=2)
    assert [b.metrics.mean_abs_error for b in batch] == [s.mean_abs_error for s in serial]
    assert [b.metrics.completed for b in batch] == [s.completed for s in serial]
    with pytest.raises(ValueError, match="one scenario, or one per controller"):
        pc.sim.run_many(laws, [sc, sc], threads=2)


def test_comparison_runner():
    sc = pc.sim.scenarios.lemniscate(pc.presets.gloin(), pc.sim.scenarios.gloin_footprint(True), 1)
    ex = pc.experiment(sc, [("Stanley", lambda s, v: pc.Stanley(s.nominal, cruise={"speed": v})),
                            ("PurePursuit", lambda s, v: pc.PurePursuit(s.nominal, cruise={"speed": v}))],
                       [0.5, 0.8])
    cmp = pc.sim.Comparison()
    cmp.run(ex)
    rows = cmp.rows()
    assert [(r["controller"], r["v_cmd"]) for r in rows] == [("Stanley", 0.5), ("Stanley", 0.8),
                                                          ("PurePursuit", 0.5), ("PurePursuit", 0.8)]
    assert all(r["metrics"].completed for r in rows)
    assert "Stanley" in cmp.tables() and "|e|mean" in cmp.tables()


# --- numpy shapes, dtypes and errors ----------------------------------------

def test_point_arrays_shapes_and_dtypes():
    for pts in ([[0, 0], [1, 0], [2, 1]], np.array([[0, 0], [1, 0], [2, 1]], dtype=np.int32),
                np.array([[0, 0], [1, 0], [2, 1]], dtype=np.float32), ((0.0, 0.0), (1.0, 0.0), (2.0, 1.0))):
        p = pc.Polyline(pts)
        assert p.size == 3 and p.points().dtype == np.float64 and p.points().shape == (3, 2)
    for bad in (np.zeros((3, 3)), np.zeros(4), np.zeros((2, 2, 2))):
        with pytest.raises(ValueError, match=r"shape \(N, 2\)"):
            pc.Polyline(bad)
    with pytest.raises(TypeError, match=r"\(N, 2\) array"):
        pc.Polyline("not points")
    p = pc.shapes.line(10.0)
    out = p.project_many(np.array([[1.0, 0.5], [np.nan, 0.0], [3.0, -0.25]]))
    assert out["s"].shape == (3,) and out["s"].dtype == np.float64 and out["reacquired"].dtype == bool
    np.testing.assert_allclose(out["lateral"][[0, 2]], [0.5, -0.25])
    assert math.isnan(out["s"][1])


def test_trace_columns():
    r = reference_run()
    tr = r.trace
    n = len(r)
    assert r.channel_names == ["v_left", "v_right"]
    for k in ("t", "x", "y", "theta", "v_left", "v_right", "v_cmd", "omega_cmd", "s", "error", "status"):
        assert tr[k].shape == (n,), k
    assert tr["t"].dtype == np.float64 and tr["status"].dtype.kind == "i"
    assert np.all(np.diff(tr["t"]) > 0)
    assert np.isfinite(np.stack([tr[k] for k in ("x", "y", "v_left", "v_right")])).all()


def test_invalid_parameters_name_the_field():
    robot = pc.presets.summit_xl()
    with pytest.raises(ValueError, match=r"v_max \(Hbz::Params\) = -1: must be finite and > 0"):
        pc.Hbz(robot, v_max=-1.0)
    with pytest.raises(ValueError, match=r"cruise\.speed"):
        pc.PurePursuit(robot, cruise={"speed": float("nan")})
    with pytest.raises(ValueError, match=r"gains\.zeta"):
        pc.Hbz(robot, gains=pc.HbzGains(zeta=0.0))
    with pytest.raises(TypeError, match="unexpected keyword argument 'vmax'"):
        pc.Hbz(robot, vmax=1.0)
    with pytest.raises(ValueError, match="given"):
        pc.SkidSteer(pc.IcrParams(), pc.SkidSteer.Limits(max_tread_speed=3.0, max_accel=4.0))
    with pytest.raises(TypeError, match="not available for the bicycle model"):
        pc.Hbz(pc.presets.gloin())
    with pytest.raises(ValueError, match="fewer than two distinct points"):
        pc.Polyline(np.zeros((5, 2)))
    with pytest.raises(ValueError, match="not finite"):
        pc.Polyline([[0, 0], [float("inf"), 1]])
    with pytest.raises(ValueError, match="shapes.oval"):
        pc.shapes.oval(-1.0, 2.0)
    with pytest.raises(ValueError, match="fit_icr"):
        pc.fit_icr({"t": [0.0, 0.1], "v_left": [0, 0], "v_right": [0, 0], "x": [0, 0], "y": [0, 0], "theta": [0, 0]})
    with pytest.raises(ValueError, match="missing column 'theta'"):
        pc.fit_icr({"t": [0.0], "v_left": [0], "v_right": [0], "x": [0], "y": [0]})
    with pytest.raises(ValueError, match="Plant"):
        pc.plant(robot, dt=-0.02)
    assert pc.Cruise(speed=-1.0).validate().startswith("speed (Cruise) = -1")
    assert pc.Cruise().validate() is None


def test_params_keyword_defaults_and_repr():
    p = pc.controller_class("Stanley", pc.Bicycle).Params()
    assert p.k == 2.0 and p.cruise.speed == 1.0
    q = pc.params_of("Stanley", pc.presets.gloin(), k=3.0, cruise={"speed": 0.7, "goal": {"tolerance": 0.1}})
    assert (q.k, q.cruise.speed, q.cruise.goal.tolerance) == (3.0, 0.7, 0.1)
    assert "k=3.0" in repr(q) and q.to_dict()["cruise"]["goal"]["tolerance"] == 0.1
    q.cruise.speed = 0.9  # nested structures are references into the parameters
    assert q.cruise.speed == 0.9


ALL_LAWS = [(family, model) for family, models in sorted(pc.CONTROLLERS.items()) for model in sorted(models)]

ROBOTS = {"skid_steer": pc.presets.summit_xl(), "unicycle": pc.presets.lab("unicycle"),
          "bicycle": pc.presets.gloin(), "bi_steer": pc.presets.gloin("bi_steer"), "omni": pc.presets.arnie()}


@pytest.mark.parametrize("family,model", ALL_LAWS)
def test_every_controller_steps_and_rejects_bad_input(family, model):
    """Every bound controller: a step on a good observation is finite; a NaN pose gives
    Status.invalid_input and a stop; dt <= 0 likewise."""
    robot = ROBOTS[model]
    law = pc.make_controller(family, robot)
    path = pc.shapes.line(10.0)
    state = law.State()
    obs = pc.observation((0.0, 0.2, 0.0), (0.3, 0.0, 0.0), dt=0.02)
    obs.obstacles = pc.ObstacleSet(np.array([[5.0, 3.0]]))
    obs.target = pc.TargetObservation(valid=True, pose=pc.Pose2(3.0, 0.0, 0.0), speed=0.5)  # HbzFollow, Ofc
    out = law(obs, path, state)
    assert np.isfinite(out.command.to_array()).all()
    assert pc.is_operational(out.status), pc.status_name(out.status)
    bad = pc.observation((float("nan"), 0.0, 0.0), dt=0.02)
    out = law(bad, path, law.State())
    assert out.status == pc.Status.invalid_input
    assert np.isfinite(out.command.to_array()).all()
    out = law(pc.observation((0.0, 0.0, 0.0), dt=0.0), path, law.State())
    assert out.status == pc.Status.invalid_input


@pytest.mark.parametrize("family", ["Hbz", "Slpinl", "Pbr", "PurePursuit", "OrthExp"])
def test_skid_steer_laws_converge_from_random_starts(family):
    """Each law from five random starts beside the path finishes the line with a small error."""
    robot = pc.presets.summit_xl()
    rng = np.random.default_rng(11)
    path = pc.shapes.line(20.0)
    for _ in range(5):
        y0, th0 = rng.uniform(-0.8, 0.8), rng.uniform(-0.6, 0.6)
        run = pc.sim.run(pc.make_controller(family, robot), pc.plant(robot, start=(0.0, y0, th0), dt=0.02), path,
                         pc.sim.RunConfig(max_time=60.0))
        assert run.metrics.completed, (family, y0, th0, run.metrics.stop_reason)
        assert abs(run.trace["error"][-1]) < 0.1


@pytest.mark.skipif(not pc.have_tune, reason="the tuner needs NLopt (libnlopt-cxx-dev)")
def test_tuner_is_deterministic_and_within_bounds():
    sc = pc.sim.scenarios.u_curve(pc.presets.gloin(), pc.sim.scenarios.gloin_footprint(True))
    law = pc.tune.laws.stanley_bicycle()
    cases = [pc.tune.Case_Bicycle(sc, 0.6)]
    opt = pc.tune.Options(max_evaluations=6, seed=3, threads=1)
    a = pc.tune.tune(law, cases, options=opt)
    b = pc.tune.tune(law, cases, options=opt)
    assert a.evaluations == 6 and a.gains == b.gains
    assert a.best.cost <= a.at_defaults.cost
    for g, x in zip(law.gains, a.gains):
        assert g.lo <= x <= g.hi
    assert a.defaults == [g.initial for g in law.gains]
    c = law.make(sc, 0.6, a.gains)
    assert sc.run(c).metrics.completed


def test_planned_follower_passes_the_obstacles_of_chapter5():
    """PlannedFollower (local planner + HBZ) drives the chapter-5 oval around its three boxes."""
    sc = pc.sim.scenarios.chapter5_oval()
    law = pc.PlannedFollower(pc.LocalPlanner(sc.nominal), pc.Hbz(sc.nominal, v_max=1.0))
    m = sc.run(law).metrics
    assert m.completed and m.collisions == 0 and m.min_clearance > 0.2
    st, local = pc.LocalPlanner(sc.nominal).plan(pc.Pose2(0, 0, 0), 1.0, pc.shapes.line(10.0),
                                                pc.ObstacleSet(np.array([[3.0, 0.0]])))
    assert st == pc.Status.ok and np.abs(local.points()[:, 1]).max() > 0.5  # the local path swerves
    with pytest.raises(TypeError, match="takes a Hbz follower"):
        pc.PlannedFollower(pc.LocalPlanner(sc.nominal), pc.Slpinl(sc.nominal))


def test_observation_keeps_its_obstacle_set_alive():
    """An ObstacleSet given to an observation as a temporary stays alive while the observation does."""
    import gc
    obs = pc.observation((0.0, 0.0, 0.0), (0.5, 0.0, 0.0), dt=0.02)
    obs.obstacles = pc.ObstacleSet(np.array([[2.0, 0.0], [2.0, 0.2]]))
    gc.collect()
    assert obs.obstacles.size() == 2 and obs.obstacles.distance(pc.Vec2(0.0, 0.0)) == pytest.approx(2.0)


def test_the_api_page_of_the_docs_runs():
    """The code block of docs/python.md's "The API in one page" runs as printed."""
    doc = os.path.join(os.path.dirname(__file__), "..", "..", "docs", "python.md")
    with open(doc) as f:
        text = f.read()
    block = text.split("## The API in one page", 1)[1].split("```python", 1)[1].split("```", 1)[0]
    env = {}
    exec(compile(block, "docs/python.md", "exec"), env)
    assert env["run"].metrics.completed and env["run2"].metrics.completed
    assert len(env["runs"]) == 3 and env["fit"].well_determined
    assert env["res"].evaluations == 20
