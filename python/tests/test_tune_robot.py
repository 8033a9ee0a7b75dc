# SPDX-License-Identifier: MIT
"""Tune for my robot (pathctl.tune_robot): bad robot, path and parameter files give
errors naming the file and the field; a tiny run ranks the laws and exports
parameters that read back identically (JSON) and compile (C++)."""
import json
import os
import shutil
import subprocess

import pytest

import pathctl as pc
from pathctl import tune_robot as tr

GLOIN = {"name": "gloin", "model": "bicycle", "params": {"wheelbase": 0.36},
         "limits": {"max_speed": 1.0, "max_steer": 0.42, "max_steer_rate": 1.2, "max_accel": 1.0},
         "plant": {"tau": [0.1, 0.05], "delay_periods": 1}, "rate_hz": 50, "max_omega": 1.5}


def write(tmp_path, name, doc):
    p = tmp_path / name
    p.write_text(doc if isinstance(doc, str) else json.dumps(doc))
    return str(p)


@pytest.mark.parametrize("change,message", [
    (lambda d: d.pop("model"), "'model' is required"),
    (lambda d: d.update(model="tank"), "model: 'tank' is not one of"),
    (lambda d: d.update(colour="red"), "unknown key colour"),
    (lambda d: d["limits"].update(max_steer=-0.4), r"limits.max_steer \(Bicycle\) = -0.4: must be in"),
    (lambda d: d["limits"].pop("max_accel"), "max_accel"),
    (lambda d: d["params"].update(wheel_base=0.3), "params: .*unexpected keyword argument 'wheel_base'"),
    (lambda d: d["plant"].update(delay_periods=-1), r"plant.delay_periods"),
    (lambda d: d["plant"].update(lag=0.1), "plant: .*unexpected keyword argument 'lag'"),
    (lambda d: d.update(rate_hz=0), "rate_hz = 0: must be a number > 0"),
])
def test_bad_robot_files_name_the_file_and_the_field(tmp_path, change, message):
    doc = json.loads(json.dumps(GLOIN))
    change(doc)
    path = write(tmp_path, "robot.json", doc)
    with pytest.raises(tr.RobotFileError, match=message) as e:
        tr.load_robot(path)
    assert str(e.value).startswith(path)


def test_files_that_are_not_json_or_missing(tmp_path):
    with pytest.raises(tr.RobotFileError, match=r"not JSON: .*line 2"):
        tr.load_robot(write(tmp_path, "robot.json", '{"model": "bicycle",\n oops}'))
    with pytest.raises(tr.RobotFileError, match="cannot read"):
        tr.load_robot(str(tmp_path / "none.json"))


def test_bad_paths(tmp_path):
    with pytest.raises(tr.RobotFileError, match="oval takes 2 numbers, 1 given"):
        tr.load_path("oval:3")
    with pytest.raises(tr.RobotFileError, match="must be numbers"):
        tr.load_path("sine:a,b,c")
    with pytest.raises(tr.RobotFileError, match="shapes.u_curve"):
        tr.load_path("u_curve:3,-1")
    csv = write(tmp_path, "wp.csv", "x,y\n0,0\n1,0\n2,zero\n")
    with pytest.raises(tr.RobotFileError, match=r"wp.csv:4: expected x,y"):
        tr.load_path(csv)
    with pytest.raises(tr.RobotFileError, match="not a shape .* and not a readable file"):
        tr.load_path(str(tmp_path / "missing.csv"))
    ok = tr.load_path(write(tmp_path, "ok.csv", "x,y\n0,0\n2,0.5\n4,0\n"))
    assert ok.length > 4


def test_bad_parameter_files(tmp_path):
    with pytest.raises(tr.RobotFileError, match="no law Hbz for model bicycle"):
        tr.load_params(write(tmp_path, "p.json", {"family": "Hbz", "model": "bicycle", "params": {}}))
    with pytest.raises(tr.RobotFileError, match=r"cruise.speeed is not a field"):
        tr.load_params(write(tmp_path, "p.json", {"family": "Stanley", "model": "bicycle",
                                                  "params": {"cruise": {"speeed": 1}}}))
    with pytest.raises(tr.RobotFileError, match=r"params.k \(Stanley::Params\) = -1"):
        tr.load_params(write(tmp_path, "p.json", {"family": "Stanley", "model": "bicycle", "params": {"k": -1}}))
    with pytest.raises(tr.RobotFileError, match="speed_source = 'fast': one of"):
        tr.load_params(write(tmp_path, "p.json", {"family": "Stanley", "model": "bicycle",
                                                  "params": {"speed_source": "fast"}}))


def test_cli_errors_exit_2_with_the_message(tmp_path, capsys):
    robot = write(tmp_path, "robot.json", GLOIN)
    assert tr.main([robot, "--laws", "hbz"]) == 2
    assert "hbz is not available for the bicycle model" in capsys.readouterr().err
    assert tr.main([robot, "--tune-path", "oval:3,1", "--eval-path", "oval:3,1"]) == 2
    assert "must be disjoint" in capsys.readouterr().err
    assert tr.main([robot, "--speeds", "0.5,-1"]) == 2


@pytest.mark.skipif(not pc.have_tune, reason="the tuner needs NLopt (libnlopt-cxx-dev)")
def test_tiny_run_ranks_exports_and_reads_back(tmp_path, capsys):
    robot = write(tmp_path, "robot.json", GLOIN)
    out = tmp_path / "out"
    assert tr.main([robot, "--laws", "stanley,pure_pursuit", "--budget", "4", "--speeds", "0.6",
                    "--tune-path", "u_curve:2,1.5", "--eval-path", "oval:2,1.5", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "ranking on the evaluation paths (oval:2,1.5)" in text and "Stanley" in text
    ranking = json.loads((out / "ranking.json").read_text())
    assert {r["key"] for r in ranking} == {"stanley", "pure_pursuit"} and all(r["evaluations"] == 4 for r in ranking)
    assert (out / "ranking.svg").read_text().lstrip().startswith("<?xml")
    family, model, params = tr.load_params(str(out / "stanley.json"))
    saved = json.loads((out / "stanley.json").read_text())
    assert (family, model) == ("Stanley", "bicycle")
    for name, value in saved["tuned"].items():
        obj = params
        for part in name.split("."):
            obj = getattr(obj, part)
        assert obj == value, name
    law = pc.Stanley(pc.presets.gloin(), params)  # the read-back parameters drive the robot
    sc = pc.sim.scenarios.u_curve(pc.presets.gloin(), pc.sim.scenarios.gloin_footprint(True))
    assert sc.run(law).metrics.completed
    inc = os.environ.get("PATHCTL_INCLUDE_DIR")
    cxx = shutil.which("g++")
    if inc and cxx:  # the C++ snippet compiles and gives valid parameters
        src = tmp_path / "snippet.cpp"
        src.write_text("#include <pathctl/pathctl.hpp>\nint main() {\n%s  return p.valid() ? 0 : 1;\n}\n"
                       % (out / "stanley.hpp").read_text())
        exe = tmp_path / "snippet"
        subprocess.run([cxx, "-std=c++17", "-O0", "-I", inc, "-I", "/usr/include/eigen3", str(src), "-o", str(exe)],
                       check=True)
        assert subprocess.run([str(exe)]).returncode == 0


def test_exported_params_read_back_in_cpp(tmp_path):
    """Every law tune_robot exports for a skid-steered, a differential-drive and a car-like robot: the C++
    reader (pathctl/tune/params_json.hpp) reads the file, and what it holds is what Python wrote, field
    for field; a bad file gives the C++ reader's message naming the file, the line and the field."""
    exe = os.environ.get("PATHCTL_CPP_REFERENCE")
    if not exe:
        pytest.skip("PATHCTL_CPP_REFERENCE is not set (run through ctest)")
    cases = [("skid_steer", pc.presets.summit_xl(pc.IcrParams.grass()), ["Hbz", "Slpinl", "Pbr", "PurePursuit"]),
             ("unicycle", pc.presets.lab("unicycle"), ["Slpinl", "InputScaling", "OrthExp", "PurePursuit"]),
             ("bicycle", pc.presets.gloin(), ["PurePursuit", "Stanley", "InputScaling", "AckermannPid", "OrthExp"])]
    for kind, model, families in cases:
        for family in families:
            p = pc.params_of(family, model)
            fields = p.field_names
            first = next(f for f in fields if isinstance(getattr(p, f), float))
            setattr(p, first, getattr(p, first) * 1.25 + 0.1)  # one changed field, not a round value
            path = tmp_path / ("%s_%s.json" % (family, kind))
            tr.save_params(str(path), family, kind, p)
            written = json.loads(path.read_text())
            out = subprocess.run([exe, "params", str(path)], capture_output=True, text=True)
            assert out.returncode == 0, out.stderr
            back = json.loads(out.stdout)
            assert (back["family"], back["model"]) == (family, kind)
            assert back["params"] == written["params"], (family, kind)
    bad = tmp_path / "bad.json"
    bad.write_text('{"family": "Stanley", "model": "bicycle",\n "params": {"cruise": {"speeed": 1}}}\n')
    out = subprocess.run([exe, "params", str(bad)], capture_output=True, text=True)
    assert out.returncode == 2
    assert "bad.json:2: params.cruise.speeed: not a field of params.cruise" in out.stderr
