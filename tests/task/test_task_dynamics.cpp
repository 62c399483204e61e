// Dynamics along the task: torques, constraint forces, energy and power of
// TrajectoryT checked against the generic formulation (D^T (M q_ddot + C q_dot),
// eq. 3.8 and 3.13 with M, C, J) and finite differences (allocation:
// test_task_allocation.cpp).

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "coopdyn/coopdyn.hpp"
#include "support/random_model.hpp"
#include "support/tasks.hpp"
#include "support/tolerance.hpp"

using namespace coopdyn;

namespace {

using coopdyn_test::abreastTask;

struct Generic {
  Configuration q_dot, q_ddot, residual;  // residual = M q_ddot + C q_dot - Q(tau)
  WheelVector tau;
};

// The reference: q_ddot = D q_N_ddot + D_dot q_N_dot, tau = D^T (M q_ddot + C q_dot) + N f sign.
Generic genericProducts(const Parameters& p, const TrajectoryPoint& pt) {
  const FormationState& s = pt.state;
  Generic g;
  const KinematicMatrix D = kinematicMatrix(p, s.q);
  g.q_dot = D * s.qN_dot;
  g.q_ddot = D * s.qN_ddot + kinematicMatrixDerivative(p, s.q, s.qN_dot) * s.qN_dot;
  const Configuration Mq = massMatrix(p, s.q) * g.q_ddot + coriolisMatrix(p, s.q, g.q_dot) * g.q_dot;
  g.tau = D.transpose() * Mq + rollingResistanceTorque(p, s.qN_dot);
  g.residual = Mq - generalizedForces(p, s.qN_dot, pt.tau);
  return g;
}

}  // namespace

TEST_CASE("task torques equal the generic D^T (M q_ddot + C q_dot) plus rolling resistance", "[dynamics]") {
  coopdyn_test::RandomModel rnd;
  for (int trial = 0; trial < 10; ++trial) {
    const Parameters p = trial == 0 ? Parameters::defaults() : rnd.parameters();
    for (const Task& task : {Task::defaultTask(), abreastTask()}) {
      const Trajectory tr(p, task);
      for (double t = 0.0; t <= 20.0; t += 0.0731) {
        const TrajectoryPoint pt = tr.evaluate(t);
        const Generic g = genericProducts(p, pt);
        CHECK(coopdyn_test::relativeError(pt.tau, g.tau, 1e-3) < 1e-11);
        CHECK(coopdyn_test::relativeError(pt.q_dot, g.q_dot, 1e-3) < 1e-14);
        // torques(t), the integrator's entry point, against the generic product too.
        CHECK(coopdyn_test::relativeError(tr.torques(t), g.tau, 1e-3) < 1e-11);
      }
    }
  }
}

TEST_CASE("task lambda satisfies all nine equations M q_ddot + C q_dot = Q + J^T lambda", "[dynamics]") {
  const Parameters p = Parameters::defaults();
  for (const Task& task : {Task::defaultTask(), abreastTask()}) {
    const Trajectory tr(p, task);
    for (double t = 0.0; t <= 20.0; t += 0.0731) {
      const TrajectoryPoint pt = tr.evaluate(t);
      const Generic g = genericProducts(p, pt);
      const Configuration jl = constraintJacobian(p, pt.state.q).transpose() * pt.lambda;
      CHECK((g.residual - jl).cwiseAbs().maxCoeff() < 1e-10 * (1.0 + g.residual.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("task energy is eq. 3.8 and its rate is the power of the torques minus rolling resistance",
          "[dynamics]") {
  const Parameters p = Parameters::defaults();
  for (const Task& task : {Task::defaultTask(), abreastTask()}) {
    const Trajectory tr(p, task);
    const double h = 1e-5;
    for (double t = 0.011; t < 20.0; t += 0.0731) {
      const TrajectoryPoint pt = tr.evaluate(t);
      const double E = kineticEnergy(p, pt.state.q, pt.q_dot);
      CHECK(std::abs(pt.energy - E) < 1e-13 * (1.0 + E));
      // The power of the driving forces on the generalised velocities,
      // q_dot^T (Q(tau) - Q(0)) with q_dot = D q_N_dot (9), the torques from
      // the generic product.
      const Generic g = genericProducts(p, pt);
      const Configuration drive = generalizedForces(p, pt.state.qN_dot, g.tau) -
                                  generalizedForces(p, pt.state.qN_dot, WheelVector::Zero().eval());
      const double P = g.q_dot.dot(drive);
      CHECK(std::abs(pt.power - P) < 1e-11 * (1.0 + std::abs(P)));
      const double dE = (tr.evaluate(t + h).energy - tr.evaluate(t - h).energy) / (2 * h);
      const double net = pt.power + resistancePower(p, pt.state.qN_dot);
      CHECK(std::abs(dE - net) < 1e-7 * (1.0 + std::abs(net)));
    }
  }
}

