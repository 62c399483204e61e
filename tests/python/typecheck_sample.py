"""Checked by mypy in test_api.py against the installed stubs: every line must pass."""

import numpy as np

import coopdyn

p = coopdyn.Parameters(m0=12.0, f=[0.001] * 4)
model = coopdyn.PaperModel(p, width=0.01)
tau = model.inverse_dynamics(np.zeros(9), [4.0] * 4, np.ones(4))
M = model.M_N(np.zeros((3, 9)))
pinned = coopdyn.PinnedModel(p)
forces = pinned.forces(np.zeros(9), np.ones(4), np.ones(4), coopdyn.Allocation.minimum_torque())
trajectory = coopdyn.Trajectory(p, coopdyn.Task.default(), 0.01)
samples = trajectory.evaluate(trajectory.sample_times(10.0))
run = coopdyn.simulate(p, trajectory, samples.t, options=coopdyn.IntegratorOptions(relative_tolerance=1e-10))
steps: int = run.statistics.steps
try:
    p.validate()
except coopdyn.ParameterError as error:
    field: str = error.field
except coopdyn.IntegratorError as error:
    name: str = error.flag_name
