#!/usr/bin/python3
"""Figures of `coopdyn track` runs: wheel-angle tracking errors, M's distance
from the reference path, and the parameter estimates theta_hat / theta.

Usage:
    /usr/bin/python3 apps/plot_tracking.py track.csv [more.csv ...] [-o tracking.png]

Each CSV is one run (e.g. one per controller: `coopdyn track --controller
computed-torque --out ct.csv`); runs are labelled by file name. The estimate
panel shows every run whose theta_hat changes (the adaptive one); a fixed
model's theta_hat is constant and is skipped. Needs numpy and matplotlib
(Debian's python3-matplotlib).
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

WHEELS = ["11", "21", "12", "22"]


def load(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    if data.size == 0:
        raise SystemExit(f"{path}: no rows")
    return data


def theta_names(data):
    return [n[len("theta_hat_"):] for n in data.dtype.names if n.startswith("theta_hat_")]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv", nargs="+", help="CSV files written by coopdyn track")
    parser.add_argument("-o", "--output", default="tracking.png", help="output image (PNG, PDF, SVG)")
    args = parser.parse_args()

    runs = [(os.path.splitext(os.path.basename(p))[0], load(p)) for p in args.csv]
    adaptive = [(label, d) for label, d in runs
                if any(np.ptp(d["theta_hat_" + n]) > 0 for n in theta_names(d))]

    fig, axes = plt.subplots(2, 2, figsize=(13, 8.5))
    ax_err, ax_pos, ax_path, ax_theta = axes[0, 0], axes[0, 1], axes[1, 0], axes[1, 1]

    for label, d in runs:
        t = d["t"]
        e = np.column_stack([d["alpha_" + w] - d["alpha_" + w + "_ref"] for w in WHEELS])
        worst = np.max(np.abs(e), axis=1)
        half = t >= 0.5 * t[-1]
        rms = np.sqrt(np.mean(e[half] ** 2))
        ax_err.semilogy(t, np.maximum(worst, 1e-12), label=f"{label} (RMS 2nd half {rms:.2g} rad)")
        dist = np.hypot(d["x_M"] - d["x_M_ref"], d["y_M"] - d["y_M_ref"])
        ax_pos.plot(t, 100 * dist, label=f"{label} (end {100 * dist[-1]:.2f} cm)")
        ax_path.plot(d["x_M"], d["y_M"], label=label)
    d0 = runs[0][1]
    ax_path.plot(d0["x_M_ref"], d0["y_M_ref"], "k--", linewidth=1, label="reference")

    ax_err.axhline(1e-3, color="grey", linestyle=":", linewidth=1)
    ax_err.set_xlabel("t (s)")
    ax_err.set_ylabel("max over wheels |alpha_ij - alpha_ij_ref| (rad)")
    ax_err.set_title("wheel-angle tracking error")
    ax_err.legend(fontsize=8)

    ax_pos.set_xlabel("t (s)")
    ax_pos.set_ylabel("|M - M_ref| (cm)")
    ax_pos.set_title("M's distance from the reference (non-holonomic: not corrected)")
    ax_pos.legend(fontsize=8)

    ax_path.set_xlabel("x_M (m)")
    ax_path.set_ylabel("y_M (m)")
    ax_path.set_aspect("equal", adjustable="datalim")
    ax_path.set_title("path of M")
    ax_path.legend(fontsize=8)

    if adaptive:
        for label, d in adaptive:
            for n in theta_names(d):
                truth = d["theta_" + n]
                ratio = d["theta_hat_" + n] / np.where(truth != 0, truth, 1.0)
                ax_theta.plot(d["t"], ratio, label=n if len(adaptive) == 1 else f"{label}: {n}")
        ax_theta.axhline(1.0, color="k", linewidth=0.8)
        ax_theta.set_ylabel("theta_hat / theta")
        ax_theta.set_title("parameter estimates (adaptive Slotine-Li)")
        ax_theta.legend(fontsize=7, ncol=2)
    else:
        ax_theta.text(0.5, 0.5, "no adaptive run", ha="center", va="center", transform=ax_theta.transAxes)
    ax_theta.set_xlabel("t (s)")

    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
