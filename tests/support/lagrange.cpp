// Compiled once (coopdyn_test_support): the nested autodiff of the kinetic
// energy is the costliest code of the tests to compile.
#include "support/lagrange.hpp"

namespace coopdyn_test {

coopdyn::Configuration lagrangeEquations(const coopdyn::Parameters& p, const coopdyn::Configuration& q,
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
