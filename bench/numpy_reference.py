"""The paper's inverse dynamics written in numpy from docs/model.md's closed forms.

What a Python user would write without coopdyn: vectorised over n states, the
4x4 K(q) and C_nu(q, nu) of docs/model.md ("Projected dynamics in closed
form") built as (n, 4, 4) arrays, then

    tau = T^T (K T q_N_ddot + C_nu T q_N_dot) + N f sign(q_N_dot)     (eq. 4.4)

It shares no code with the C++ library, so bench/bench_python.py times it
against the bindings and tests/python/test_agreement.py uses it as an
independent check of their values (to rounding, not bit for bit).
"""

import numpy as np

PHI, BETA1, BETA2 = 2, 3, 6  # indices into q (docs/model.md, "Coordinates")


def robot_velocities(p, qN_dot):
    """nu = T q_N_dot: [v_1, omega_1, v_2, omega_2] (n, 4)."""
    rho, kappa = p.r / 2, p.r / (2 * p.l1)
    w = np.asarray(qN_dot)
    return np.stack([rho * (w[:, 0] + w[:, 1]), kappa * (w[:, 0] - w[:, 1]),
                     rho * (w[:, 2] + w[:, 3]), kappa * (w[:, 2] - w[:, 3])], axis=1)


def wheel_forces(p, f):
    """T^T f (n, 4): wheel torques of robot-space forces [F_1, Gamma_1, F_2, Gamma_2]."""
    rho, kappa = p.r / 2, p.r / (2 * p.l1)
    return np.stack([rho * f[:, 0] + kappa * f[:, 1], rho * f[:, 0] - kappa * f[:, 1],
                     rho * f[:, 2] + kappa * f[:, 3], rho * f[:, 2] - kappa * f[:, 3]], axis=1)


def inertia_and_coriolis(p, q, nu):
    """K(q) and C_nu(q, nu), each (n, 4, 4), as docs/model.md writes them."""
    q = np.asarray(q)
    g1 = q[:, PHI] - q[:, BETA1]
    g2 = q[:, PHI] - q[:, BETA2]
    delta = q[:, BETA1] - q[:, BETA2]
    mu = p.m1 * p.l2
    m_h = (p.m0 / 2 + p.m1 + 2 * p.m11) / 2
    s = 2 * p.Iz11 / p.r**2
    J_b = p.I0z / 4 + p.l**2 * (p.m1 / 8 + p.m11 / 4)
    J_h = mu * p.l2 + 2 * p.m11 * p.l1**2 + p.Iz1 + 2 * p.Ix11 + s * p.l1**2
    a, b = mu * p.l / 2 * np.sin(g1), mu * p.l / 2 * np.sin(g2)
    a_c, b_c = mu * p.l / 2 * np.cos(g1), mu * p.l / 2 * np.cos(g2)
    sD, cD = np.sin(delta), np.cos(delta)
    n = q.shape[0]
    K = np.zeros((n, 4, 4))
    K[:, 0, 0] = K[:, 2, 2] = m_h + s
    K[:, 0, 2] = K[:, 2, 0] = m_h * cD
    K[:, 0, 3] = K[:, 3, 0] = -mu * sD / 2
    K[:, 1, 2] = K[:, 2, 1] = mu * sD / 2
    K[:, 1, 1] = J_b + J_h - a_c
    K[:, 3, 3] = J_b + J_h + b_c
    K[:, 1, 3] = K[:, 3, 1] = J_b + (b_c - a_c) / 2
    w1, w2 = nu[:, 1], nu[:, 3]
    C = np.zeros((n, 4, 4))
    C[:, 0, 1] = mu * w1 / 2
    C[:, 0, 2] = m_h * sD * w2
    C[:, 0, 3] = mu * w2 * cD / 2
    C[:, 1, 0] = -mu * w1 / 2
    C[:, 1, 1] = -a * (w1 - w2) / 4
    C[:, 1, 2] = -mu * w2 * cD / 2
    C[:, 1, 3] = a * (w1 + w2) / 4 + b * w2 / 2
    C[:, 2, 0] = -m_h * sD * w1
    C[:, 2, 1] = mu * w1 * cD / 2
    C[:, 2, 3] = mu * w2 / 2
    C[:, 3, 0] = -mu * w1 * cD / 2
    C[:, 3, 1] = -a * w1 / 2 - b * (w1 + w2) / 4
    C[:, 3, 2] = -mu * w2 / 2
    C[:, 3, 3] = -b * (w1 - w2) / 4
    return K, C


def inverse_dynamics(p, q, qN_dot, qN_ddot, width=0.0):
    """tau (n, 4) of eq. 4.4 for n states: q (n, 9), q_N_dot, q_N_ddot (n, 4)."""
    qN_dot = np.asarray(qN_dot)
    nu = robot_velocities(p, qN_dot)
    nu_dot = robot_velocities(p, qN_ddot)
    K, C = inertia_and_coriolis(p, q, nu)
    f = np.einsum("nij,nj->ni", K, nu_dot) + np.einsum("nij,nj->ni", C, nu)
    direction = np.tanh(qN_dot / width) if width > 0 else np.sign(qN_dot)
    return wheel_forces(p, f) + np.asarray(p.N) * np.asarray(p.f) * direction
