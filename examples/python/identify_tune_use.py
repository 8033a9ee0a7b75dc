#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""From a calibration drive to tuned gains in a control loop: identify the ICR
parameters of a skid-steered robot from a (simulated) log, describe the robot
in a JSON file, tune the laws for it (pathctl.tune_robot), read the best
law's exported parameters back and drive it cycle by cycle as firmware would,
on the true (simulated) robot. Prints the fitted parameters, the ranking, the
C++ snippet and the closed-loop error.

    PYTHONPATH=build/gcc-release/python python3 examples/python/identify_tune_use.py [--budget 40] [--out dir]
"""
import argparse
import json
import os

import numpy as np

import pathctl as pc
from pathctl import tune_robot


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--budget", type=int, default=40, help="tuner evaluations per law")
    ap.add_argument("--out", default="identify_tune_use", help="output directory")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)

    # 1. Identify: the documented manoeuvre on the true robot (Summit XL on grass), then the fit.
    truth = pc.presets.summit_xl(pc.IcrParams.grass())
    fit = pc.fit_icr(pc.simulated_calibration_log(truth, minutes=3.0))
    p = fit.params
    print("1. fitted ICR: x_icr %.3f, y_icr_l %.3f, y_icr_r %.3f, alpha_l %.3f, alpha_r %.3f (well determined: %s)"
          % (p.x_icr, p.y_icr_l, p.y_icr_r, p.alpha_l, p.alpha_r, fit.well_determined))

    # 2. Describe the robot: the fitted parameters, the spec sheet's limits, the measured lag and delay.
    robot = {"name": "my_summit", "model": "skid_steer", "params": {k: getattr(p, k) for k in p.field_names},
             "limits": {"max_tread_speed": 3.0, "max_accel": 4.0},
             "plant": {"tau": [0.15, 0.15], "delay_periods": 1}, "rate_hz": 50, "max_omega": 1.5,
             "footprint": {"length": 0.7, "width": 0.6}}
    robot_file = os.path.join(a.out, "robot.json")
    with open(robot_file, "w") as f:
        json.dump(robot, f, indent=2)
    print("2. robot file:", robot_file)

    # 3. Tune every law for it (tuning paths disjoint from the evaluation paths), rank, export.
    print("3. tuning")
    tuned = os.path.join(a.out, "tuned")
    rc = tune_robot.main([robot_file, "--laws", "hbz,slpinl,pure_pursuit", "--budget", str(a.budget),
                          "--speeds", "1.0", "--out", tuned])
    if rc:
        return rc
    best = json.load(open(os.path.join(tuned, "ranking.json")))[0]["key"]
    print("C++ snippet of the best law (%s.hpp):" % best)
    print(open(os.path.join(tuned, best + ".hpp")).read())

    # 4. Use: read the exported parameters back (validated) and drive the true robot, one call per cycle.
    family, _, params = tune_robot.load_params(os.path.join(tuned, best + ".json"))
    nominal = pc.SkidSteer(p, pc.SkidSteer.Limits(max_tread_speed=3.0, max_accel=4.0))
    law = pc.make_controller(family, nominal, params)
    path = pc.shapes.oval(10.0, 3.0)
    plant = pc.plant(truth, start=(0.0, 0.2, 0.0), dt=0.02, tau=[0.15, 0.15], delay_periods=1)
    state = law.State()
    errors = []
    for _ in range(5000):
        out = law(plant.observe(), path, state)          # the controller's one call per cycle
        if out.status == pc.Status.goal_reached:
            break
        errors.append(abs(out.diag.y_e))
        plant.step(out.command)                          # "send to the actuators"
    print("4. %s with the exported gains on a %.1f m oval: %s after %.1f s, mean |y_e| %.3f m, max %.3f m"
          % (family, path.length, pc.status_name(out.status), plant.time, float(np.mean(errors)),
             float(np.max(errors))))
    return 0 if out.status == pc.Status.goal_reached else 1


if __name__ == "__main__":
    raise SystemExit(main())
