#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Compare the skid-steer laws on the thesis's reference lemniscate (Summit XL
on grass, 50 Hz, one period of delay, 0.15 s tread lag) at one commanded
speed: a table of the errors and a picture of the paths and of the
cross-track error over time.

    PYTHONPATH=build/gcc-release/python python3 examples/python/compare_laws.py [--speed 1.0] [--out compare_laws.png]
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import pathctl as pc  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--speed", type=float, default=1.0, help="commanded speed [m/s]")
    ap.add_argument("--out", default="compare_laws.png", help="picture to write")
    a = ap.parse_args()

    sc = pc.sim.scenarios.reference()
    robot = sc.nominal
    laws = {
        "HBZ": pc.Hbz(robot, v_max=a.speed),
        "SLPINL": pc.Slpinl(robot, v_max=a.speed),
        "PBR": pc.Pbr(robot, speed=a.speed),
        "PBR, curvature feed-forward": pc.Pbr(robot, speed=a.speed, curvature_feedforward=True),
        "PurePursuit": pc.PurePursuit(robot, cruise={"speed": a.speed}),
    }
    runs = pc.sim.run_many(list(laws.values()), sc, record_trace=True)  # in parallel, in C++

    print("%s at %.2f m/s (%s)" % (sc.name, a.speed, sc.description))
    print("%-28s %8s %8s %8s %6s" % ("law", "|e|mean", "|e|max", "v_mean", "done"))
    for name, r in zip(laws, runs):
        m = r.metrics
        print("%-28s %8.3f %8.3f %8.2f %6s" % (name, m.mean_abs_error, m.max_abs_error, m.mean_speed,
                                               "yes" if m.completed else m.stop_reason))

    fig, (ax_path, ax_err) = plt.subplots(1, 2, figsize=(12, 4.5))
    ref = np.concatenate([p.points() for p in sc.route])
    ax_path.plot(ref[:, 0], ref[:, 1], color="0.7", lw=4, label="path")
    for name, r in zip(laws, runs):
        tr = r.trace
        ax_path.plot(tr["x"], tr["y"], lw=1, label=name)
        ax_err.plot(tr["t"], tr["error"], lw=1, label=name)
    ax_path.set_aspect("equal")
    ax_path.set_xlabel("x [m]")
    ax_path.set_ylabel("y [m]")
    ax_path.legend(fontsize=7)
    ax_err.set_xlabel("t [s]")
    ax_err.set_ylabel("cross-track error [m] (left +)")
    ax_err.grid(alpha=0.3)
    fig.suptitle("%s, %.1f m/s commanded" % (sc.name, a.speed))
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
