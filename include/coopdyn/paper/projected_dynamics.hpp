#pragma once
/// @file projected_dynamics.hpp
/// @brief Dynamics in the controllable coordinates q_N in closed form
/// (eq. 4.1 to 4.4): M_N = D^T M D, C_N = D^T (M D_dot + C D) and the bias
/// C_N q_N_dot, M_N q_N_ddot + C_N q_N_dot = Q_N.
///
/// The closed forms are written in robot velocities nu = T q_N_dot
/// (robot_velocities.hpp): M_N = T^T K T and C_N = T^T C_nu T, where K and
/// C_nu depend on q only through phi - beta_1, phi - beta_2 and
/// beta_1 - beta_2. docs/model.md, "Closed forms", derives them.

#include <cmath>

#include "coopdyn/core/parameters.hpp"
#include "coopdyn/core/robot_velocities.hpp"
#include "coopdyn/core/types.hpp"

namespace coopdyn {

/// The shared sub-expressions of the projected dynamics at one q, named as in
/// the paper where it names them: a = m1 l2 l sin(phi - beta_1)/2,
/// b = m1 l2 l sin(phi - beta_2)/2 (Section 3). Two sin/cos pairs suffice:
/// beta_1 - beta_2 = (phi - beta_2) - (phi - beta_1).
template <typename Scalar>
struct FormationTerms {
  Scalar mu;          ///< m1 l2 (kg m)
  Scalar halfMass;    ///< (m0/2 + m1 + 2 m11)/2: half eq. 3.8's translation coefficient (kg)
  Scalar a;           ///< m1 l2 l sin(phi - beta_1)/2 (the paper's a, kg m^2)
  Scalar b;           ///< m1 l2 l sin(phi - beta_2)/2 (the paper's b, kg m^2)
  Scalar aCos;        ///< m1 l2 l cos(phi - beta_1)/2 (kg m^2)
  Scalar bCos;        ///< m1 l2 l cos(phi - beta_2)/2 (kg m^2)
  Scalar sinDelta;    ///< sin(beta_1 - beta_2)
  Scalar cosDelta;    ///< cos(beta_1 - beta_2)

  template <typename Derived>
  FormationTerms(const ParametersT<Scalar>& p, const Eigen::MatrixBase<Derived>& q) {
    using std::cos;
    using std::sin;
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 9);
    const Scalar s1 = sin(q(kPhi) - q(kBeta1)), c1 = cos(q(kPhi) - q(kBeta1));
    const Scalar s2 = sin(q(kPhi) - q(kBeta2)), c2 = cos(q(kPhi) - q(kBeta2));
    mu = p.m1 * p.l2;
    halfMass = (p.m0 / Scalar(2) + p.m1 + Scalar(2) * p.m11) / Scalar(2);
    const Scalar h = mu * p.l / Scalar(2);
    a = h * s1;
    b = h * s2;
    aCos = h * c1;
    bCos = h * c2;
    sinDelta = s2 * c1 - c2 * s1;
    cosDelta = c2 * c1 + s2 * s1;
  }
};

/// K(q) (4x4, SPD): the inertia in robot velocities, E = nu^T K nu / 2 on the
/// constraints (eq. 3.8 with q_dot = D q_N_dot). Rows/columns v_1, omega_1,
/// v_2, omega_2. Wheel spin adds 2 Iz11/r^2 to each v and 2 Iz11 l1^2/r^2 to
/// each omega.
template <typename Scalar>
WheelMatrixT<Scalar> robotInertia(const ParametersT<Scalar>& p, const FormationTerms<Scalar>& t) {
  const Scalar spin = Scalar(2) * p.Iz11 / (p.r * p.r);
  const Scalar beam = p.I0z / Scalar(4) + p.l * p.l * (p.m1 / Scalar(8) + p.m11 / Scalar(4));
  const Scalar heading = t.mu * p.l2 + Scalar(2) * p.m11 * p.l1 * p.l1 + p.Iz1 +
                         Scalar(2) * p.Ix11 + spin * p.l1 * p.l1;
  const Scalar cross = t.mu * t.sinDelta / Scalar(2);
  WheelMatrixT<Scalar> K;
  K(0, 0) = K(2, 2) = t.halfMass + spin;
  K(0, 1) = K(1, 0) = Scalar(0);
  K(2, 3) = K(3, 2) = Scalar(0);
  K(0, 2) = K(2, 0) = t.halfMass * t.cosDelta;
  K(0, 3) = K(3, 0) = -cross;
  K(1, 2) = K(2, 1) = cross;
  K(1, 1) = beam + heading - t.aCos;
  K(3, 3) = beam + heading + t.bCos;
  K(1, 3) = K(3, 1) = beam + (t.bCos - t.aCos) / Scalar(2);
  return K;
}

/// C_nu(q, nu) (4x4): C_N in robot velocities, C_N = T^T C_nu T. Linear in
/// the yaw rates omega_j, independent of the speeds v_j.
template <typename Scalar, typename Derived>
WheelMatrixT<Scalar> robotCoriolis(const FormationTerms<Scalar>& t,
                                   const Eigen::MatrixBase<Derived>& nu) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 4);
  const Scalar w1 = nu(1), w2 = nu(3);
  const Scalar h1 = t.mu * w1 / Scalar(2), h2 = t.mu * w2 / Scalar(2);
  const Scalar quarterA = t.a / Scalar(4), quarterB = t.b / Scalar(4);
  WheelMatrixT<Scalar> C;
  C << Scalar(0), h1, t.halfMass * t.sinDelta * w2, h2 * t.cosDelta,  //
      -h1, -quarterA * (w1 - w2), -h2 * t.cosDelta, quarterA * (w1 + w2) + Scalar(2) * quarterB * w2,
      -t.halfMass * t.sinDelta * w1, h1 * t.cosDelta, Scalar(0), h2,  //
      -h1 * t.cosDelta, -Scalar(2) * quarterA * w1 - quarterB * (w1 + w2), -h2, -quarterB * (w1 - w2);
  return C;
}

/// C_nu(q, nu) nu (4): the velocity-product forces in robot velocities,
/// written out so no matrix is formed.
template <typename Scalar, typename Derived>
WheelVectorT<Scalar> robotBias(const FormationTerms<Scalar>& t,
                               const Eigen::MatrixBase<Derived>& nu) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 4);
  const Scalar v1 = nu(0), w1 = nu(1), v2 = nu(2), w2 = nu(3);
  const Scalar half(0.5), quarter(0.25);
  const Scalar hmu = half * t.mu;
  WheelVectorT<Scalar> h;
  h(0) = hmu * (w1 * w1 + w2 * w2 * t.cosDelta) + t.halfMass * t.sinDelta * w2 * v2;
  h(1) = -quarter * t.a * (w1 * w1 - Scalar(2) * w1 * w2 - w2 * w2) + half * t.b * w2 * w2 -
         hmu * (w1 * v1 + w2 * v2 * t.cosDelta);
  h(2) = hmu * (w2 * w2 + w1 * w1 * t.cosDelta) - t.halfMass * t.sinDelta * w1 * v1;
  h(3) = -half * t.a * w1 * w1 - quarter * t.b * (w1 * w1 + Scalar(2) * w1 * w2 - w2 * w2) -
         hmu * (w1 * v1 * t.cosDelta + w2 * v2);
  return h;
}

/// M_N(q) = D^T M D (4x4, symmetric positive definite), eq. 4.3, in closed form.
template <typename Scalar, typename Derived>
WheelMatrixT<Scalar> projectedMassMatrix(const ParametersT<Scalar>& p,
                                         const Eigen::MatrixBase<Derived>& q) {
  return wheelSpaceMatrix(p, robotInertia(p, FormationTerms<Scalar>(p, q)));
}

/// C_N(q, q_N_dot) = D^T (M D_dot + C D) (4x4), eq. 4.3, in closed form.
/// M_N_dot - 2 C_N is skew-symmetric (eq. 4.5).
template <typename Scalar, typename DerivedQ, typename DerivedV>
WheelMatrixT<Scalar> projectedCoriolisMatrix(const ParametersT<Scalar>& p,
                                             const Eigen::MatrixBase<DerivedQ>& q,
                                             const Eigen::MatrixBase<DerivedV>& qN_dot) {
  return wheelSpaceMatrix(p, robotCoriolis(FormationTerms<Scalar>(p, q), robotVelocities(p, qN_dot)));
}

/// The bias C_N(q, q_N_dot) q_N_dot (4, N m), eq. 4.4, in closed form.
template <typename Scalar, typename DerivedQ, typename DerivedV>
WheelVectorT<Scalar> projectedBias(const ParametersT<Scalar>& p,
                                   const Eigen::MatrixBase<DerivedQ>& q,
                                   const Eigen::MatrixBase<DerivedV>& qN_dot) {
  return wheelForces(p, robotBias(FormationTerms<Scalar>(p, q), robotVelocities(p, qN_dot)));
}

}  // namespace coopdyn
