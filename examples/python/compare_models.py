#!/usr/bin/env python3
"""The paper's model against the pinned beam on the default task: the wheel torques each
needs for the same motion, and the friction each wheel must find under the pinned beam.

    python examples/python/compare_models.py --out compare_models.png

The default task is a tandem run, which the pinned beam can follow too (the robots'
speeds along the beam agree), so both models' inverse dynamics apply to the same
(q, q_N_dot, q_N_ddot). The paper ties the beam's angle to the robots' mean heading
(a moment a pin cannot carry); the pinned beam lets it turn freely, and its torques
depend on how the internal force along the beam is allocated.
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import coopdyn  # noqa: E402

WHEELS = ["11", "21", "12", "22"]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="compare_models.png", help="PNG file to write")
    parser.add_argument("--rate", type=float, default=100.0, help="samples per second")
    args = parser.parse_args(argv)

    p = coopdyn.Parameters.defaults()
    trajectory = coopdyn.Trajectory(p, coopdyn.Task.default())
    s = trajectory.evaluate(trajectory.sample_times(args.rate))
    paper = coopdyn.PaperModel(p)
    pinned = coopdyn.PinnedModel(p)

    # One call per model for the whole run.
    feasible = np.abs(pinned.speed_residual(s.q, s.qN_dot)).max()
    tau_paper = paper.inverse_dynamics(s.q, s.qN_dot, s.qN_ddot)
    tau_pinned = pinned.inverse_dynamics(s.q, s.qN_dot, s.qN_ddot)
    tau_least = pinned.inverse_dynamics(s.q, s.qN_dot, s.qN_ddot, coopdyn.Allocation.minimum_torque())
    forces = pinned.forces(s.q, s.qN_dot, s.qN_ddot)

    print(f"pinned-beam speed residual along the task: {feasible:.2e} m/s (feasible)")
    print(f"largest |tau_paper - tau_pinned|: {np.abs(tau_paper - tau_pinned).max():.4f} N m "
          f"(peak |tau_paper| {np.abs(tau_paper).max():.4f} N m)")
    print(f"largest friction demand under the pinned beam: {forces.mu.max():.4f}")

    fig, axes = plt.subplots(3, 1, figsize=(10, 10), sharex=True)
    for k, wheel in enumerate(WHEELS):
        line, = axes[0].plot(s.t, tau_paper[:, k], label=f"paper, tau_{wheel}")
        axes[0].plot(s.t, tau_pinned[:, k], "--", color=line.get_color(), label=f"pinned, tau_{wheel}")
        axes[1].plot(s.t, tau_pinned[:, k] - tau_paper[:, k], color=line.get_color(), label=f"wheel {wheel}")
        axes[1].plot(s.t, tau_least[:, k] - tau_paper[:, k], ":", color=line.get_color())
        axes[2].plot(s.t, forces.mu[:, k], color=line.get_color(), label=f"wheel {wheel}")
    axes[0].set(ylabel="torque [N m]", title="wheel torques: the paper's model (solid), pinned beam (dashed)")
    axes[1].set(ylabel="pinned - paper [N m]",
                title="difference (solid: zero internal force, dotted: least-torque allocation)")
    axes[2].set(xlabel="t [s]", ylabel="mu_ij", title="friction demand under the pinned beam")
    for ax in axes:
        ax.legend(loc="best", fontsize=7, ncol=2)
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    plt.close(fig)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
