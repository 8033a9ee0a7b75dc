#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Sweep two HBZ gains (gamma, zeta) on the Summit XL's 160 m field course at a
commanded speed and draw the mean cross-track error as a heat map (runs that
did not finish are hatched). The runs execute in C++ in parallel
(pathctl.sim.run_many).

    PYTHONPATH=build/gcc-release/python python3 examples/python/gain_sweep.py [--speed 2.0] [--out gain_sweep.png]
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import pathctl as pc  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--speed", type=float, default=2.0, help="commanded speed [m/s]")
    ap.add_argument("--out", default="gain_sweep.png", help="picture to write")
    a = ap.parse_args()

    sc = pc.sim.scenarios.summit_field()
    gammas = np.geomspace(1.0, 32.0, 6)
    zetas = np.geomspace(5.0, 80.0, 6)
    laws = [pc.Hbz(sc.nominal, v_max=a.speed, gains={"gamma": g, "zeta": z}) for z in zetas for g in gammas]
    runs = pc.sim.run_many(laws, sc)
    err = np.array([r.metrics.mean_abs_error for r in runs]).reshape(len(zetas), len(gammas))
    done = np.array([r.metrics.completed for r in runs]).reshape(len(zetas), len(gammas))

    print("HBZ on %s at %.1f m/s: mean |e| [m] (x: not completed)" % (sc.name, a.speed))
    print("zeta \\ gamma " + " ".join("%7.2f" % g for g in gammas))
    for i, z in enumerate(zetas):
        print("%12.2f " % z + " ".join("%7.3f" % e if d else "%7s" % "x" for e, d in zip(err[i], done[i])))
    best = np.unravel_index(np.argmin(np.where(done, err, np.inf)), err.shape)
    print("best completed: gamma %.2f, zeta %.2f, mean |e| %.3f m" % (gammas[best[1]], zetas[best[0]], err[best]))

    fig, ax = plt.subplots(figsize=(6.5, 5))
    im = ax.pcolormesh(np.arange(len(gammas) + 1), np.arange(len(zetas) + 1), np.where(done, err, np.nan),
                       cmap="viridis", shading="flat")
    for i in range(len(zetas)):
        for j in range(len(gammas)):
            if not done[i, j]:
                ax.add_patch(plt.Rectangle((j, i), 1, 1, fill=False, hatch="xx", color="0.5"))
            else:
                ax.text(j + 0.5, i + 0.5, "%.3f" % err[i, j], ha="center", va="center", fontsize=7, color="w")
    ax.set_xticks(np.arange(len(gammas)) + 0.5, ["%.1f" % g for g in gammas])
    ax.set_yticks(np.arange(len(zetas)) + 0.5, ["%.1f" % z for z in zetas])
    ax.set_xlabel("gamma [1/s]")
    ax.set_ylabel("zeta [1/s]")
    fig.colorbar(im, label="mean |e| [m]")
    ax.set_title("HBZ, %s, %.1f m/s" % (sc.name, a.speed))
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
