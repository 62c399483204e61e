"""The bindings compute what the C++ library computes.

Three checks, each independent of the binding code in a different way:
- bit for bit against tests/python/reference_values.cpp, a C++ program that calls the
  free functions on plain Eigen values (no numpy, no nanobind, no batching loop), so an
  argument passed in the wrong slot, a transposed output, a dropped width or a wrong
  allocation shows up as a difference;
- the batched path against the single-state path, bit for bit;
- inverse dynamics against a numpy formulation written from docs/model.md's closed forms
  (bench/numpy_reference.py), which shares no code with the library, to rounding.
"""

import subprocess
import sys

import numpy as np
import pytest

import coopdyn
from conftest import ROOT

sys.path.insert(0, str(ROOT / "bench"))
import numpy_reference  # noqa: E402

WIDTH = 0.01  # a non-zero width, so that a binding that drops it fails


def paper(model, q, v, a, tau):
    return {
        "D": model.kinematic_matrix(q),
        "q_dot": model.generalized_velocity(q, v),
        "M_N": model.M_N(q),
        "C_N": model.C_N(q, v),
        "bias": model.bias(q, v),
        "inverse_dynamics": model.inverse_dynamics(q, v, a),
        "forward_dynamics": model.forward_dynamics(q, v, tau),
        "constraint_forces": model.constraint_forces(q, v, a),
        "kinetic_energy": model.kinetic_energy(q, v),
        "kinetic_energy_rate": model.kinetic_energy_rate(q, v, a),
        "regressor": model.regressor(q, v, a),
    }


def pinned(model, q, v, a, tau):
    minimum = coopdyn.Allocation.minimum_torque()
    forces = model.forces(q, v, a, minimum)
    solution = model.forward_dynamics_solution(q, v, tau, stabilization=2.0)
    return {
        "speed_residual": model.speed_residual(q, v),
        "acceleration_residual": model.acceleration_residual(q, v, a),
        "feasible_wheel_speeds": model.feasible_wheel_speeds(q, v),
        "pinned_q_dot": model.generalized_velocity(q, v),
        "pinned_q_ddot": model.generalized_acceleration(q, v, a),
        "pinned_inverse_zero": model.inverse_dynamics(q, v, a),
        "pinned_inverse_minimum": model.inverse_dynamics(q, v, a, minimum),
        "per_newton": model.torque_family(q, v, a).per_newton,
        "forces": np.column_stack([forces.F1, forces.F2, forces.internal_force, forces.Fx, forces.Fy,
                                   forces.mu]) if np.ndim(forces.internal_force) else
        np.concatenate([forces.F1, forces.F2, [forces.internal_force], forces.Fx, forces.Fy, forces.mu]),
        "forward_solution": np.column_stack([solution.qN_ddot, solution.internal_force])
        if np.ndim(solution.internal_force) else np.concatenate([solution.qN_ddot, [solution.internal_force]]),
        "pinned_kinetic_energy": model.kinetic_energy(q, v),
    }


# (name, values per state) in the order reference_values.cpp writes them.
QUANTITIES = [("D", 36), ("q_dot", 9), ("M_N", 16), ("C_N", 16), ("bias", 4), ("inverse_dynamics", 4),
              ("forward_dynamics", 4), ("constraint_forces", 5), ("kinetic_energy", 1),
              ("kinetic_energy_rate", 1), ("regressor", 40), ("speed_residual", 1),
              ("acceleration_residual", 1), ("feasible_wheel_speeds", 4), ("pinned_q_dot", 9),
              ("pinned_q_ddot", 9), ("pinned_inverse_zero", 4), ("pinned_inverse_minimum", 4),
              ("per_newton", 4), ("forces", 15), ("forward_solution", 5), ("pinned_kinetic_energy", 1)]


def everything(q, v, a, tau):
    p = coopdyn.Parameters.defaults()
    out = paper(coopdyn.PaperModel(p, WIDTH), q, v, a, tau)
    out.update(pinned(coopdyn.PinnedModel(p, WIDTH), q, v, a, tau))
    return out


@pytest.fixture(scope="module")
def reference(states, reference_program):
    q, v, a, tau = states
    n = q.shape[0]
    inputs = np.concatenate([[float(n)], np.column_stack([q, v, a, tau]).ravel()])
    run = subprocess.run([str(reference_program), repr(WIDTH)], input=inputs.tobytes(), capture_output=True,
                         check=True)
    values = np.frombuffer(run.stdout, dtype=np.float64)
    assert values.size == n * sum(size for _, size in QUANTITIES)
    out, offset = {}, 0
    for name, size in QUANTITIES:
        out[name] = values[offset:offset + n * size].reshape(n, size)
        offset += n * size
    return out


def test_batched_values_equal_the_cpp_library_bit_for_bit(states, reference):
    batched = everything(*states)
    assert set(batched) == {name for name, _ in QUANTITIES}
    for name, expected in reference.items():
        got = np.asarray(batched[name]).reshape(expected.shape)
        np.testing.assert_array_equal(got, expected, err_msg=name)


def test_single_state_values_equal_the_cpp_library_bit_for_bit(states, reference):
    q, v, a, tau = states
    for i in range(0, q.shape[0], 16):
        single = everything(q[i], v[i], a[i], tau[i])
        for name, expected in reference.items():
            np.testing.assert_array_equal(np.asarray(single[name]).ravel(), expected[i], err_msg=f"{name}[{i}]")


def test_batched_equals_looped(states):
    q, v, a, tau = states
    batched = everything(q, v, a, tau)
    for i in range(q.shape[0]):
        single = everything(q[i], v[i], a[i], tau[i])
        for name, value in batched.items():
            np.testing.assert_array_equal(np.asarray(value)[i], single[name], err_msg=f"{name}[{i}]")


def test_one_row_batch_keeps_its_leading_axis(states):
    q, v, a, _ = states
    model = coopdyn.PaperModel(coopdyn.Parameters.defaults())
    assert model.inverse_dynamics(q[:1], v[:1], a[:1]).shape == (1, 4)
    assert model.M_N(q[:1]).shape == (1, 4, 4)
    assert model.kinetic_energy(q[:1], v[:1]).shape == (1,)
    assert model.inverse_dynamics(q[:0], v[:0], a[:0]).shape == (0, 4)


@pytest.mark.parametrize("width", [0.0, WIDTH])
def test_inverse_dynamics_agrees_with_numpy_closed_forms(states, width):
    q, v, a, _ = states
    p = coopdyn.Parameters.defaults()
    got = coopdyn.PaperModel(p, width).inverse_dynamics(q, v, a)
    expected = numpy_reference.inverse_dynamics(p, q, v, a, width)
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12)


def test_numpy_reference_can_fail(states):
    """Negative control: the numpy check sees a 1e-9 change of one parameter."""
    q, v, a, _ = states
    p = coopdyn.Parameters.defaults()
    other = coopdyn.Parameters.defaults()
    other.l2 *= 1 + 1e-9
    got = coopdyn.PaperModel(p).inverse_dynamics(q, v, a)
    assert not np.allclose(got, numpy_reference.inverse_dynamics(other, q, v, a), rtol=1e-12, atol=1e-12)


def test_paper_identities_hold_on_the_bound_functions(states):
    """M_N qN_ddot + bias + resistance = tau, forward inverts inverse, M_N symmetric."""
    q, v, a, _ = states
    p = coopdyn.Parameters.defaults()
    model = coopdyn.PaperModel(p)
    M = model.M_N(q)
    np.testing.assert_allclose(M, np.transpose(M, (0, 2, 1)), rtol=0, atol=1e-14)
    tau = model.inverse_dynamics(q, v, a)
    resistance = np.asarray(p.N) * np.asarray(p.f) * np.sign(v)
    np.testing.assert_allclose(np.einsum("nij,nj->ni", M, a) + model.bias(q, v) + resistance, tau,
                               rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(model.forward_dynamics(q, v, tau), a, rtol=1e-10, atol=1e-10)
    theta = model.dynamic_parameters()
    np.testing.assert_allclose(np.einsum("nij,j->ni", model.regressor(q, v, a), theta), tau, rtol=1e-12,
                               atol=1e-12)


def test_reference_comparison_can_fail(states, reference_program):
    """Negative control: the reference at width 0 differs from the bindings at WIDTH."""
    q, v, a, tau = states
    n = q.shape[0]
    inputs = np.concatenate([[float(n)], np.column_stack([q, v, a, tau]).ravel()])
    run = subprocess.run([str(reference_program), "0"], input=inputs.tobytes(), capture_output=True, check=True)
    values = np.frombuffer(run.stdout, dtype=np.float64)
    offset = n * sum(size for name, size in QUANTITIES[:5])
    at_zero = values[offset:offset + 4 * n].reshape(n, 4)
    got = coopdyn.PaperModel(coopdyn.Parameters.defaults(), WIDTH).inverse_dynamics(q, v, a)
    assert not np.array_equal(got, at_zero)
