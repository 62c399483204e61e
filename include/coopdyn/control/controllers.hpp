#pragma once
/// @file controllers.hpp
/// @brief Tracking controllers for the wheel coordinates q_N(t) of a reference
/// motion, built on the projected dynamics M_N q_N_ddot + C_N q_N_dot = Q_N
/// (eq. 4.4) and its regressor (regressor.hpp): computed torque, Slotine-Li
/// passivity-based, and adaptive Slotine-Li.
///
/// Conventions shared by the three: the tracking error is e = q_N - q_N_ref
/// (rad), gains are diagonal and given as 4-vectors in wheel order
/// [11, 21, 12, 22]. All evaluations are fixed-size and allocation-free; the
/// controllers never throw once constructed (the constructors validate the
/// model and the gains).
///
/// What a controller knows. r and l1 are the kinematics that define q_N and
/// T (robot_velocities.hpp); a controller's model is taken to have them right
/// (the regressor treats them as known geometry). Every other parameter may
/// be wrong: see mistunedParameters().
///
/// Passivity (eq. 4.5). With s = e_dot + Lambda e, q_Nr_dot = q_N_ref_dot -
/// Lambda e and the Slotine-Li law tau = Y(q, q_N_dot, q_Nr_dot, q_Nr_ddot)
/// theta_hat - K_D s, the closed loop is M_N s_dot + C_N s + K_D s = Y
/// (theta_hat - theta). The adaptive law theta_hat_dot = -Gamma Y^T s then
/// gives, for V = s^T M_N s / 2 + theta_err^T Gamma^-1 theta_err / 2 with
/// theta_err = theta_hat - theta, V_dot = -s^T K_D s <= 0, because
/// s^T (M_N_dot - 2 C_N) s = 0. Rolling resistance keeps this exact, sign()
/// and all, provided the controller's resistance columns use the plant's
/// direction function (sign, or tanh of the same width) of the actual wheel
/// speed: the resistance then cancels pointwise in Y theta, and V stays
/// continuous and non-increasing even where sign() jumps. A controller whose
/// width differs from the plant's leaves a residual s^T N f (sign_plant -
/// sign_model) that can make V grow near zero wheel speed (on the default
/// task, a 10 times wider tanh in the controller lets V rise by 1e-6 J), and
/// an exact sign in the controller against a regularised plant chatters where
/// a wheel passes through rest (CVODE then stops with CV_TOO_MUCH_WORK).

#include <cmath>
#include <string>

#include "coopdyn/core/errors.hpp"
#include "coopdyn/core/validation.hpp"
#include "coopdyn/paper/inverse_dynamics.hpp"
#include "coopdyn/core/parameters.hpp"
#include "coopdyn/paper/projected_dynamics.hpp"
#include "coopdyn/control/regressor.hpp"
#include "coopdyn/core/robot_velocities.hpp"
#include "coopdyn/core/rolling_resistance.hpp"
#include "coopdyn/core/scalar.hpp"
#include "coopdyn/core/types.hpp"

namespace coopdyn {

/// The reference motion of the wheels at one instant.
template <typename Scalar>
struct WheelReferenceT {
  WheelVectorT<Scalar> qN;       ///< reference wheel angles q_N_ref (4, rad)
  WheelVectorT<Scalar> qN_dot;   ///< reference wheel speeds (4, rad/s)
  WheelVectorT<Scalar> qN_ddot;  ///< reference wheel accelerations (4, rad/s^2)
};
using WheelReference = WheelReferenceT<double>;

/// The wheel angles q_N = [alpha_11, alpha_21, alpha_12, alpha_22] (4, rad)
/// picked out of q (9).
template <typename Derived>
WheelVectorT<typename Derived::Scalar> wheelAngles(const Eigen::MatrixBase<Derived>& q) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 9);
  WheelVectorT<typename Derived::Scalar> qN;
  qN << q(kAlpha11), q(kAlpha21), q(kAlpha12), q(kAlpha22);
  return qN;
}

/// A controller's wrong model of p: every dynamic parameter scaled by
/// 1 + fraction or 1 - fraction, signs alternating so the errors do not
/// cancel into a common scale: m0 +, m1 -, m11 +, I0z -, Iz1 +, Iz11 -,
/// Ix11 +, l -, l2 +, and per wheel f_ij, N_ij both + (wheels 11, 12) or
/// both - (21, 22), so N_ij f_ij is off by (1 +- fraction)^2. r and l1 are
/// kept: they are the kinematics the reference is written in.
template <typename Scalar>
ParametersT<Scalar> mistunedParameters(const ParametersT<Scalar>& p, const Scalar& fraction) {
  const Scalar up = Scalar(1) + fraction, down = Scalar(1) - fraction;
  ParametersT<Scalar> m = p;
  m.m0 = p.m0 * up;
  m.m1 = p.m1 * down;
  m.m11 = p.m11 * up;
  m.I0z = p.I0z * down;
  m.Iz1 = p.Iz1 * up;
  m.Iz11 = p.Iz11 * down;
  m.Ix11 = p.Ix11 * up;
  m.l = p.l * down;
  m.l2 = p.l2 * up;
  for (int i = 0; i < kNumWheels; ++i) {
    const Scalar s = (i % 2 == 0) ? up : down;
    m.f(i) = p.f(i) * s;
    m.N(i) = p.N(i) * s;
  }
  return m;
}

namespace detail {

template <typename Scalar>
void requirePositive(const char* name, const WheelVectorT<Scalar>& g) {
  for (int i = 0; i < kNumWheels; ++i) {
    const double v = scalarValue(g(i));
    if (!isFinitePositive(v)) {
      throw ParameterError(std::string(name) + "[" + std::to_string(i) + "]", mustBeFinitePositive(v));
    }
  }
}

template <typename Scalar>
void requireWidth(const Scalar& width) {
  const double w = scalarValue(width);
  if (!isFiniteNonNegative(w)) throw ParameterError("width", mustBeFiniteNonNegative(w));
}

}  // namespace detail

/// Computed-torque control (feedforward plus PD at the acceleration level):
/// tau = M_N^(q) (q_N_ref_ddot - K_d e_dot - K_p e) + C_N^(q, q_N_dot) q_N_dot
///       + N^ f^ sign(q_N_dot),
/// i.e. inverseDynamics() of the model at the commanded acceleration. With an
/// exact model the error obeys e_ddot + K_d e_dot + K_p e = 0.
template <typename Scalar>
class ComputedTorqueT {
 public:
  /// @param model the controller's parameters (validated, throws ParameterError)
  /// @param kp stiffness K_p (4, 1/s^2)
  /// @param kd damping K_d (4, 1/s)
  /// @param width the model's rolling-resistance regularisation (rad/s), 0 = sign
  ComputedTorqueT(const ParametersT<Scalar>& model, const WheelVectorT<Scalar>& kp,
                  const WheelVectorT<Scalar>& kd, const Scalar& width = Scalar(0))
      : model_(model), kp_(kp), kd_(kd), width_(width) {
    model_.validate();
    detail::requirePositive("kp", kp_);
    detail::requirePositive("kd", kd_);
    detail::requireWidth(width_);
  }

  /// Wheel torques tau (4, N m) at state (q (9), q_N_dot (4, rad/s)) for
  /// the reference ref. Allocation-free.
  template <typename DerivedQ, typename DerivedV>
  WheelVectorT<Scalar> torque(const Eigen::MatrixBase<DerivedQ>& q, const Eigen::MatrixBase<DerivedV>& qN_dot,
                              const WheelReferenceT<Scalar>& ref) const {
    const WheelVectorT<Scalar> e = wheelAngles(q) - ref.qN;
    const WheelVectorT<Scalar> e_dot = qN_dot - ref.qN_dot;
    const WheelVectorT<Scalar> command = ref.qN_ddot - kd_.cwiseProduct(e_dot) - kp_.cwiseProduct(e);
    return inverseDynamics(model_, q, qN_dot, command, width_);
  }

  /// The controller's (possibly wrong) model of the formation.
  const ParametersT<Scalar>& model() const { return model_; }

 private:
  ParametersT<Scalar> model_;
  WheelVectorT<Scalar> kp_, kd_;
  Scalar width_;
};

/// The Slotine-Li signals at one instant: the sliding variable
/// s = e_dot + Lambda e (4, rad/s) and the reference velocity and
/// acceleration q_Nr_dot = q_N_ref_dot - Lambda e (4, rad/s),
/// q_Nr_ddot = q_N_ref_ddot - Lambda e_dot (4, rad/s^2).
template <typename Scalar>
struct SlidingTermsT {
  WheelVectorT<Scalar> s;
  WheelVectorT<Scalar> qNr_dot;
  WheelVectorT<Scalar> qNr_ddot;
};

/// s, q_Nr_dot and q_Nr_ddot of the Slotine-Li controller (see SlidingTermsT).
/// @param lambda Lambda (4, 1/s)
template <typename Scalar, typename DerivedQ, typename DerivedV>
SlidingTermsT<Scalar> slidingTerms(const Eigen::MatrixBase<DerivedQ>& q,
                                   const Eigen::MatrixBase<DerivedV>& qN_dot,
                                   const WheelReferenceT<Scalar>& ref, const WheelVectorT<Scalar>& lambda) {
  const WheelVectorT<Scalar> e = wheelAngles(q) - ref.qN;
  const WheelVectorT<Scalar> e_dot = qN_dot - ref.qN_dot;
  SlidingTermsT<Scalar> t;
  t.s = e_dot + lambda.cwiseProduct(e);
  t.qNr_dot = ref.qN_dot - lambda.cwiseProduct(e);
  t.qNr_ddot = ref.qN_ddot - lambda.cwiseProduct(e_dot);
  return t;
}

/// Slotine-Li passivity-based control with a fixed model:
/// tau = M_N^(q) q_Nr_ddot + C_N^(q, q_N_dot) q_Nr_dot + N^ f^ sign(q_N_dot) - K_D s.
/// Evaluated through the closed forms in robot velocities,
/// T^T (K^ T q_Nr_ddot + C_nu^(q, T q_N_dot) T q_Nr_dot), not the regressor,
/// so the two are independent checks of each other.
template <typename Scalar>
class SlotineLiT {
 public:
  /// @param model the controller's parameters (validated)
  /// @param lambda Lambda (4, 1/s)
  /// @param kD K_D (4, N m s/rad)
  /// @param width the model's rolling-resistance regularisation (rad/s)
  SlotineLiT(const ParametersT<Scalar>& model, const WheelVectorT<Scalar>& lambda,
             const WheelVectorT<Scalar>& kD, const Scalar& width = Scalar(0))
      : model_(model), lambda_(lambda), kD_(kD), width_(width) {
    model_.validate();
    detail::requirePositive("lambda", lambda_);
    detail::requirePositive("kD", kD_);
    detail::requireWidth(width_);
  }

  /// Wheel torques tau (4, N m) at state (q (9), q_N_dot (4, rad/s)).
  /// Allocation-free.
  template <typename DerivedQ, typename DerivedV>
  WheelVectorT<Scalar> torque(const Eigen::MatrixBase<DerivedQ>& q, const Eigen::MatrixBase<DerivedV>& qN_dot,
                              const WheelReferenceT<Scalar>& ref) const {
    const SlidingTermsT<Scalar> t = slidingTerms(q, qN_dot, ref, lambda_);
    const FormationTerms<Scalar> terms(model_, q);
    const WheelVectorT<Scalar> nu = robotVelocities(model_, qN_dot);
    const WheelVectorT<Scalar> f = robotInertia(model_, terms) * robotVelocities(model_, t.qNr_ddot) +
                                   robotCoriolis(terms, nu) * robotVelocities(model_, t.qNr_dot);
    return wheelForces(model_, f) + rollingResistanceTorque(model_, qN_dot, width_) - kD_.cwiseProduct(t.s);
  }

  /// The controller's (possibly wrong) model of the formation.
  const ParametersT<Scalar>& model() const { return model_; }

 private:
  ParametersT<Scalar> model_;
  WheelVectorT<Scalar> lambda_, kD_;
  Scalar width_;
};

/// Adaptive Slotine-Li control (Slotine and Li's adaptive computed torque):
/// tau = Y(q, q_N_dot, q_Nr_dot, q_Nr_ddot) theta_hat - K_D s,
/// theta_hat_dot = -Gamma Y^T s.
/// The estimate theta_hat (10, regressor.hpp) is state the caller integrates
/// alongside the plant; the controller itself holds only gains and geometry.
template <typename Scalar>
class AdaptiveSlotineLiT {
 public:
  /// The controller's output at one instant.
  struct Output {
    WheelVectorT<Scalar> tau;                ///< wheel torques (4, N m)
    DynamicParametersT<Scalar> thetaHatDot;  ///< adaptation rate (10, theta's units per s)
  };

  /// @param geometry r and l1 are read (known kinematics); the rest is ignored
  /// @param lambda Lambda (4, 1/s)
  /// @param kD K_D (4, N m s/rad)
  /// @param gamma the diagonal of Gamma (10, > 0; theta's unit^2 / (J s))
  /// @param width the model's rolling-resistance regularisation (rad/s); match
  ///        the plant's for V_dot = -s^T K_D s to hold exactly
  AdaptiveSlotineLiT(const ParametersT<Scalar>& geometry, const WheelVectorT<Scalar>& lambda,
                     const WheelVectorT<Scalar>& kD, const DynamicParametersT<Scalar>& gamma,
                     const Scalar& width = Scalar(0))
      : geometry_(geometry), lambda_(lambda), kD_(kD), gamma_(gamma), width_(width) {
    geometry_.validate();
    detail::requirePositive("lambda", lambda_);
    detail::requirePositive("kD", kD_);
    detail::requireWidth(width_);
    for (int k = 0; k < kNumDynamicParameters; ++k) {
      const double v = scalarValue(gamma_(k));
      if (!isFinitePositive(v)) {
        throw ParameterError(std::string("gamma[") + dynamicParameterNames()[k] + "]", mustBeFinitePositive(v));
      }
    }
  }

  /// Torques and adaptation rate at state (q (9), q_N_dot (4, rad/s)) with
  /// the current estimate theta_hat (10). Allocation-free.
  template <typename DerivedQ, typename DerivedV, typename DerivedT>
  Output evaluate(const Eigen::MatrixBase<DerivedQ>& q, const Eigen::MatrixBase<DerivedV>& qN_dot,
                  const WheelReferenceT<Scalar>& ref, const Eigen::MatrixBase<DerivedT>& theta_hat) const {
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedT, kNumDynamicParameters);
    const SlidingTermsT<Scalar> t = slidingTerms(q, qN_dot, ref, lambda_);
    const RegressorT<Scalar> Y = referenceRegressor(geometry_, q, qN_dot, t.qNr_dot, t.qNr_ddot, width_);
    Output out;
    out.tau = Y * theta_hat - kD_.cwiseProduct(t.s);
    out.thetaHatDot = -gamma_.cwiseProduct(Y.transpose() * t.s);
    return out;
  }

  /// V = s^T M_N s / 2 + theta_err^T Gamma^-1 theta_err / 2 (J), the
  /// Lyapunov function of the closed loop, theta_err = theta_hat - theta(truth),
  /// M_N that of truth. Non-increasing along the closed loop (see the file
  /// comment). Allocation-free.
  template <typename DerivedQ, typename DerivedV, typename DerivedT>
  Scalar lyapunov(const ParametersT<Scalar>& truth, const Eigen::MatrixBase<DerivedQ>& q,
                  const Eigen::MatrixBase<DerivedV>& qN_dot, const WheelReferenceT<Scalar>& ref,
                  const Eigen::MatrixBase<DerivedT>& theta_hat) const {
    const SlidingTermsT<Scalar> t = slidingTerms(q, qN_dot, ref, lambda_);
    const WheelVectorT<Scalar> sigma = robotVelocities(truth, t.s);
    const Scalar kinetic =
        sigma.dot(robotInertia(truth, FormationTerms<Scalar>(truth, q)) * sigma) / Scalar(2);
    const DynamicParametersT<Scalar> err = theta_hat - dynamicParameters(truth);
    return kinetic + err.cwiseProduct(err).cwiseQuotient(gamma_).sum() / Scalar(2);
  }

  /// The diagonal of Gamma (10).
  const DynamicParametersT<Scalar>& gamma() const { return gamma_; }

 private:
  ParametersT<Scalar> geometry_;
  WheelVectorT<Scalar> lambda_, kD_;
  DynamicParametersT<Scalar> gamma_;
  Scalar width_;
};

using ComputedTorque = ComputedTorqueT<double>;
using SlotineLi = SlotineLiT<double>;
using AdaptiveSlotineLi = AdaptiveSlotineLiT<double>;
using SlidingTerms = SlidingTermsT<double>;

}  // namespace coopdyn
