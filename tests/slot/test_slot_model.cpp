// Properties of the pin and slot's state (include/coopdyn/slot/): kinematics
// against the geometry, the round trip, the energy balance with the spring
// and damper, the regressor, the inertia and the skew property, full
// actuation on the pinned beam's perpendicular set, and the stiff limit, in
// which the slot's torques of rigid-beam motions approach the pinned beam's
// torque family.
#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "coopdyn/slot.hpp"
#include "pinned/pinned_reference.hpp"
#include "slot/slot_reference.hpp"
#include "support/autodiff.hpp"
#include "support/random_model.hpp"
#include "support/test_scalars.hpp"

using namespace coopdyn;
using coopdyn_slot_test::Config10;
using coopdyn_slot_test::kD;
using coopdyn_slot_test::rel;
using coopdyn_test::TimeAD;

namespace {

template <typename S>
double tolerance() {
  return std::is_same<S, double>::value ? 1e-11 : 1e-4;
}

struct SlotMotion {
  Parameters p;
  Config10 q;
  WheelVector u, a;
};

SlotMotion randomSlotMotion(coopdyn_test::RandomModel& rnd) {
  SlotMotion m;
  m.p = coopdyn_slot_test::randomSlotParameters(rnd);
  m.q = coopdyn_slot_test::randomSlotConfiguration(rnd, m.p);
  m.u = rnd.wheelSpeeds();
  m.a = rnd.wheelAccelerations();
  return m;
}

/// The state along the motion in TimeAD: its members' time derivatives.
slot::SlotStateT<TimeAD> alongMotion(const slot::SlotModelT<TimeAD>& model, const SlotMotion& m) {
  const Config10 qd = coopdyn_slot_test::slotVelocity(m.p, m.q, m.u);
  return model.at(coopdyn_test::alongTime<10>(m.q, qd), coopdyn_test::alongTime<4>(m.u, m.a));
}

}  // namespace

TEST_CASE("slot: traits and the sizes of the contract", "[slot][model]") {
  using Traits = ModelTraits<slot::SlotModel>;
  STATIC_REQUIRE(Traits::kNumCoordinates == 10);
  STATIC_REQUIRE(Traits::kNumDegreesOfFreedom == 4);
  STATIC_REQUIRE(Traits::kNumInternalForces == 0);
  STATIC_REQUIRE(Traits::kNumConstraints == 6);
  STATIC_REQUIRE(Traits::kNumDynamicParameters == 11);
  STATIC_REQUIRE(std::is_same<Traits::State, slot::SlotState>::value);
  STATIC_REQUIRE(std::is_same<Traits::Rebind<float>, slot::SlotModelT<float>>::value);
  CHECK(std::string(Traits::kName) == "slot");

  coopdyn_test::RandomModel rnd(1610);
  const SlotMotion m = randomSlotMotion(rnd);
  const slot::SlotModel model(m.p);
  const slot::SlotState st = model.at(m.q, m.u);
  CHECK(st.internalForceTorques().cols() == 0);
  CHECK(st.speedResidual().size() == 0);
  CHECK(st.accelerationResidual(m.a).size() == 0);
  CHECK(st.forwardSolution(m.a).internal_forces.size() == 0);
  CHECK(st.feasibleWheelSpeeds() == m.u);
  CHECK(st.feasibleAcceleration(m.a) == m.a);

  // Forces: names and values in one order.
  const slot::SlotForces F = st.forces(m.a);
  const auto names = slot::SlotForces::names();
  const Eigen::Matrix<double, slot::SlotForces::kSize, 1> v = F.values();
  REQUIRE(names.size() == static_cast<std::size_t>(slot::SlotForces::kSize));
  CHECK(std::string(names[0]) == "F1_x");
  CHECK(v(0) == F.F1(0));
  CHECK(std::string(names[4]) == "slot_force");
  CHECK(v(4) == F.slot_force);
  CHECK(std::string(names[14]) == "mu_22");
  CHECK(v(14) == F.mu(3));
  // theta reads the parameters.
  CHECK(model.theta()(slot::kThetaStiffness) == m.p.slot_stiffness);
  CHECK(model.theta()(slot::kThetaBeamMass) == m.p.m0);
  // A validated model rejects a negative stiffness.
  Parameters bad = m.p;
  bad.slot_stiffness = -1.0;
  CHECK_THROWS_AS(slot::SlotModel(bad), ParameterError);
}

TEMPLATE_TEST_CASE("slot: q_dot satisfies J q_dot = 0, q_ddot is its time derivative", "[slot][kinematics]",
                   COOPDYN_TEST_FLOATS) {
  using S = TestType;
  const double tol = tolerance<S>();
  coopdyn_test::RandomModel rnd(1611);
  double worst_velocity = 0, worst_residual = 0, worst_acceleration = 0, worst_difference = 0;
  for (int sample = 0; sample < coopdyn_test::kSamples; ++sample) {
    const SlotMotion m = randomSlotMotion(rnd);
    const slot::SlotModelT<S> model(m.p.cast<S>());
    const slot::SlotStateT<S> st = model.at(m.q.cast<S>(), m.u.cast<S>());
    const Config10 qd = coopdyn_slot_test::slotVelocity(m.p, m.q, m.u);
    const Config10 qdd = coopdyn_slot_test::slotAcceleration(m.p, m.q, m.u, m.a);
    worst_velocity = std::max(worst_velocity, rel(st.generalizedVelocity(), qd));
    worst_residual =
        std::max(worst_residual,
                 st.constraintResidual(st.generalizedVelocity()).template cast<double>().norm() / qd.norm());
    worst_acceleration = std::max(worst_acceleration, rel(st.generalizedAcceleration(m.a.cast<S>()), qdd));
    if (std::is_same<S, double>::value) {
      // Central differences of q_dot along the motion (step h: error O(h^2)).
      const double h = 1e-5;
      const slot::SlotModel md(m.p);
      const auto velocityAt = [&](double t) {
        const Config10 q = m.q + t * qd + 0.5 * t * t * qdd;
        const WheelVector u = m.u + t * m.a;
        return Config10(md.at(q, u).generalizedVelocity());
      };
      worst_difference =
          std::max(worst_difference, rel(Config10((velocityAt(h) - velocityAt(-h)) / (2 * h)), qdd));
    }
  }
  WARN("slot kinematics (max relative): q_dot " << worst_velocity << ", J q_dot / |q_dot| " << worst_residual
                                                << ", q_ddot vs autodiff " << worst_acceleration
                                                << ", q_ddot vs central differences " << worst_difference);
  CHECK(worst_velocity <= tol);
  CHECK(worst_residual <= tol);
  CHECK(worst_acceleration <= tol);
  CHECK(worst_difference <= 1e-6);
}

TEST_CASE("slot: J has rank 6, J D_s = 0, and a velocity off the constraints is seen", "[slot][kinematics]") {
  coopdyn_test::RandomModel rnd(1612);
  for (int sample = 0; sample < 100; ++sample) {
    const SlotMotion m = randomSlotMotion(rnd);
    const slot::SlotModel model(m.p);
    const slot::SlotState st = model.at(m.q, m.u);
    Eigen::Matrix<double, 6, 10> J;
    for (int k = 0; k < 10; ++k) J.col(k) = st.constraintResidual(Config10::Unit(k));
    const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 10>> svd(J);
    CHECK(svd.singularValues()(5) > 1e-3 * svd.singularValues()(0));
    CHECK((J * coopdyn_slot_test::slotVelocityMatrix(m.p, m.q)).norm() <= 1e-12 * J.norm());
    // Negative control: the slot sliding 0.1 m/s faster than the wheels allow
    // moves each end by 0.05 m/s along the beam (two rows of 0.05 e(phi)).
    Config10 wrong = st.generalizedVelocity();
    wrong(kD) += 0.1;
    CHECK(st.constraintResidual(wrong).norm() == Approx(0.1 / std::sqrt(2.0)).epsilon(1e-9));
  }
}

TEMPLATE_TEST_CASE("slot: forward dynamics inverts inverse dynamics", "[slot][forward]",
                   COOPDYN_TEST_FLOATS) {
  using S = TestType;
  coopdyn_test::RandomModel rnd(1613);
  const double tol = std::is_same<S, double>::value ? 1e-10 : 1e-3;
  double worst = 0, worst_torque = 0;
  for (int sample = 0; sample < coopdyn_test::kSamples; ++sample) {
    SlotMotion m = randomSlotMotion(rnd);
    if (sample % 4 ==
        0) {  // on the pinned beam's perpendicular set, where the slot is fully actuated as well
      m.q(kBeta1) = m.q(kPhi) + M_PI / 2;
      m.q(kBeta2) = m.q(kPhi) - M_PI / 2;
    }
    const slot::SlotModelT<S> model(m.p.cast<S>());
    const slot::SlotStateT<S> st = model.at(m.q.cast<S>(), m.u.cast<S>());
    typename slot::SlotStateT<S>::Options options;
    options.resistance_width = S(sample % 2 == 0 ? 0.0 : 0.05);
    const WheelVectorT<S> tau = st.inverseDynamics(m.a.cast<S>(), options);
    worst = std::max(worst, rel(st.forwardDynamics(tau, options), m.a));
    const WheelVector tau_raw = rnd.torques();
    worst_torque =
        std::max(worst_torque,
                 rel(st.inverseDynamics(st.forwardDynamics(tau_raw.cast<S>(), options), options), tau_raw));
  }
  WARN("slot forward(inverse) max relative " << worst << ", inverse(forward) " << worst_torque);
  CHECK(worst <= tol);
  CHECK(worst_torque <= tol);
}

TEMPLATE_TEST_CASE("slot: dE/dt + spring power + damper power = torque power - resistance power",
                   "[slot][energy]", COOPDYN_TEST_FLOATS) {
  using S = TestType;
  const double tol = tolerance<S>();
  coopdyn_test::RandomModel rnd(1614);
  double worst_energy = 0, worst_rate = 0, worst_balance = 0;
  for (int sample = 0; sample < coopdyn_test::kSamples; ++sample) {
    const SlotMotion m = randomSlotMotion(rnd);
    const slot::SlotModelT<S> model(m.p.cast<S>());
    const slot::SlotStateT<S> st = model.at(m.q.cast<S>(), m.u.cast<S>());
    const Config10 qd = coopdyn_slot_test::slotVelocity(m.p, m.q, m.u);
    const double E_reference = coopdyn_slot_test::kineticEnergy(m.p, m.q, qd);
    worst_energy = std::max(worst_energy, std::abs(double(st.kineticEnergy()) - E_reference) / E_reference);

    // dE/dt and dV/dt by automatic differentiation along the motion.
    const slot::SlotModelT<TimeAD> model_t = slot::SlotModel(m.p).template cast<TimeAD>();
    const slot::SlotStateT<TimeAD> st_t = alongMotion(model_t, m);
    const double E_dot = st_t.kineticEnergy().derivatives()(0);
    const double V_dot = st_t.springEnergy().derivatives()(0);
    const double scale = std::abs(E_dot) + m.u.norm() * rnd.torques().norm() + 1e-12;
    worst_rate = std::max(worst_rate, std::abs(double(st.kineticEnergyRate(m.a.cast<S>())) - E_dot) / scale);

    const WheelVectorT<S> tau = st.inverseDynamics(m.a.cast<S>());
    const double d_dot = qd(kD);
    const double damper = m.p.slot_damping * d_dot * d_dot;
    const double resistance = double(st.resistanceTorque().dot(m.u.cast<S>()));
    const double balance = E_dot + V_dot + damper - (double(st.power(tau)) - resistance);
    // The contract's form: q_N_dot . elementTorques() = dV/dt + c d_dot^2.
    const double elements = double(st.elementTorques().dot(m.u.cast<S>()));
    worst_balance =
        std::max(worst_balance, std::abs(elements - V_dot - damper) /
                                    (std::abs(elements) + std::abs(double(st.power(tau))) + 1e-12));
    worst_balance =
        std::max(worst_balance, std::abs(balance) / (std::abs(double(st.power(tau))) + std::abs(E_dot) +
                                                     std::abs(V_dot) + damper + 1e-12));
  }
  WARN("slot energy (max relative): E vs bodies " << worst_energy << ", dE/dt " << worst_rate << ", balance "
                                                  << worst_balance);
  CHECK(worst_energy <= tol);
  CHECK(worst_rate <= tol);
  CHECK(worst_balance <= tol);
}

TEMPLATE_TEST_CASE("slot: Y theta = tau, and Y depends on the geometry only", "[slot][regressor]",
                   COOPDYN_TEST_FLOATS) {
  using S = TestType;
  const double tol = tolerance<S>();
  coopdyn_test::RandomModel rnd(1615);
  double worst = 0, worst_reference = 0, worst_other = 0, worst_coriolis = 0;
  for (int sample = 0; sample < coopdyn_test::kSamples; ++sample) {
    const SlotMotion m = randomSlotMotion(rnd);
    const slot::SlotModelT<S> model(m.p.cast<S>());
    const slot::SlotStateT<S> st = model.at(m.q.cast<S>(), m.u.cast<S>());
    typename slot::SlotStateT<S>::Options options;
    options.resistance_width = S(sample % 2 == 0 ? 0.0 : 0.05);
    const WheelVectorT<S> a = m.a.cast<S>();
    worst = std::max(worst, rel(st.regressor(a, options) * model.theta(), st.inverseDynamics(a, options)));

    // The Slotine-Li form: M_N a_r + C_N u_r + the spring, damper and resistance.
    const WheelVectorT<S> ur = rnd.wheelSpeeds().cast<S>(), ar = rnd.wheelAccelerations().cast<S>();
    const WheelVectorT<S> expected = st.massMatrix() * ar + st.coriolisMatrix() * ur +
                                     (st.bias() - st.coriolisMatrix() * m.u.cast<S>()) +
                                     st.resistanceTorque(options);
    worst_reference =
        std::max(worst_reference, rel(st.referenceRegressor(ur, ar, options) * model.theta(), expected));
    // C_N u is the velocity part of Lagrange's bias, D_s^T (M D_s_dot + C D_s) u.
    const WheelVector spring = coopdyn_slot_test::slotForce(m.p, m.q, m.u) *
                               coopdyn_slot_test::slotVelocityMatrix(m.p, m.q).row(kD).transpose();
    worst_coriolis =
        std::max(worst_coriolis, rel(st.coriolisMatrix() * m.u.cast<S>(),
                                     WheelVector(coopdyn_slot_test::referenceBias(m.p, m.q, m.u) - spring)));

    // Other bodies with the same r, l1 and l (all Y reads besides the motion;
    // their masses, inertias, l2, k, c and loads differ): the same Y with
    // their theta gives their torques.
    Parameters other = coopdyn_slot_test::randomSlotParameters(rnd);
    other.r = m.p.r;
    other.l1 = m.p.l1;
    other.l = m.p.l;
    const slot::SlotModelT<S> other_model(other.cast<S>());
    const WheelVectorT<S> tau_other =
        other_model.at(m.q.cast<S>(), m.u.cast<S>()).inverseDynamics(a, options);
    worst_other = std::max(worst_other, rel(st.regressor(a, options) * other_model.theta(), tau_other));
  }
  WARN("slot regressor (max relative): Y theta " << worst << ", reference form " << worst_reference
                                                 << ", other bodies " << worst_other << ", C_N u vs Lagrange "
                                                 << worst_coriolis);
  CHECK(worst <= tol);
  CHECK(worst_reference <= tol);
  CHECK(worst_other <= tol);
  CHECK(worst_coriolis <= tol);
}

TEST_CASE("slot: K is zero where robotDynamicForces() does not read it, so it is the dense product",
          "[slot][model]") {
  // inverseDynamics() forms K nu_dot + h by robotDynamicForces(), which reads K's speeds block and
  // yaw diagonal only (core/robot_dynamic_forces.hpp); its equality with the dense product, bit for
  // bit, holds when the rest of K is zero, also at the perpendicular configurations.
  coopdyn_test::RandomModel rnd(1630);
  for (int sample = 0; sample < coopdyn_test::kSamples; ++sample) {
    SlotMotion m = randomSlotMotion(rnd);
    if (sample % 4 == 0) m.q(kBeta1) = m.q(kPhi) + M_PI / 2;
    const slot::SlotModel model(m.p);
    const slot::SlotState st = model.at(m.q, m.u);
    const WheelMatrix& K = st.robotInertia();
    const int zeros[5][2] = {{0, 1}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (const auto& z : zeros) {
      CHECK(K(z[0], z[1]) == 0.0);
      CHECK(K(z[1], z[0]) == 0.0);
    }
    const WheelVector nu_dot = robotVelocities(m.p, m.a), h = robotVelocities(m.p, m.u);
    CHECK(robotDynamicForces(K, nu_dot, h) == WheelVector(K * nu_dot + h));
  }
}

TEST_CASE("slot: M_N is symmetric positive definite, bounded below, and M_N_dot - 2 C_N is skew",
          "[slot][inertia]") {
  coopdyn_test::RandomModel rnd(1616);
  double worst_skew = 0, worst_control = 0, worst_rate = 0;
  for (int sample = 0; sample < coopdyn_test::kSamples; ++sample) {
    SlotMotion m = randomSlotMotion(rnd);
    if (sample % 4 == 0) {
      m.q(kBeta1) = m.q(kPhi) + M_PI / 2;
      m.q(kBeta2) = m.q(kPhi) + M_PI / 2;
    }
    const slot::SlotModel model(m.p);
    const slot::SlotState st = model.at(m.q, m.u);
    const WheelMatrix MN = st.massMatrix();
    CHECK((MN - MN.transpose()).norm() <= 1e-15 * MN.norm());
    // K >= diag(translation, yaw, translation, yaw): the robots' own inertia
    // bounds M_N below at every q, the perpendicular set included.
    WheelMatrix K0 = WheelMatrix::Zero();
    K0.diagonal() << model.theta()(slot::kThetaTranslation), model.theta()(slot::kThetaYaw),
        model.theta()(slot::kThetaTranslation), model.theta()(slot::kThetaYaw);
    const WheelMatrix floor = wheelSpaceMatrix(m.p, K0);
    const Eigen::SelfAdjointEigenSolver<WheelMatrix> eig(MN - floor);
    CHECK(eig.eigenvalues()(0) >= -1e-12 * MN.norm());
    CHECK(Eigen::LLT<WheelMatrix>(MN).info() == Eigen::Success);

    // M_N_dot along the motion by automatic differentiation.
    const slot::SlotModelT<TimeAD> model_t = model.cast<TimeAD>();
    const WheelMatrix MN_dot = coopdyn_test::timeDerivative(alongMotion(model_t, m).massMatrix());
    const WheelMatrix C = st.coriolisMatrix();
    const WheelMatrix skew = MN_dot - 2 * C;
    const double scale = MN_dot.norm() + C.norm();
    worst_skew = std::max(worst_skew, (skew + skew.transpose()).norm() / scale);
    // Negative control: without the factor 2 the matrix is not skew.
    const WheelMatrix wrong = MN_dot - C;
    worst_control = std::max(worst_control, (wrong + wrong.transpose()).norm() / scale);
    // And M_N_dot against central differences of M_N.
    const Config10 qd = coopdyn_slot_test::slotVelocity(m.p, m.q, m.u);
    const double h = 1e-6;
    const WheelMatrix fd = (model.at(Config10(m.q + h * qd), m.u).massMatrix() -
                            model.at(Config10(m.q - h * qd), m.u).massMatrix()) /
                           (2 * h);
    // Relative to |M_N| |q_dot|, the scale of a rate of M_N (M_N_dot itself
    // may nearly vanish, and the differences carry eps |M_N| / h).
    worst_rate = std::max(worst_rate, (fd - MN_dot).norm() / (MN.norm() * qd.norm()));
  }
  WARN("slot skew property: |S + S^T| / scale max "
       << worst_skew << " (control without the factor 2: " << worst_control << "), M_N_dot vs differences "
       << worst_rate);
  CHECK(worst_skew <= 1e-13);
  CHECK(worst_rate <= 1e-8);
  CHECK(worst_control > 1e-3);
}

TEST_CASE("slot: the inertia grows like 1/d^2 as d -> 0, the singular set", "[slot][inertia]") {
  coopdyn_test::RandomModel rnd(1617);
  for (int sample = 0; sample < 50; ++sample) {
    SlotMotion m = randomSlotMotion(rnd);
    const slot::SlotModel model(m.p);
    const auto largest = [&](double d) {
      Config10 q = m.q;
      q(kD) = d;
      return Eigen::SelfAdjointEigenSolver<WheelMatrix>(model.at(q, m.u).massMatrix()).eigenvalues()(3);
    };
    // I0z phi_dot^2 / 2 with phi_dot = (v_1 s_1 - v_2 s_2) / d: order 2 in 1/d.
    const double ratio = largest(1e-4 * m.p.l) / largest(1e-5 * m.p.l);
    CHECK(ratio == Approx(1e-2).epsilon(1e-2));
  }
}

TEST_CASE("slot: as the stiffness grows, the torques of rigid-beam motions approach the pinned beam's family",
          "[slot][stiff]") {
  // A motion the pinned beam can make (its wheel speeds keep |A_1 A_2| = l
  // and its accelerations keep them so), evaluated on the slot with the
  // spring stretched by S0 / k, so the slot carries the force S0 at every
  // stiffness. The pinned beam's torques of the motion form the line
  // tau(s) = tau(0) + s w (pinned reference, Newton-Euler); the slot's
  // torques lie on it exactly at d = l and approach it like 1/k otherwise.
  coopdyn_test::RandomModel rnd(1618);
  double worst_exact = 0, worst_order = 1e9, best_order = 0;
  for (int sample = 0; sample < 200; ++sample) {
    const coopdyn_pinned_test::Motion pm = coopdyn_pinned_test::randomMotion(rnd);
    const WheelVector tau0 = coopdyn_pinned_test::newtonEuler(pm, 0.0).tau;
    const WheelVector w = coopdyn_pinned_test::newtonEuler(pm, 1.0, true).tau;
    const auto distance = [&](const WheelVector& tau) {
      const WheelVector r = tau - tau0;
      return (r - w * (w.dot(r) / w.squaredNorm())).norm() / tau0.norm();
    };
    Config10 q;
    q.head<9>() = pm.q;
    const auto slotTorques = [&](double k, double stretch) {
      Parameters p = pm.p;
      p.slot_stiffness = k;
      p.slot_damping = 50.0;  // d_dot = 0 on the motion: no damper force
      q(kD) = p.l + stretch;
      const slot::SlotModel model(p);
      return WheelVector(model.at(q, pm.u).inverseDynamics(pm.a));
    };
    worst_exact = std::max(worst_exact, distance(slotTorques(1e5, 0.0)));
    const double S0 = 20.0;  // N
    double previous = distance(slotTorques(1e5, S0 / 1e5));
    for (const double k : {1e6, 1e7, 1e8}) {
      const double current = distance(slotTorques(k, S0 / k));
      const double order = std::log10(previous / current);
      worst_order = std::min(worst_order, order);
      best_order = std::max(best_order, order);
      previous = current;
    }
  }
  WARN("slot stiff limit: distance from the pinned family at d = l "
       << worst_exact << "; order in 1/k between " << worst_order << " and " << best_order);
  CHECK(worst_exact <= 1e-12);
  CHECK(worst_order >= 0.9);
  CHECK(best_order <= 1.1);
}
