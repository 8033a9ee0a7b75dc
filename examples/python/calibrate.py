#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Calibrate a skid-steered robot's ICR parameters from a CSV log and show how
well the fitted model predicts the measured motion: each 10 s window is
re-integrated from its measured start pose with the logged tread speeds,
with the fitted parameters, with a preset, and as a plain differential drive.

Without a log, the documented manoeuvre is driven on a simulated Summit XL
on grass (noise and a localisation jump included) and written as CSV first.

    PYTHONPATH=build/gcc-release/python python3 examples/python/calibrate.py [log.csv] [--out calibrate.png]
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import pathctl as pc  # noqa: E402

COLUMNS = ("t", "v_left", "v_right", "x", "y", "theta")


def write_csv(path, log):
    with open(path, "w") as f:
        f.write(",".join(COLUMNS) + "\n")
        for row in zip(*(log[k] for k in COLUMNS)):
            f.write(",".join("%.9g" % v for v in row) + "\n")


def reintegrate(model, log, window=10.0):
    """Positions predicted by `model` over consecutive windows [s] from each window's measured start."""
    t = log["t"]
    out = np.empty((len(t), 2))
    start = 0
    state = None
    for i in range(len(t)):
        if i == start:
            state = model.make_state(pc.Pose2(log["x"][i], log["y"][i], log["theta"][i]))
        out[i] = (state.pose.x, state.pose.y)
        if i + 1 < len(t):
            cmd = pc.TreadSpeeds(left=log["v_left"][i], right=log["v_right"][i])
            state = model.integrate(state, cmd, t[i + 1] - t[i])
            if t[i + 1] - t[start] >= window:
                start = i + 1
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("log", nargs="?", help="CSV log (t,v_left,v_right,x,y,theta); default: simulated")
    ap.add_argument("--out", default="calibrate.png", help="picture to write")
    a = ap.parse_args()

    if a.log is None:
        truth = pc.presets.summit_xl(pc.IcrParams.grass())
        a.log = os.path.join(os.path.dirname(os.path.abspath(a.out)), "calibration_log.csv")
        write_csv(a.log, pc.simulated_calibration_log(truth, minutes=3.0))
        print("simulated the calibration manoeuvre on a Summit XL on grass:", a.log)
    log = pc.read_icr_log_csv(a.log)
    fit = pc.fit_icr(log)
    p = fit.params
    print("fitted: x_icr %.3f m, y_icr_l %.3f m, y_icr_r %.3f m, alpha_l %.3f, alpha_r %.3f" %
          (p.x_icr, p.y_icr_l, p.y_icr_r, p.alpha_l, p.alpha_r))
    print("sigma:  " + ", ".join("%.3g" % s for s in fit.sigma) + "; RMS position residual %.3f m (start %.3f m)" %
          (fit.rms_position, fit.rms_position_initial))

    limits = pc.SkidSteer.Limits(max_tread_speed=10.0, max_accel=10.0)
    models = {"fitted": pc.SkidSteer(p, limits), "preset grass (eq. 4.59)": pc.SkidSteer(pc.IcrParams.grass(), limits),
              "differential drive, track 0.6 m": pc.SkidSteer(pc.IcrParams.differential(0.6), limits)}
    meas = np.stack([log["x"], log["y"]], axis=1)
    fig, (ax, ax_e) = plt.subplots(1, 2, figsize=(12, 4.5))
    ax.plot(meas[:, 0], meas[:, 1], color="k", lw=1.5, label="measured")
    print("%-34s %s" % ("model", "RMS re-integration error over 10 s windows [m]"))
    for name, model in models.items():
        pred = reintegrate(model, log)
        err = np.hypot(*(pred - meas).T)
        print("%-34s %.3f" % (name, float(np.sqrt(np.mean(err ** 2)))))
        ax.plot(pred[:, 0], pred[:, 1], lw=1, label=name)
        ax_e.plot(log["t"], err, lw=1, label=name)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(fontsize=7)
    ax_e.set_xlabel("t [s]")
    ax_e.set_ylabel("position error of the re-integration [m]")
    ax_e.legend(fontsize=7)
    fig.suptitle("ICR calibration: measured vs re-integrated (10 s windows)")
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
