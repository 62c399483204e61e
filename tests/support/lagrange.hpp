#pragma once
// The left-hand side of Lagrange's equations of eq. 3.8 by nested automatic
// differentiation of the kinetic energy itself (not of any closed form).

#include "coopdyn/core/generalized_dynamics.hpp"
#include "support/autodiff.hpp"

namespace coopdyn_test {

/// d/dt (dE/dq_dot) - dE/dq (9) of eq. 3.8 along (q, q_dot, q_ddot): the inner
/// derivative in time along (q + t q_dot, q_dot + t q_ddot), the outer one with
/// respect to q_dot; dE/dq by a gradient in q.
inline coopdyn::Configuration lagrangeEquations(const coopdyn::Parameters& p, const coopdyn::Configuration& q,
                                                const coopdyn::Configuration& qd,
                                                const coopdyn::Configuration& qdd) {
  const Eigen::Matrix<TimeAD, 9, 1> q_t = alongTime<9>(q, qd);
  const Eigen::Matrix<TimeAD, 9, 1> qd_t = alongTime<9>(qd, qdd);
  Eigen::Matrix<NestedAD, 9, 1> q_n, qd_n;
  for (int i = 0; i < 9; ++i) {
    q_n(i) = NestedAD(q_t(i), Eigen::Matrix<TimeAD, 9, 1>::Zero());
    Eigen::Matrix<TimeAD, 9, 1> seed = Eigen::Matrix<TimeAD, 9, 1>::Zero();
    seed(i) = TimeAD(1.0, Eigen::Matrix<double, 1, 1>::Zero());
    qd_n(i) = NestedAD(qd_t(i), seed);
  }
  const NestedAD E = coopdyn::kineticEnergy(p.cast<NestedAD>(), q_n, qd_n);
  coopdyn::Configuration ddt_momentum;
  for (int i = 0; i < 9; ++i) ddt_momentum(i) = E.derivatives()(i).derivatives()(0);
  const Grad9AD Eq = coopdyn::kineticEnergy(p.cast<Grad9AD>(), independent9(q), constant9(qd));
  return ddt_momentum - Eq.derivatives();
}

}  // namespace coopdyn_test
