#!/usr/bin/env python3
"""Fig. 6 of the paper from Python: the default task's formation along its path and the
four wheel torques (eq. 4.4), computed by coopdyn, drawn with matplotlib.

    python examples/python/fig6.py --out fig6.png

The drawing is apps/plot_figures.py's figure6(), the one the command line's figures use;
here it gets its columns from coopdyn.Trajectory instead of a CSV.
"""

import argparse
import pathlib
import sys

import numpy as np

import coopdyn

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "apps"))
import plot_figures  # noqa: E402  (sets the Agg backend)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="fig6.png", help="PNG file to write")
    parser.add_argument("--rate", type=float, default=100.0, help="samples per second")
    args = parser.parse_args(argv)

    p = coopdyn.Parameters.defaults()
    trajectory = coopdyn.Trajectory(p, coopdyn.Task.default())
    s = trajectory.evaluate(trajectory.sample_times(args.rate))

    # The columns of `coopdyn inverse` that figure6() reads.
    columns = {"t": s.t, "x_M": s.q[:, 0], "y_M": s.q[:, 1], "phi": s.q[:, 2], "beta_1": s.q[:, 3],
               "beta_2": s.q[:, 6]}
    for k, wheel in enumerate(["11", "21", "12", "22"]):
        columns["tau_" + wheel] = s.tau[:, k]
    geometry = {"l": p.l, "l1": p.l1, "r": p.r, "l2": p.l2}
    plot_figures.figure6(columns, geometry, args.out)
    peak = np.abs(s.tau).max(axis=0)
    print(f"wrote {args.out}: peak torques {peak.round(3)} N m (wheels 11, 21, 12, 22)")


if __name__ == "__main__":
    main()
