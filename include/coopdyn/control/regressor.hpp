#pragma once
/// @file regressor.hpp
/// @brief The dynamics written linear in a minimal set of parameter
/// combinations theta: tau = Y(q, q_N_dot, q_N_ddot) theta (eq. 4.4), and the
/// reference form Y(q, q_N_dot, q_Nr_dot, q_Nr_ddot) theta used by adaptive
/// controllers.
///
/// Choice of theta. In robot velocities nu = T q_N_dot (robot_velocities.hpp)
/// eq. 4.4 reads tau = T^T (K(q) nu_dot + C_nu(q, nu) nu) + N f sign(q_N_dot).
/// T contains r and l1, so r and l1 are treated as known geometry: they enter
/// Y, not theta. K and C_nu are linear in six combinations of the physical
/// parameters (projected_dynamics.hpp), and the four resistance torques in
/// the four products N_ij f_ij. l appears only inside those combinations
/// (through a, b and the beam's rotation term), never in T or D, so it is a
/// dynamic parameter here and Y does not depend on it:
///
/// | index | theta | in the paper's symbols | unit |
/// | --- | --- | --- | --- |
/// | 0 | halfMass | (m0/2 + m1 + 2 m11)/2 | kg |
/// | 1 | spin | 2 Iz11 / r^2 | kg |
/// | 2 | mu | m1 l2 | kg m |
/// | 3 | muL | m1 l2 l / 2 (a = muL sin(phi - beta_1), b = muL sin(phi - beta_2)) | kg m^2 |
/// | 4 | beam | I0z/4 + l^2 (m1/8 + m11/4) | kg m^2 |
/// | 5 | heading | m1 l2^2 + 2 m11 l1^2 + Iz1 + 2 Ix11 + 2 Iz11 l1^2 / r^2 | kg m^2 |
/// | 6..9 | resistance | N_11 f_11, N_21 f_21, N_12 f_12, N_22 f_22 | N m |
///
/// spin is the wheels' spin inertia reflected into a robot's translation;
/// heading is a robot's yaw inertia about its axle midpoint A_j, wheel spin
/// included; beam is the beam's (and the frames' and wheels' share of the)
/// rotation inertia about M, over 4. These ten are minimal: the columns of Y
/// over generic motions are linearly independent (tests/control).
///
/// The resistance columns carry sign(q_N_dot) (or tanh(q_N_dot / width)) of
/// the actual wheel speeds, as the model does (rolling_resistance.hpp), also
/// in the reference form: there the direction is that of the wheel's real
/// rotation, not of the reference.

#include <array>

#include "coopdyn/core/parameters.hpp"
#include "coopdyn/paper/projected_dynamics.hpp"
#include "coopdyn/core/robot_velocities.hpp"
#include "coopdyn/core/rolling_resistance.hpp"
#include "coopdyn/core/types.hpp"

namespace coopdyn {

/// Size of theta.
constexpr int kNumDynamicParameters = 10;

/// Indices into theta (see the table in regressor.hpp).
enum DynamicParameter : int {
  kThetaHalfMass = 0,
  kThetaSpin = 1,
  kThetaMu = 2,
  kThetaMuL = 3,
  kThetaBeam = 4,
  kThetaHeading = 5,
  kThetaResistance11 = 6,
  kThetaResistance21 = 7,
  kThetaResistance12 = 8,
  kThetaResistance22 = 9
};

template <typename Scalar>
using DynamicParametersT = Eigen::Matrix<Scalar, kNumDynamicParameters, 1>;  ///< theta (10)
template <typename Scalar>
using RegressorT = Eigen::Matrix<Scalar, kNumWheels, kNumDynamicParameters>;  ///< Y (4x10)
using DynamicParameters = DynamicParametersT<double>;
using Regressor = RegressorT<double>;

/// Short names of theta's entries, in index order (used as CSV headers).
inline const std::array<const char*, kNumDynamicParameters>& dynamicParameterNames() {
  static const std::array<const char*, kNumDynamicParameters> names = {
      "halfMass", "spin", "mu", "muL", "beam", "heading", "Nf_11", "Nf_21", "Nf_12", "Nf_22"};
  return names;
}

/// theta(p) (10): the minimal parameter combinations of the table in
/// regressor.hpp, in their units (kg, kg m, kg m^2, N m).
template <typename Scalar>
DynamicParametersT<Scalar> dynamicParameters(const ParametersT<Scalar>& p) {
  DynamicParametersT<Scalar> theta;
  const Scalar spin = Scalar(2) * p.Iz11 / (p.r * p.r);
  theta(kThetaHalfMass) = (p.m0 / Scalar(2) + p.m1 + Scalar(2) * p.m11) / Scalar(2);
  theta(kThetaSpin) = spin;
  theta(kThetaMu) = p.m1 * p.l2;
  theta(kThetaMuL) = p.m1 * p.l2 * p.l / Scalar(2);
  theta(kThetaBeam) = p.I0z / Scalar(4) + p.l * p.l * (p.m1 / Scalar(8) + p.m11 / Scalar(4));
  theta(kThetaHeading) =
      p.m1 * p.l2 * p.l2 + Scalar(2) * p.m11 * p.l1 * p.l1 + p.Iz1 + Scalar(2) * p.Ix11 + spin * p.l1 * p.l1;
  for (int i = 0; i < kNumWheels; ++i) theta(kThetaResistance11 + i) = p.N(i) * p.f(i);
  return theta;
}

/// The reference-form regressor Y (4x10, N m per unit of theta):
/// Y theta = M_N(q) q_Nr_ddot + C_N(q, q_N_dot) q_Nr_dot + N f sign(q_N_dot)
/// (eq. 4.3, 4.4 with the reference velocity in the Coriolis term's second
/// slot, as the Slotine-Li controller needs). With q_Nr = q_N it is the
/// inverse dynamics, eq. 4.4.
///
/// Built in robot velocities: column k is T^T (dK/dtheta_k nu_r_dot +
/// dC_nu/dtheta_k nu_r) with nu_r = T q_Nr_dot, nu = T q_N_dot.
/// Allocation-free.
/// @param p geometry: only r and l1 are read (known kinematics, not in theta)
/// @param q generalised coordinates (9; uses phi, beta_1, beta_2)
/// @param qN_dot actual wheel speeds (4, rad/s): C_N's argument and the
///        direction of rolling resistance
/// @param qNr_dot reference wheel speeds (4, rad/s)
/// @param qNr_ddot reference wheel accelerations (4, rad/s^2)
/// @param width rolling-resistance regularisation (rad/s), 0 = exact sign
template <typename Scalar, typename DerivedQ, typename DerivedV, typename DerivedR, typename DerivedA>
RegressorT<Scalar> referenceRegressor(const ParametersT<Scalar>& p, const Eigen::MatrixBase<DerivedQ>& q,
                                      const Eigen::MatrixBase<DerivedV>& qN_dot,
                                      const Eigen::MatrixBase<DerivedR>& qNr_dot,
                                      const Eigen::MatrixBase<DerivedA>& qNr_ddot,
                                      const Scalar& width = Scalar(0)) {
  using std::cos;
  using std::sin;
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedQ, 9);
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedV, 4);
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedR, 4);
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedA, 4);
  const WheelVectorT<Scalar> nu = robotVelocities(p, qN_dot);
  const WheelVectorT<Scalar> nr = robotVelocities(p, qNr_dot);
  const WheelVectorT<Scalar> nd = robotVelocities(p, qNr_ddot);
  const Scalar w1 = nu(1), w2 = nu(3);
  // phi - beta_j and beta_1 - beta_2, as in FormationTerms.
  const Scalar s1 = sin(q(kPhi) - q(kBeta1)), c1 = cos(q(kPhi) - q(kBeta1));
  const Scalar s2 = sin(q(kPhi) - q(kBeta2)), c2 = cos(q(kPhi) - q(kBeta2));
  const Scalar sD = s2 * c1 - c2 * s1;  // sin(beta_1 - beta_2)
  const Scalar cD = c2 * c1 + s2 * s1;  // cos(beta_1 - beta_2)
  const Scalar half(0.5), quarter(0.25), zero(0);

  // Robot-space regressor: rows F_1, Gamma_1, F_2, Gamma_2; columns theta 0..5.
  Eigen::Matrix<Scalar, 4, 6> Yr;
  // halfMass: translation of both robots (K00, K22, K02) and the
  // sin(beta_1 - beta_2) Coriolis coupling.
  Yr.col(kThetaHalfMass) << nd(0) + cD * nd(2) + sD * w2 * nr(2), zero, cD * nd(0) + nd(2) - sD * w1 * nr(0),
      zero;
  // spin: the wheels' reflected inertia in each robot's translation.
  Yr.col(kThetaSpin) << nd(0), zero, nd(2), zero;
  // mu = m1 l2: the frames' offset mass centres.
  Yr.col(kThetaMu) << -half * sD * nd(3) + half * w1 * nr(1) + half * w2 * cD * nr(3),
      half * sD * nd(2) - half * w1 * nr(0) - half * w2 * cD * nr(2),
      half * sD * nd(1) + half * w1 * cD * nr(1) + half * w2 * nr(3),
      -half * sD * nd(0) - half * w1 * cD * nr(0) - half * w2 * nr(2);
  // muL = m1 l2 l / 2: the paper's a, b and their cosine counterparts.
  Yr.col(kThetaMuL) << zero,
      -c1 * nd(1) + half * (c2 - c1) * nd(3) - quarter * s1 * (w1 - w2) * nr(1) +
          (quarter * s1 * (w1 + w2) + half * s2 * w2) * nr(3),
      zero,
      half * (c2 - c1) * nd(1) + c2 * nd(3) - (half * s1 * w1 + quarter * s2 * (w1 + w2)) * nr(1) -
          quarter * s2 * (w1 - w2) * nr(3);
  // beam: rotation about M, shared by both yaw rates.
  Yr.col(kThetaBeam) << zero, nd(1) + nd(3), zero, nd(1) + nd(3);
  // heading: each robot's own yaw inertia.
  Yr.col(kThetaHeading) << zero, nd(1), zero, nd(3);

  RegressorT<Scalar> Y = RegressorT<Scalar>::Zero();
  for (int k = 0; k < 6; ++k) Y.col(k) = wheelForces(p, Yr.col(k));
  for (int i = 0; i < kNumWheels; ++i) {
    Y(i, kThetaResistance11 + i) = resistanceDirection(Scalar(qN_dot(i)), width);
  }
  return Y;
}

/// The regressor of the inverse dynamics, Y(q, q_N_dot, q_N_ddot) (4x10):
/// Y theta = M_N q_N_ddot + C_N q_N_dot + N f sign(q_N_dot) = tau, eq. 4.4.
/// referenceRegressor() with q_Nr = q_N. Allocation-free.
/// @param p geometry: only r and l1 are read
/// @param q generalised coordinates (9)
/// @param qN_dot wheel speeds (4, rad/s)
/// @param qN_ddot wheel accelerations (4, rad/s^2)
/// @param width rolling-resistance regularisation (rad/s), 0 = exact sign
template <typename Scalar, typename DerivedQ, typename DerivedV, typename DerivedA>
RegressorT<Scalar> regressor(const ParametersT<Scalar>& p, const Eigen::MatrixBase<DerivedQ>& q,
                             const Eigen::MatrixBase<DerivedV>& qN_dot,
                             const Eigen::MatrixBase<DerivedA>& qN_ddot, const Scalar& width = Scalar(0)) {
  return referenceRegressor(p, q, qN_dot, qN_dot, qN_ddot, width);
}

}  // namespace coopdyn
