#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Cost of a closed-loop run from Python against the same run in C++, measured
in one run of this script: HBZ (v_max 0.5 m/s) on the reference lemniscate
for 200 s, exactly 10,000 control steps, without a trace (and, from Python,
with the trace converted to numpy arrays). Best of 5 x 10 runs each. A
timing script, not a test (issue 21: under 2x).

    PYTHONPATH=build/gcc-release/python python3 bench/python_run.py build/gcc-release/python/pathctl_py_reference
"""
import json
import os
import subprocess
import sys
import tempfile
import time

import pathctl as pc


def best_of(f, repeats=5, inner=10):
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(inner):
            f()
        best = min(best, (time.perf_counter() - t0) / inner)
    return best


def main():
    exe = sys.argv[1]
    sc = pc.sim.scenarios.reference()
    sc.max_time = 200.0
    law = pc.Hbz(sc.nominal, v_max=0.5)
    steps = len(sc.run(law))
    with tempfile.TemporaryDirectory() as d:
        csv = os.path.join(d, "trace.csv")
        cpp = min(json.loads(subprocess.run([exe, "run", csv, "--time", "10"], check=True, capture_output=True,
                                            text=True).stdout)["seconds_per_run"] for _ in range(5))
    py = best_of(lambda: sc.run(law, record_trace=False))
    py_trace = best_of(lambda: sc.run(law).trace)
    print("run of %d steps: C++ %.2f ms, Python %.2f ms (%.2fx), Python with the trace as arrays %.2f ms (%.2fx)"
          % (steps, cpp * 1e3, py * 1e3, py / cpp, py_trace * 1e3, py_trace / cpp))


if __name__ == "__main__":
    main()
