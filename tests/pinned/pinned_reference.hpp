#pragma once
// What the pinned-beam tests compare the library against, written here from
// the geometry of docs/model.md and owing nothing to include/coopdyn/pinned/:
// feasible states built from the null space of the feasibility row, the
// pinned velocity map from the rigid-body geometry, the Lagrange equations of
// eq. 3.8 by nested autodiff projected on the feasible velocities, and the
// Newton-Euler equations of every body in world coordinates as a dense
// linear solve. Only the core (eq. 3.8, T, rolling resistance), which
// tests/core proves, is used.

#include <Eigen/Dense>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include "coopdyn/coopdyn.hpp"
#include "support/autodiff.hpp"
#include "support/lagrange.hpp"
#include "support/random_model.hpp"

namespace coopdyn_pinned_test {

using coopdyn::Configuration;
using coopdyn::ConfigurationT;
using coopdyn::Parameters;
using coopdyn::WheelVector;
using coopdyn::WheelVectorT;
using coopdyn_test::TimeAD;
using Vec2 = Eigen::Vector2d;
using Mat94 = Eigen::Matrix<double, 9, 4>;

/// Second-order time Taylor scalar: value TimeAD(x, x_dot), derivative TimeAD(x_dot, x_ddot).
using Time2AD = Eigen::AutoDiffScalar<Eigen::Matrix<TimeAD, 1, 1>>;

template <typename S>
Eigen::Matrix<S, 2, 1> e(const S& a) {
  using std::cos;
  using std::sin;
  return Eigen::Matrix<S, 2, 1>(cos(a), sin(a));
}
template <typename S>
Eigen::Matrix<S, 2, 1> n(const S& a) {
  using std::cos;
  using std::sin;
  return Eigen::Matrix<S, 2, 1>(-sin(a), cos(a));
}
template <typename S>
S cross(const Eigen::Matrix<S, 2, 1>& a, const Eigen::Matrix<S, 2, 1>& b) {
  return a(0) * b(1) - a(1) * b(0);
}

/// The body points of docs/model.md, "Coordinates and geometry", for robot j (0, 1).
template <typename S>
struct Geometry {
  Eigen::Matrix<S, 2, 1> M, A[2], C[2], W[2][2];  // W[j][i]: wheel i (0 right, 1 left) of robot j
  Geometry(const coopdyn::ParametersT<S>& p, const ConfigurationT<S>& q) {
    M << q(coopdyn::kXM), q(coopdyn::kYM);
    const S half = p.l / S(2);
    A[0] = M + half * e(q(coopdyn::kPhi));
    A[1] = M - half * e(q(coopdyn::kPhi));
    const S beta[2] = {q(coopdyn::kBeta1), q(coopdyn::kBeta2)};
    for (int j = 0; j < 2; ++j) {
      C[j] = A[j] - p.l2 * e(beta[j]);
      W[j][0] = A[j] - p.l1 * n(beta[j]);
      W[j][1] = A[j] + p.l1 * n(beta[j]);
    }
  }
};

/// The feasibility row in robot velocities, from the rigid beam: the speeds
/// of A_1 and A_2 along the beam agree, v_1 e(beta_1).e(phi) = v_2 e(beta_2).e(phi).
Eigen::Vector4d feasibilityRow(const Configuration& q);

/// q_dot of the pinned beam from robot velocities nu, by the geometry:
/// A_j_dot = v_j e(beta_j) and A_1 - A_2 = l e(phi) give
/// M_dot = (A_1_dot + A_2_dot)/2 and phi_dot = (A_1_dot - A_2_dot).n(phi)/l.
template <typename S>
ConfigurationT<S> pinnedVelocity(const coopdyn::ParametersT<S>& p, const ConfigurationT<S>& q,
                                 const WheelVectorT<S>& qN_dot) {
  const WheelVectorT<S> nu = coopdyn::robotVelocities(p, qN_dot);
  const Eigen::Matrix<S, 2, 1> A1d = nu(0) * e(q(coopdyn::kBeta1));
  const Eigen::Matrix<S, 2, 1> A2d = nu(2) * e(q(coopdyn::kBeta2));
  const Eigen::Matrix<S, 2, 1> Md = (A1d + A2d) / S(2);
  ConfigurationT<S> qd;
  qd(coopdyn::kXM) = Md(0);
  qd(coopdyn::kYM) = Md(1);
  qd(coopdyn::kPhi) = (A1d - A2d).dot(n(q(coopdyn::kPhi))) / p.l;
  qd(coopdyn::kBeta1) = nu(1);
  qd(coopdyn::kBeta2) = nu(3);
  qd(coopdyn::kAlpha11) = qN_dot(0);
  qd(coopdyn::kAlpha21) = qN_dot(1);
  qd(coopdyn::kAlpha12) = qN_dot(2);
  qd(coopdyn::kAlpha22) = qN_dot(3);
  return qd;
}

/// D_p (9x4): q_dot = D_p q_N_dot (pinnedVelocity is linear in q_N_dot).
Mat94 pinnedVelocityMatrix(const Parameters& p, const Configuration& q);

/// q_ddot: the time derivative of pinnedVelocity() along (q, q_N_dot, q_N_ddot), by autodiff.
Configuration pinnedAcceleration(const Parameters& p, const Configuration& q, const WheelVector& u,
                                 const WheelVector& a);

/// A basis (4 x k) of the feasible wheel speeds: the null space of the row
/// T^T g (g . nu = 0 with nu = T q_N_dot), k = 3, or 4 where the row vanishes.
Eigen::MatrixXd feasibleBasis(const Parameters& p, const Configuration& q, double zero = 0.0);

/// A feasible motion: wheel speeds in the null space of the row, and
/// accelerations meeting d/dt (g . nu) = 0, i.e. g . nu_dot = -g_dot . nu with
/// g_dot from gamma_j_dot = omega_j - phi_dot (phi_dot of pinnedVelocity()).
struct Motion {
  Parameters p;
  Configuration q;
  WheelVector u, a;
};

double feasibilityBias(const Parameters& p, const Configuration& q, const WheelVector& u);

/// Wheel accelerations meeting the acceleration-level condition, from a raw draw.
WheelVector feasibleAcceleration(const Parameters& p, const Configuration& q, const WheelVector& u,
                                 const WheelVector& raw);

Motion randomMotion(coopdyn_test::RandomModel& rnd);

/// gamma_j = +-pi/2 + offset_j: both robots (nearly) perpendicular to the beam.
Configuration nearPerpendicular(coopdyn_test::RandomModel& rnd, double offset1, double offset2);

/// A motion on the perpendicular set: every wheel speed meets g . nu = 0
/// there, but staying feasible needs g_dot . nu = 0 (b = 0): omega_2 is chosen so.
Motion perpendicularMotion(coopdyn_test::RandomModel& rnd);

/// The Lagrange equations projected on the feasible velocities N = D_p Z:
/// N^T (L - Q(tau)) = 0 with Q(tau) = tau - resistance on the wheel rows, so
/// A tau = b with A = Z^T (D_p's wheel rows are the identity), b = N^T L + Z^T R.
struct ProjectedLagrange {
  Eigen::MatrixXd A;  // k x 4
  Eigen::VectorXd b;  // k
  double scale;       // |N^T L| + |Z^T R|: what a residual is relative to
};

ProjectedLagrange projectedLagrange(const Motion& m, double zero = 0.0);

/// Newton-Euler of every body in world coordinates, unknowns
/// x = [F1 (2), F2 (2), Fx_11, Fx_21, Fx_12, Fx_22, Fy_1, Fy_2] plus the row
/// (F1 - F2) . e(phi) / 2 = s. Accelerations of the mass centres by
/// second-order autodiff in time of their positions.
struct NewtonEuler {
  Vec2 F1, F2;
  WheelVector Fx, tau;
  Vec2 Fy;
};

/// With direction = true: the torques and forces that one newton of
/// internal force adds (the homogeneous system: no motion, s = 1).
NewtonEuler newtonEuler(const Motion& m, double s, bool direction = false);

/// Relative distance of b from a (norm), floored.
template <typename A, typename B>
double rel(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b, double floor = 1e-12) {
  return (a.template cast<double>() - b.template cast<double>()).norm() /
         std::max(b.template cast<double>().norm(), floor);
}

}  // namespace coopdyn_pinned_test
