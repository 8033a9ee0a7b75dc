# SPDX-License-Identifier: MIT
"""The Python examples run headless (Agg), print their tables and write their pictures."""
import os
import subprocess
import sys

import pytest

EXAMPLES = os.environ.get("PATHCTL_PYTHON_EXAMPLES",
                          os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python"))


@pytest.mark.parametrize("script,expect", [
    ("compare_laws.py", ["HBZ", "PurePursuit", "|e|mean"]),
    ("calibrate.py", ["fitted: x_icr", "differential drive"]),
    ("gain_sweep.py", ["zeta \\ gamma", "best completed"]),
])
def test_example_runs_and_writes_its_picture(tmp_path, script, expect):
    png = tmp_path / (script[:-3] + ".png")
    env = dict(os.environ, MPLBACKEND="Agg")
    out = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), "--out", str(png)], cwd=tmp_path,
                         env=env, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    for e in expect:
        assert e in out.stdout, (e, out.stdout)
    assert png.stat().st_size > 10000
    with open(png, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"


def test_identify_tune_use_runs(tmp_path):
    """identify (simulated log) -> tune -> export -> the exported gains in a loop: reaches the goal."""
    import pathctl as pc
    if not pc.have_tune:
        pytest.skip("the tuner needs NLopt (libnlopt-cxx-dev)")
    out = subprocess.run([sys.executable, os.path.join(EXAMPLES, "identify_tune_use.py"), "--budget", "6",
                          "--out", str(tmp_path / "itu")], cwd=tmp_path, env=dict(os.environ, MPLBACKEND="Agg"),
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout + out.stderr
    for e in ("1. fitted ICR", "ranking on the evaluation paths", "C++ snippet", "goal_reached"):
        assert e in out.stdout, (e, out.stdout)
    assert (tmp_path / "itu" / "tuned" / "ranking.svg").exists()
