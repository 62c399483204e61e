#pragma once
// The left-hand side of Lagrange's equations of eq. 3.8 by nested automatic
// differentiation of the kinetic energy itself (not of any closed form).

#include "coopdyn/core/generalized_dynamics.hpp"
#include "support/autodiff.hpp"

namespace coopdyn_test {

/// d/dt (dE/dq_dot) - dE/dq (9) of eq. 3.8 along (q, q_dot, q_ddot): the inner
/// derivative in time along (q + t q_dot, q_dot + t q_ddot), the outer one with
/// respect to q_dot; dE/dq by a gradient in q.
coopdyn::Configuration lagrangeEquations(const coopdyn::Parameters& p, const coopdyn::Configuration& q,
                                         const coopdyn::Configuration& qd, const coopdyn::Configuration& qdd);

}  // namespace coopdyn_test
