// The pinned beam's closed forms side by side with the paper model's closed
// forms and with generic formulations of the same pinned system: the
// null-space projection of eq. 3.8 (M, C 9x9, a null-space basis of J_p from
// a full-pivoting LU), the Newton-Euler equations of the bodies as a dense
// 10x10 linear solve, and the KKT system [M J_p^T; J_p 0] (15x15) for forward
// dynamics. Inputs are feasible states of the pinned beam, pre-generated and
// cycled; each variant is checked against the closed form before timing.
// The model class (pinned_model.hpp, model built once, one PinnedState per
// state) beside the free functions and beside the paper's model class, and
// everything at one state (M_N, bias, torques, forces, E) both ways.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <vector>

#include "bench_registry.hpp"
#include "coopdyn/coopdyn.hpp"
#include "coopdyn/pinned.hpp"

namespace coopdyn_bench {
namespace {

using coopdyn::Configuration;
using coopdyn::GeneralizedMatrix;
using coopdyn::Parameters;
using coopdyn::WheelVector;
namespace pinned = coopdyn::pinned;
using Vec2 = Eigen::Vector2d;

struct PinnedState {
  Configuration q;
  WheelVector qN_dot, qN_ddot, tau;
};

std::vector<PinnedState> makePinnedStates(const Parameters& p) {
  std::mt19937_64 rng(20211205u);
  const auto uniform = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  std::vector<PinnedState> states(kNumStates);
  for (PinnedState& s : states) {
    s.q(coopdyn::kXM) = uniform(-10.0, 10.0);
    s.q(coopdyn::kYM) = uniform(-10.0, 10.0);
    for (int i = 2; i < coopdyn::kNumCoordinates; ++i) s.q(i) = uniform(-M_PI, M_PI);
    WheelVector u, a;
    for (int i = 0; i < 4; ++i) {
      u(i) = uniform(-20.0, 20.0);
      a(i) = uniform(-50.0, 50.0);
      s.tau(i) = uniform(-5.0, 5.0);
    }
    s.qN_dot = pinned::feasibleWheelSpeeds(p, s.q, u);
    // Accelerations meeting g . nu_dot = b: a minus its residual along T^T g.
    const WheelVector w = pinned::internalForceTorque(p, pinned::BeamFrameTermsT<double>(s.q));  // = T^T g
    s.qN_ddot = a - w * (pinned::accelerationResidual(p, s.q, s.qN_dot, a) / w.squaredNorm());
  }
  return states;
}

const std::vector<PinnedState>& pinnedStates() {
  static const std::vector<PinnedState> states = makePinnedStates(benchParameters());
  return states;
}

const pinned::PinnedModel& pinnedModel() {
  static const pinned::PinnedModel model(benchParameters());
  return model;
}

const coopdyn::PaperModel& paperModel() {
  static const coopdyn::PaperModel model(benchParameters());
  return model;
}

/// Everything a controller or a motor sizing reads at one state.
struct PinnedEverything {
  coopdyn::WheelMatrix MN;
  WheelVector bias, tau;
  pinned::Forces forces;
  double energy;
};

template <typename F>
void addPinned(const std::string& name, F f) {
  benchmark::RegisterBenchmark(name.c_str(), [f](benchmark::State& st) {
    const std::vector<PinnedState>& states = pinnedStates();
    std::size_t i = 0;
    for (auto _ : st) {
      const PinnedState& s = states[i];
      i = (i + 1) & (kNumStates - 1);
      auto result = f(s);
      benchmark::DoNotOptimize(result);
    }
  });
}

// --- generic formulations -------------------------------------------------

/// J_p_dot q_dot (6), entry by entry from constraintJacobian()'s rows.
Eigen::Matrix<double, 6, 1> jacobianRateTimesVelocity(const Parameters& p, const Configuration& q,
                                                      const Configuration& qd) {
  const double hl = p.l / 2;
  Eigen::Matrix<double, 6, 9> Jd = Eigen::Matrix<double, 6, 9>::Zero();
  const double phid = qd(coopdyn::kPhi);
  const int beta[2] = {coopdyn::kBeta1, coopdyn::kBeta2};
  for (int j = 0; j < 2; ++j) {
    const double b = q(beta[j]), bd = qd(beta[j]), g = b - q(coopdyn::kPhi), gd = bd - phid;
    const double sign = j == 0 ? 1.0 : -1.0;
    const int r = 3 * j;
    Jd(r, coopdyn::kXM) = -std::cos(b) * bd;
    Jd(r, coopdyn::kYM) = -std::sin(b) * bd;
    Jd(r, coopdyn::kPhi) = -sign * hl * std::sin(g) * gd;
    Jd(r + 1, coopdyn::kXM) = -std::sin(b) * bd;
    Jd(r + 1, coopdyn::kYM) = std::cos(b) * bd;
    Jd(r + 1, coopdyn::kPhi) = sign * hl * std::cos(g) * gd;
  }
  return Jd * qd;
}

/// The coordinates' rates from the wheel rates by J_p x = 0 (the five
/// non-wheel coordinates by least squares on the six rows), and the same for
/// accelerations with J_p q_ddot = -J_p_dot q_dot.
struct GenericKinematics {
  Configuration qd, qdd;
};
GenericKinematics genericKinematics(const Parameters& p, const Configuration& q, const WheelVector& u,
                                    const WheelVector& a) {
  const pinned::ConstraintJacobian J = pinned::constraintJacobian(p, q);
  Eigen::Matrix<double, 6, 5> Jr;
  Eigen::Matrix<double, 6, 4> Jw;
  const int rest[5] = {coopdyn::kXM, coopdyn::kYM, coopdyn::kPhi, coopdyn::kBeta1, coopdyn::kBeta2};
  const int wheel[4] = {coopdyn::kAlpha11, coopdyn::kAlpha21, coopdyn::kAlpha12, coopdyn::kAlpha22};
  for (int k = 0; k < 5; ++k) Jr.col(k) = J.col(rest[k]);
  for (int k = 0; k < 4; ++k) Jw.col(k) = J.col(wheel[k]);
  const Eigen::ColPivHouseholderQR<Eigen::Matrix<double, 6, 5>> qr(Jr);
  GenericKinematics out;
  const Eigen::Matrix<double, 5, 1> xd = qr.solve(-Jw * u);
  for (int k = 0; k < 5; ++k) out.qd(rest[k]) = xd(k);
  for (int k = 0; k < 4; ++k) out.qd(wheel[k]) = u(k);
  const Eigen::Matrix<double, 5, 1> xdd = qr.solve(-Jw * a - jacobianRateTimesVelocity(p, q, out.qd));
  for (int k = 0; k < 5; ++k) out.qdd(rest[k]) = xdd(k);
  for (int k = 0; k < 4; ++k) out.qdd(wheel[k]) = a(k);
  return out;
}

/// Null-space projection: N^T (M q_ddot + C q_dot - Q(tau)) = 0 with N a
/// basis of null(J_p); the family is solved by a pseudo-inverse and the
/// least-norm torques are returned (the minimum-torque allocation).
WheelVector genericNullSpaceInverse(const Parameters& p, const PinnedState& s) {
  const GenericKinematics k = genericKinematics(p, s.q, s.qN_dot, s.qN_ddot);
  const Configuration L = coopdyn::massMatrix(p, s.q) * k.qdd + coopdyn::coriolisMatrix(p, s.q, k.qd) * k.qd;
  const Eigen::FullPivLU<pinned::ConstraintJacobian> lu(pinned::constraintJacobian(p, s.q));
  const Eigen::MatrixXd N = lu.kernel();  // 9 x 3
  Eigen::MatrixXd NwT(N.cols(), 4);  // N's wheel rows, transposed
  const int wheel[4] = {coopdyn::kAlpha11, coopdyn::kAlpha21, coopdyn::kAlpha12, coopdyn::kAlpha22};
  for (int c = 0; c < 4; ++c) NwT.col(c) = N.row(wheel[c]).transpose();
  const WheelVector R = coopdyn::rollingResistanceTorque(p, s.qN_dot);
  // N^T Q(tau) = NwT (tau - R), so NwT tau = N^T L + NwT R; its least-norm solution.
  const Eigen::VectorXd rhs = N.transpose() * L + NwT * R;
  const WheelVector tau = NwT.completeOrthogonalDecomposition().solve(rhs);
  return tau;
}

/// Acceleration of a body point M + a e(phi) + c e(beta) + d n(beta).
Vec2 pointAcceleration(const Configuration& q, const Configuration& qd, const Configuration& qdd, double a,
                       int betaIndex, double c, double d) {
  const double ph = q(coopdyn::kPhi), phd = qd(coopdyn::kPhi), phdd = qdd(coopdyn::kPhi);
  const Vec2 ep(std::cos(ph), std::sin(ph)), np(-std::sin(ph), std::cos(ph));
  const double b = q(betaIndex), bd = qd(betaIndex), bdd = qdd(betaIndex);
  const Vec2 eb(std::cos(b), std::sin(b)), nb(-std::sin(b), std::cos(b));
  return Vec2(qdd(coopdyn::kXM), qdd(coopdyn::kYM)) + a * (phdd * np - phd * phd * ep) +
         c * (bdd * nb - bd * bd * eb) + d * (-bdd * eb - bd * bd * nb);
}

inline double cross(const Vec2& a, const Vec2& b) { return a(0) * b(1) - a(1) * b(0); }

/// Newton-Euler of the bodies as one dense solve: unknowns [F1, F2, Fx (4),
/// Fy (2)], beam (3 rows), robots (3 rows each, moments about A_j), and
/// (F1 - F2) . e(phi) / 2 = s. Returns the 10 forces.
Eigen::Matrix<double, 10, 1> genericNewtonEulerForces(const Parameters& p, const PinnedState& s, double sInt) {
  const Configuration& q = s.q;
  const Configuration qd = pinned::generalizedVelocity(p, q, s.qN_dot);
  const Configuration qdd = pinned::generalizedAcceleration(p, q, s.qN_dot, s.qN_ddot);
  const double ph = q(coopdyn::kPhi);
  const Vec2 ep(std::cos(ph), std::sin(ph));
  Eigen::Matrix<double, 10, 10> A = Eigen::Matrix<double, 10, 10>::Zero();
  Eigen::Matrix<double, 10, 1> rhs;
  A.block<2, 2>(0, 0).setIdentity();
  A.block<2, 2>(0, 2).setIdentity();
  rhs.segment<2>(0) = p.m0 * Vec2(qdd(coopdyn::kXM), qdd(coopdyn::kYM));
  const Vec2 r1 = p.l / 2 * ep, r2 = -r1;
  A(2, 0) = -r1(1);
  A(2, 1) = r1(0);
  A(2, 2) = -r2(1);
  A(2, 3) = r2(0);
  rhs(2) = p.I0z * qdd(coopdyn::kPhi);
  const int beta[2] = {coopdyn::kBeta1, coopdyn::kBeta2};
  for (int j = 0; j < 2; ++j) {
    const int row = 3 + 3 * j;
    const double b = q(beta[j]), sa = j == 0 ? p.l / 2 : -p.l / 2;
    const Vec2 eb(std::cos(b), std::sin(b)), nb(-std::sin(b), std::cos(b));
    const Vec2 aC = pointAcceleration(q, qd, qdd, sa, beta[j], -p.l2, 0.0);
    const Vec2 aW1 = pointAcceleration(q, qd, qdd, sa, beta[j], 0.0, -p.l1);
    const Vec2 aW2 = pointAcceleration(q, qd, qdd, sa, beta[j], 0.0, p.l1);
    A.block<2, 2>(row, 2 * j) = -Eigen::Matrix2d::Identity();
    A.block<2, 1>(row, 4 + 2 * j) = eb;
    A.block<2, 1>(row, 5 + 2 * j) = eb;
    A.block<2, 1>(row, 8 + j) = nb;
    rhs.segment<2>(row) = p.m1 * aC + p.m11 * (aW1 + aW2);
    // Moments about A_j (F_j and the lateral force pass through it):
    // sum (x_i - A_j) x F_i = sum (x_i - A_j) x m_i a_i + I beta_ddot.
    A(row + 2, 4 + 2 * j) = cross(Vec2(-p.l1 * nb), eb);
    A(row + 2, 5 + 2 * j) = cross(Vec2(p.l1 * nb), eb);
    rhs(row + 2) = cross(Vec2(-p.l2 * eb), Vec2(p.m1 * aC)) + cross(Vec2(-p.l1 * nb), Vec2(p.m11 * aW1)) +
                   cross(Vec2(p.l1 * nb), Vec2(p.m11 * aW2)) + (p.Iz1 + 2 * p.Ix11) * qdd(beta[j]);
  }
  A(9, 0) = ep(0) / 2;
  A(9, 1) = ep(1) / 2;
  A(9, 2) = -ep(0) / 2;
  A(9, 3) = -ep(1) / 2;
  rhs(9) = sInt;
  return Eigen::PartialPivLU<Eigen::Matrix<double, 10, 10>>(A).solve(rhs);
}

WheelVector genericNewtonEulerInverse(const Parameters& p, const PinnedState& s) {
  const Eigen::Matrix<double, 10, 1> x = genericNewtonEulerForces(p, s, 0.0);
  return p.Iz11 * s.qN_ddot + p.r * x.segment<4>(4) + coopdyn::rollingResistanceTorque(p, s.qN_dot);
}

/// KKT: [M J_p^T; J_p 0] [q_ddot; -lambda] = [Q - C q_dot; -J_p_dot q_dot].
WheelVector genericKktForward(const Parameters& p, const PinnedState& s) {
  const Configuration qd = genericKinematics(p, s.q, s.qN_dot, WheelVector::Zero()).qd;
  Eigen::Matrix<double, 15, 15> K = Eigen::Matrix<double, 15, 15>::Zero();
  const pinned::ConstraintJacobian J = pinned::constraintJacobian(p, s.q);
  K.topLeftCorner<9, 9>() = coopdyn::massMatrix(p, s.q);
  K.topRightCorner<9, 6>() = J.transpose();
  K.bottomLeftCorner<6, 9>() = J;
  Eigen::Matrix<double, 15, 1> rhs;
  rhs.head<9>() = coopdyn::generalizedForces(p, s.qN_dot, s.tau) - coopdyn::coriolisMatrix(p, s.q, qd) * qd;
  rhs.tail<6>() = -jacobianRateTimesVelocity(p, s.q, qd);
  const Eigen::Matrix<double, 15, 1> x = Eigen::PartialPivLU<Eigen::Matrix<double, 15, 15>>(K).solve(rhs);
  return WheelVector(x(coopdyn::kAlpha11), x(coopdyn::kAlpha21), x(coopdyn::kAlpha12), x(coopdyn::kAlpha22));
}

}  // namespace

bool checkPinned() {
  const Parameters& p = benchParameters();
  Check check(1e-9);
  for (int i = 0; i < 64; ++i) {
    const PinnedState& s = pinnedStates()[i];
    check.scalar("pinned feasibility", pinned::speedResidual(p, s.q, s.qN_dot) + 1.0, 1.0);
    check.scalar("pinned acceleration feasibility",
                 pinned::accelerationResidual(p, s.q, s.qN_dot, s.qN_ddot) + 1.0, 1.0);
    const GenericKinematics k = genericKinematics(p, s.q, s.qN_dot, s.qN_ddot);
    check("pinned generic q_dot", k.qd, pinned::generalizedVelocity(p, s.q, s.qN_dot));
    check("pinned generic q_ddot", k.qdd, pinned::generalizedAcceleration(p, s.q, s.qN_dot, s.qN_ddot));
    const WheelVector zero = pinned::inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot);
    const WheelVector minTau =
        pinned::inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot, pinned::Allocation::minimumTorque());
    check("pinned null-space inverse (min torque)", genericNullSpaceInverse(p, s), minTau);
    check("pinned Newton-Euler inverse", genericNewtonEulerInverse(p, s), zero);
    const pinned::Forces F = pinned::forces(p, s.q, s.qN_dot, s.qN_ddot, 0.0);
    Eigen::Matrix<double, 10, 1> lib;
    lib << F.F1, F.F2, F.Fx, F.Fy;
    check("pinned Newton-Euler forces", genericNewtonEulerForces(p, s, 0.0), lib);
    check("pinned KKT forward", genericKktForward(p, s), pinned::forwardDynamics(p, s.q, s.qN_dot, s.tau));
    const pinned::PinnedState st = pinnedModel().at(s.q, s.qN_dot);
    check("pinned model class inverse", st.inverseDynamics(s.qN_ddot), zero);
    check("pinned model class forward", st.forwardDynamics(s.tau), genericKktForward(p, s));
    Eigen::Matrix<double, 10, 1> mc;
    const pinned::Forces G = st.forces(s.qN_ddot, 0.0);
    mc << G.F1, G.F2, G.Fx, G.Fy;
    check("pinned model class forces", mc, genericNewtonEulerForces(p, s, 0.0));
  }
  return check.ok();
}

void registerPinned() {
  const Parameters& p = benchParameters();
  addPinned("pinned_inverse_dynamics/closed_form", [&p](const PinnedState& s) -> WheelVector {
    return pinned::inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot);
  });
  addPinned("pinned_inverse_dynamics/closed_form_min_torque", [&p](const PinnedState& s) -> WheelVector {
    return pinned::inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot, pinned::Allocation::minimumTorque());
  });
  const pinned::PinnedModel& m = pinnedModel();
  const coopdyn::PaperModel& paper = paperModel();
  addPinned("pinned_inverse_dynamics/model_class", [&m](const PinnedState& s) -> WheelVector {
    return m.at(s.q, s.qN_dot).inverseDynamics(s.qN_ddot);
  });
  addPinned("pinned_inverse_dynamics/paper_model_class", [&paper](const PinnedState& s) -> WheelVector {
    return paper.at(s.q, s.qN_dot).inverseDynamics(s.qN_ddot);
  });
  addPinned("pinned_inverse_dynamics/paper_closed_form", [&p](const PinnedState& s) -> WheelVector {
    return coopdyn::inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot);
  });
  addPinned("pinned_inverse_dynamics/generic_nullspace",
            [&p](const PinnedState& s) -> WheelVector { return genericNullSpaceInverse(p, s); });
  addPinned("pinned_inverse_dynamics/generic_newton_euler",
            [&p](const PinnedState& s) -> WheelVector { return genericNewtonEulerInverse(p, s); });
  addPinned("pinned_forward_dynamics/closed_form", [&p](const PinnedState& s) -> WheelVector {
    return pinned::forwardDynamics(p, s.q, s.qN_dot, s.tau);
  });
  addPinned("pinned_forward_dynamics/model_class",
            [&m](const PinnedState& s) -> WheelVector { return m.at(s.q, s.qN_dot).forwardDynamics(s.tau); });
  addPinned("pinned_forward_dynamics/paper_model_class", [&paper](const PinnedState& s) -> WheelVector {
    return paper.at(s.q, s.qN_dot).forwardDynamics(s.tau);
  });
  addPinned("pinned_forward_dynamics/paper_closed_form", [&p](const PinnedState& s) -> WheelVector {
    return coopdyn::forwardDynamics(p, s.q, s.qN_dot, s.tau);
  });
  addPinned("pinned_forward_dynamics/generic_kkt",
            [&p](const PinnedState& s) -> WheelVector { return genericKktForward(p, s); });
  addPinned("pinned_forces/closed_form", [&p](const PinnedState& s) -> pinned::Forces {
    return pinned::forces(p, s.q, s.qN_dot, s.qN_ddot, 0.0);
  });
  addPinned("pinned_forces/model_class", [&m](const PinnedState& s) -> pinned::Forces {
    return m.at(s.q, s.qN_dot).forces(s.qN_ddot, 0.0);
  });
  addPinned("pinned_everything/model_class", [&m](const PinnedState& s) -> PinnedEverything {
    const pinned::PinnedState st = m.at(s.q, s.qN_dot);
    return {st.massMatrix(), st.bias(), st.inverseDynamics(s.qN_ddot), st.forces(s.qN_ddot, 0.0),
            st.kineticEnergy()};
  });
  // M_N and the bias have no free function of their own: T^T K T and T^T h
  // from the building blocks, as a caller wrote them before the class.
  addPinned("pinned_everything/closed_form", [&p](const PinnedState& s) -> PinnedEverything {
    const pinned::BeamFrameTerms t(s.q);
    const pinned::RobotInertias k(p);
    return {coopdyn::wheelSpaceMatrix(p, pinned::robotInertia(k, t)),
            coopdyn::wheelForces(p, pinned::robotBias(p, k, t, coopdyn::robotVelocities(p, s.qN_dot))),
            pinned::inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot),
            pinned::forces(p, s.q, s.qN_dot, s.qN_ddot, 0.0), pinned::kineticEnergy(p, s.q, s.qN_dot)};
  });
  addPinned("pinned_forces/generic_newton_euler", [&p](const PinnedState& s) -> Eigen::Matrix<double, 10, 1> {
    return genericNewtonEulerForces(p, s, 0.0);
  });
}

}  // namespace coopdyn_bench
