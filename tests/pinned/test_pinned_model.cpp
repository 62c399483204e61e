// The pinned model class (pinned/pinned_model.hpp): every quantity of one
// PinnedState against the independent reference of pinned_reference.hpp
// (the geometry's velocity map, eq. 3.8 by nested autodiff projected on the
// feasible velocities, Newton-Euler of the bodies as a dense solve), in
// double, float and an autodiff scalar; validation once, at construction;
// the free functions equal to the class.
#include <catch2/catch.hpp>
#include <cmath>
#include <type_traits>

#include "coopdyn/coopdyn.hpp"
#include "coopdyn/pinned.hpp"
#include "pinned/pinned_reference.hpp"
#include "support/autodiff.hpp"
#include "support/random_model.hpp"
#include "support/test_scalars.hpp"

using namespace coopdyn;
using namespace coopdyn_pinned_test;
using coopdyn_test::RandomModel;

namespace {

// Float inputs are the double ones rounded; a float result is compared with
// the double reference to float's own accuracy. Forward dynamics solves with
// K_v (condition up to about 1e4 over these parameters): float loses more.
template <typename S>
double tolerance(double doubleTol, double floatTol) {
  return std::is_same<S, double>::value ? doubleTol : floatTol;
}

// The worst relative error of each quantity over the samples.
struct Worst {
  double mass = 0, bias = 0, family = 0, direction = 0, torques = 0, forces = 0, forward = 0, internal = 0,
         energy = 0, power = 0, velocity = 0, acceleration = 0, residual = 0;
};

}  // namespace

TEMPLATE_TEST_CASE(
    "a PinnedState's M_N, bias, torques, forces, accelerations and energy equal the reference's",
    "[pinned][model]", COOPDYN_TEST_FLOATS) {
  using S = TestType;
  RandomModel rnd(951);
  Worst w;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Motion m = randomMotion(rnd);
    const double s = rnd.uniform(-100.0, 100.0);
    const pinned::PinnedModelT<S> model(m.p.cast<S>());
    const ConfigurationT<S> q = m.q.cast<S>();
    const WheelVectorT<S> u = m.u.cast<S>(), a = m.a.cast<S>();
    const pinned::PinnedStateT<S> st = model.at(q, u);
    REQUIRE(!st.perpendicular());

    // Lagrange: Z^T (M_N a + bias + R) = Z^T D_p^T (M q_ddot + C q_dot) + Z^T R = L.b on the
    // feasible directions Z, for M_N and bias separately and for the whole family.
    const ProjectedLagrange L = projectedLagrange(m);
    const Eigen::Vector4d R = coopdyn::rollingResistanceTorque(m.p, m.u);
    // M_N on the feasible speeds: Z^T M_N Z = Z^T D_p^T M D_p Z (eq. 3.8's M, the core's).
    const Eigen::MatrixXd Z = feasibleBasis(m.p, m.q);
    const Mat94 D = pinnedVelocityMatrix(m.p, m.q);
    const Eigen::MatrixXd MZ = Z.transpose() * st.massMatrix().template cast<double>() * Z;
    const Eigen::MatrixXd MZref = Z.transpose() * D.transpose() * coopdyn::massMatrix(m.p, m.q) * D * Z;
    w.mass = std::max(w.mass, (MZ - MZref).norm() / MZref.norm());
    // The bias on the feasible directions: Z^T bias = L.b - Z^T (M_N a + R), with Z^T M_N
    // checked above.
    const Eigen::VectorXd biasRef = L.b - L.A * ((st.massMatrix() * a).template cast<double>() + R);
    w.bias = std::max(
        w.bias, (L.A * st.bias().template cast<double>() - biasRef).norm() / (L.scale + biasRef.norm()));
    const pinned::TorqueFamilyT<S> f = st.torqueFamily(a);
    for (const double sk : {0.0, -37.0, 250.0}) {
      const Eigen::Vector4d tau = f.torques(S(sk)).template cast<double>();
      w.family = std::max(w.family, (L.A * tau - L.b).norm() / (L.scale + (L.A * tau).norm()));
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(L.A);
    const Eigen::Vector4d kernel = lu.kernel().col(0).normalized();
    const Eigen::Vector4d dir = st.internalForceTorque().template cast<double>().normalized();
    w.direction = std::max(w.direction, (dir - dir.dot(kernel) * kernel).norm());

    // Newton-Euler: torques and forces at internal force s.
    const NewtonEuler ne = newtonEuler(m, s);
    const auto prescribed = pinned::AllocationT<S>::prescribedInternalForce(S(s));
    w.torques = std::max(w.torques, rel(st.inverseDynamics(a, pinned::PinnedOptionsT<S>{{S(0)}, prescribed, S(0)}), ne.tau));
    w.torques = std::max(w.torques, rel(st.inverseDynamics(a), newtonEuler(m, 0.0).tau));
    const pinned::ForcesT<S> F = st.forces(a, S(s));
    Eigen::Matrix<double, 10, 1> lib, ref;
    lib << F.F1.template cast<double>(), F.F2.template cast<double>(), F.Fx.template cast<double>(),
        F.Fy.template cast<double>();
    ref << ne.F1, ne.F2, ne.Fx, ne.Fy;
    w.forces = std::max(w.forces, rel(lib, ref));

    // Forward dynamics under the reference's torques: the motion's accelerations and s.
    const pinned::ForwardSolutionT<S> fw = st.forwardSolution(ne.tau.cast<S>().eval());
    w.forward = std::max(w.forward, rel(fw.qN_ddot, m.a));
    w.forward = std::max(w.forward, rel(st.forwardDynamics(ne.tau.cast<S>().eval()), m.a));
    // s in torque: one newton needs only |w| of torque (test_pinned_forward.cpp).
    w.internal =
        std::max(w.internal, std::abs(double(fw.internal_forces(0)) - s) *
                                 st.internalForceTorque().template cast<double>().norm() / ne.tau.norm());

    // Energy (eq. 3.8 with the geometry's q_dot) and its rate (the reference torques' power).
    const double E = coopdyn::kineticEnergy(m.p, m.q, pinnedVelocity(m.p, m.q, m.u));
    w.energy = std::max(w.energy, std::abs(double(st.kineticEnergy()) - E) / E);
    const double power = (ne.tau - R).dot(m.u);
    const double powerScale = m.u.norm() * (ne.tau - R).norm();
    w.power = std::max(w.power, std::abs(double(st.kineticEnergyRate(a)) - power) / powerScale);

    // Kinematics: the geometry's q_dot and its time derivative; the residuals of a raw draw.
    w.velocity = std::max(w.velocity, rel(st.generalizedVelocity(), pinnedVelocity(m.p, m.q, m.u)));
    w.velocity = std::max(w.velocity, std::abs(double(st.beamRate()) - pinnedVelocity(m.p, m.q, m.u)(kPhi)) /
                                          (m.u.norm() * m.p.r / m.p.l));
    w.acceleration =
        std::max(w.acceleration, rel(st.generalizedAcceleration(a), pinnedAcceleration(m.p, m.q, m.u, m.a)));
    const WheelVector raw = rnd.wheelSpeeds(), rawA = rnd.wheelAccelerations();
    const Eigen::Vector4d nuRaw = coopdyn::robotVelocities(m.p, raw);
    const double speedScale = nuRaw.norm();
    const pinned::PinnedStateT<S> infeasible = model.at(q, raw.cast<S>().eval());
    w.residual = std::max(w.residual, std::abs(double(st.stretchRate())) / m.u.norm());
    w.residual =
        std::max(w.residual,
                 std::abs(double(infeasible.stretchRate()) - feasibilityRow(m.q).dot(nuRaw)) / speedScale);
    const double aScale =
        coopdyn::robotVelocities(m.p, m.a).norm() + std::abs(feasibilityBias(m.p, m.q, m.u));
    w.residual = std::max(w.residual, std::abs(double(st.accelerationResidual(a)(0))) / aScale);
    const double rawResidual =
        feasibilityRow(m.q).dot(coopdyn::robotVelocities(m.p, rawA)) - feasibilityBias(m.p, m.q, m.u);
    w.residual =
        std::max(w.residual, std::abs(double(st.accelerationResidual(rawA.cast<S>().eval())(0)) - rawResidual) /
                                 (coopdyn::robotVelocities(m.p, rawA).norm() + aScale));
    // The nearest feasible speeds are feasible, and feasible speeds stay.
    const WheelVectorT<S> projected = infeasible.feasibleWheelSpeeds();
    w.residual = std::max(w.residual, std::abs(double(model.at(q, projected).stretchRate())) / speedScale);
    w.residual = std::max(w.residual, rel(st.feasibleWheelSpeeds(), m.u));
  }
  INFO("M_N " << w.mass << ", bias " << w.bias << ", family " << w.family << ", direction " << w.direction
              << ", torques " << w.torques << ", forces " << w.forces << ", forward " << w.forward
              << ", internal force (in torque) " << w.internal << ", E " << w.energy << ", dE/dt " << w.power
              << ", q_dot " << w.velocity << ", q_ddot " << w.acceleration << ", residuals " << w.residual);
  const double tol = tolerance<S>(1e-12, 1e-4);
  CHECK(w.mass < tol);
  CHECK(w.bias < tol);
  CHECK(w.family < tol);
  CHECK(w.direction < tol);
  CHECK(w.torques < tol);
  CHECK(w.forces < tol);
  CHECK(w.forward < tolerance<S>(1e-11, 1e-4));
  CHECK(w.internal < tolerance<S>(1e-11, 1e-4));
  CHECK(w.energy < tol);
  CHECK(w.power < tol);
  CHECK(w.velocity < tol);
  CHECK(w.acceleration < tol);
  CHECK(w.residual < tol);
}

TEST_CASE(
    "on the perpendicular set a PinnedState's torques are the unique Lagrange ones and forward gives s = 0",
    "[pinned][model]") {
  RandomModel rnd(952);
  double worstTau = 0.0, worstForward = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples / 10; ++k) {
    const Motion m = perpendicularMotion(rnd);
    const pinned::PinnedModel model(m.p);
    const pinned::PinnedState st = model.at(m.q, m.u);
    REQUIRE(st.perpendicular());
    REQUIRE(st.internalForceTorque().norm() < 1e-15);
    const ProjectedLagrange L = projectedLagrange(m, 1e-12);
    REQUIRE(L.A.rows() == 4);
    const Eigen::Vector4d tauL = L.A.fullPivLu().solve(L.b);
    // Every allocation gives the same torques; minimum torque picks s = 0.
    worstTau = std::max(worstTau, rel(st.inverseDynamics(m.a), tauL));
    worstTau = std::max(worstTau, rel(st.inverseDynamics(m.a, pinned::PinnedOptions{{0.0}, pinned::Allocation::minimumTorque(), 0.0}), tauL));
    worstTau = std::max(
        worstTau, rel(st.inverseDynamics(m.a, pinned::PinnedOptions{{0.0}, pinned::Allocation::prescribedInternalForce(50.0), 0.0}), tauL));
    const pinned::ForwardSolution fw = st.forwardSolution(tauL);
    REQUIRE(fw.perpendicular);
    REQUIRE(fw.internal_forces(0) == 0.0);
    worstForward = std::max(worstForward, rel(fw.qN_ddot, m.a));
  }
  INFO("torques " << worstTau << ", forward " << worstForward);
  CHECK(worstTau < 1e-12);
  CHECK(worstForward < 1e-11);
}

TEST_CASE("a PinnedState in an autodiff scalar has the reference's values and time derivatives",
          "[pinned][model]") {
  // Along a motion q(t) = q + t q_dot, u(t) = u + t a: the time derivative of
  // E through the class is the reference torques' power, that of q_dot the
  // geometry's q_ddot, and the values are those in double.
  RandomModel rnd(953);
  double worstValue = 0.0, worstRate = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples / 10; ++k) {
    const Motion m = randomMotion(rnd);
    const pinned::PinnedModelT<TimeAD> model = pinned::PinnedModel(m.p).cast<TimeAD>();
    const Configuration qd = pinnedVelocity(m.p, m.q, m.u);
    const ConfigurationT<TimeAD> qt = coopdyn_test::alongTime<9>(m.q, qd);
    const WheelVectorT<TimeAD> ut = coopdyn_test::alongTime<4>(m.u, m.a);
    const WheelVectorT<TimeAD> at = coopdyn_test::alongTime<4>(m.a, WheelVector::Zero().eval());
    const pinned::PinnedStateT<TimeAD> st = model.at(qt, ut);
    const NewtonEuler ne = newtonEuler(m, 0.0);
    const Eigen::Vector4d R = coopdyn::rollingResistanceTorque(m.p, m.u);
    const double power = (ne.tau - R).dot(m.u);
    worstRate = std::max(worstRate, std::abs(st.kineticEnergy().derivatives()(0) - power) /
                                        (m.u.norm() * (ne.tau - R).norm()));
    worstRate = std::max(worstRate, rel(coopdyn_test::timeDerivative(st.generalizedVelocity()),
                                        pinnedAcceleration(m.p, m.q, m.u, m.a)));
    // d/dt (g . nu) along a feasible motion is zero: the speed residual's rate.
    worstRate = std::max(worstRate, std::abs(st.stretchRate().derivatives()(0)) / m.u.norm());
    worstValue = std::max(worstValue, rel(coopdyn_test::valueOf(st.inverseDynamics(at)), ne.tau));
    const pinned::ForcesT<TimeAD> F = st.forces(at, TimeAD(0.0));
    Eigen::Matrix<double, 10, 1> lib, ref;
    lib << coopdyn_test::valueOf(F.F1), coopdyn_test::valueOf(F.F2), coopdyn_test::valueOf(F.Fx),
        coopdyn_test::valueOf(F.Fy);
    ref << ne.F1, ne.F2, ne.Fx, ne.Fy;
    worstValue = std::max(worstValue, rel(lib, ref));
    worstValue = std::max(worstValue,
                          rel(coopdyn_test::valueOf(st.forwardDynamics(ne.tau.cast<TimeAD>().eval())), m.a));
  }
  INFO("values " << worstValue << ", time derivatives " << worstRate);
  CHECK(worstValue < 1e-12);
  CHECK(worstRate < 1e-12);
}

TEST_CASE("a PinnedModel validates its parameters once, at construction", "[pinned][model]") {
  Parameters p = Parameters::defaults();
  CHECK_NOTHROW(pinned::PinnedModel(p));
  p.l = -1.0;
  CHECK_THROWS_AS(pinned::PinnedModel(p), ParameterError);
  CHECK_THROWS_WITH(pinned::PinnedModel(p), Catch::Contains("l"));
  CHECK_NOTHROW(pinned::PinnedModel::unchecked(p));
  const Parameters d = Parameters::defaults();
  const pinned::PinnedModel model(d);
  CHECK(model.parameters().m0 == d.m0);
  CHECK(model.inertias().beamTurn == d.I0z / (d.l * d.l));
  const pinned::PinnedModelT<float> f = model.cast<float>();
  CHECK(f.parameters().m0 == float(d.m0));
}

TEST_CASE("K nu_dot + h from K's nonzero entries is the dense product, to the last bit", "[pinned][model]") {
  // robotDynamicForces() reads K where robotInertia() can be nonzero and
  // keeps the order of the dense product's other terms, so the torques of
  // inverseDynamics() are those of K nu_dot + h (the CLI's CSV is byte-equal).
  RandomModel rnd(2718);
  for (int n = 0; n < 200; ++n) {
    const Motion m = randomMotion(rnd);
    const pinned::BeamFrameTerms t(m.q);
    const pinned::RobotInertias k(m.p);
    const WheelMatrix K = pinned::robotInertia(k, t);
    const WheelVector nu = robotVelocities(m.p, m.u), nu_dot = robotVelocities(m.p, m.a);
    const WheelVector h = pinned::robotBias(m.p, k, t, nu);
    // The zeros the function skips: K couples no speed with a yaw rate and
    // the two yaw rates with nothing.
    const int zeros[5][2] = {{0, 1}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (const auto& z : zeros) {
      CHECK(K(z[0], z[1]) == 0.0);
      CHECK(K(z[1], z[0]) == 0.0);
    }
    const WheelVector dense = K * nu_dot + h;
    CHECK(robotDynamicForces(K, nu_dot, h) == dense);
    // Negative control: a coupling the function does not read changes the dense product.
    WheelMatrix coupled = K;
    coupled(0, 1) = 1.0;
    CHECK(robotDynamicForces(coupled, nu_dot, h) != WheelVector(coupled * nu_dot + h));
  }
}

TEST_CASE("the pinned free functions give what the model class gives", "[pinned][model]") {
  // They are one-line wrappers: equal to the last bit, which also shows that
  // every argument (allocation, width, stabilisation) reaches the class.
  RandomModel rnd(954);
  const Motion m = randomMotion(rnd);
  const Parameters& p = m.p;
  const WheelVector tau = rnd.torques();
  const pinned::PinnedModel model(p);
  const pinned::PinnedState st = model.at(m.q, m.u);
  const pinned::Allocation prescribed = pinned::Allocation::prescribedInternalForce(3.0);
  CHECK(pinned::inverseDynamics(p, m.q, m.u, m.a) == st.inverseDynamics(m.a));
  CHECK(pinned::inverseDynamics(p, m.q, m.u, m.a, prescribed, 0.01) ==
        st.inverseDynamics(m.a, pinned::PinnedOptions{{0.01}, prescribed, 0.0}));
  CHECK(pinned::inverseDynamics(p, m.q, m.u, m.a, prescribed, 0.01) != st.inverseDynamics(m.a));
  const pinned::TorqueFamily f = pinned::torqueFamily(p, m.q, m.u, m.a, 0.01), g = st.torqueFamily(m.a, pinned::PinnedOptions{{0.01}, {}, 0.0});
  CHECK(f.zero_internal == g.zero_internal);
  CHECK(f.per_newton == g.per_newton);
  const pinned::ForwardSolution a = pinned::forwardDynamicsSolution(p, m.q, m.u, tau, 0.01, 5.0);
  const pinned::ForwardSolution b = st.forwardSolution(tau, pinned::PinnedOptions{{0.01}, {}, 5.0});
  CHECK(a.qN_ddot == b.qN_ddot);
  CHECK(a.internal_forces(0) == b.internal_forces(0));
  CHECK(pinned::forwardDynamics(p, m.q, m.u, tau, 0.01, 5.0) == st.forwardDynamics(tau, pinned::PinnedOptions{{0.01}, {}, 5.0}));
  const pinned::Forces F = pinned::forces(p, m.q, m.u, m.a, 2.0), G = st.forces(m.a, 2.0);
  CHECK(F.F1 == G.F1);
  CHECK(F.F2 == G.F2);
  CHECK(F.Fx == G.Fx);
  CHECK(F.Fy == G.Fy);
  CHECK(F.mu == G.mu);
  CHECK(pinned::kineticEnergy(p, m.q, m.u) == st.kineticEnergy());
  CHECK(pinned::speedResidual(p, m.q, m.u) == st.stretchRate());
  CHECK(pinned::accelerationResidual(p, m.q, m.u, m.a) == st.accelerationResidual(m.a)(0));
  CHECK(pinned::beamRate(p, m.q, m.u) == st.beamRate());
  CHECK(pinned::generalizedVelocity(p, m.q, m.u) == st.generalizedVelocity());
  CHECK(pinned::generalizedAcceleration(p, m.q, m.u, m.a) == st.generalizedAcceleration(m.a));
  const WheelVector raw = rnd.wheelSpeeds();
  CHECK(pinned::feasibleWheelSpeeds(p, m.q, raw) == model.at(m.q, raw).feasibleWheelSpeeds());
  // The state's building blocks are the free ones at its terms.
  const pinned::BeamFrameTerms t(m.q);
  const pinned::RobotInertias k(p);
  const WheelVector nu = robotVelocities(p, m.u);
  CHECK(st.robotInertia() == pinned::robotInertia(k, t));
  CHECK(st.robotBias() == pinned::robotBias(p, k, t, nu));
  CHECK(st.feasibilityGradient() == pinned::feasibilityGradient(t));
  CHECK(st.feasibilityBias() == pinned::feasibilityBias(p, t, nu));
  CHECK(st.internalForceTorque() == pinned::internalForceTorque(p, t));
  CHECK(st.massMatrix() == wheelSpaceMatrix(p, pinned::robotInertia(k, t)));
  CHECK(st.bias() == wheelForces(p, pinned::robotBias(p, k, t, nu)));
}
