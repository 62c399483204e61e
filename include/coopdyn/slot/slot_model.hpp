#pragma once
/// @file slot_model.hpp
/// @brief The pin and slot (docs/model.md, "The pin and slot"): robot 1
/// holds the beam on a pin at A_1, robot 2's pin slides in a frictionless
/// slot along the beam with an optional spring and damper, so d = |A_1 A_2|
/// is a coordinate and every wheel speed is a motion (four degrees of
/// freedom, no internal force).
///
///     const coopdyn::slot::SlotModel model(p);                 // validates p once
///     const coopdyn::slot::SlotState s = model.at(q, qN_dot);   // q has 10 entries
///     const coopdyn::WheelVector tau = s.inverseDynamics(qN_ddot);
///
/// In robot velocities nu = T q_N_dot = (v_1, omega_1, v_2, omega_2) the
/// equations of motion are
///
///     T^-T (tau - N f sign(q_N_dot)) = K(q) nu_dot + C_nu(q, nu) nu + S g,
///
/// with K the inertia (E = nu^T K nu / 2), C_nu the velocity products
/// (K_dot - 2 C_nu skew-symmetric), S = k (d - l) + c d_dot the slot force
/// (N, tension positive) and g = (c_1, 0, -c_2, 0), d_dot = g . nu. Robot j
/// contributes diag(theta_translation, theta_yaw) and its gyroscopic terms;
/// the beam contributes B^T M_b B to K (B of beam_velocity_map.hpp,
/// M_b = diag(m0, m0, I0z)) and B^T (M_b B_dot + S_b(phi_dot) B) to C_nu,
/// S_b the skew term of the beam's rotating frame.
///
/// The state refers to its model (model_base.hpp): it must not outlive it.

#include <type_traits>

#include "coopdyn/core/friction_demand.hpp"
#include "coopdyn/core/formation_rates.hpp"
#include "coopdyn/core/inline.hpp"
#include "coopdyn/core/model_base.hpp"
#include "coopdyn/core/parameters.hpp"
#include "coopdyn/core/robot_dynamic_forces.hpp"
#include "coopdyn/core/robot_velocities.hpp"
#include "coopdyn/core/rolling_resistance.hpp"
#include "coopdyn/core/sin_cos.hpp"
#include "coopdyn/core/types.hpp"
#include "coopdyn/core/wheel_regressor.hpp"
#include "coopdyn/slot/beam_velocity_map.hpp"
#include "coopdyn/slot/coordinates.hpp"
#include "coopdyn/slot/dynamic_parameters.hpp"
#include "coopdyn/slot/slot_forces.hpp"

namespace coopdyn {
namespace slot {
template <typename Scalar>
class SlotModelT;
template <typename Scalar>
class SlotStateT;
}  // namespace slot

/// The pin and slot's sizes and types (model_base.hpp).
template <typename S>
struct ModelTraits<slot::SlotModelT<S>> {
  using Scalar = S;
  using State = slot::SlotStateT<S>;
  using Options = EvaluationOptionsT<S>;
  using Forces = slot::SlotForcesT<S>;
  using ForwardSolution = ForwardSolutionT<S, 0>;
  template <typename NewScalar>
  using Rebind = slot::SlotModelT<NewScalar>;
  static constexpr const char* kName = "slot";
  static constexpr int kNumCoordinates = slot::kNumSlotCoordinates;
  static constexpr int kNumDegreesOfFreedom = 4;
  static constexpr int kNumInternalForces = 0;
  static constexpr int kNumConstraints = 6;
  static constexpr int kNumDynamicParameters = slot::kNumDynamicParameters;
};

namespace slot {

/// The pin and slot for one set of parameters: keeps theta (dynamic_parameters.hpp).
template <typename Scalar>
class SlotModelT : public ModelBase<SlotModelT<Scalar>> {
  using Base = ModelBase<SlotModelT<Scalar>>;

 public:
  using Base::kNoThrow;
  using typename Base::Theta;

  /// Validates p (ParametersT::validate(): throws ParameterError naming the
  /// field, slot_stiffness and slot_damping included) and keeps theta.
  explicit SlotModelT(const ParametersT<Scalar>& p)
      : SlotModelT(Base::validated(p), typename Base::UncheckedTag{}) {}

  /// theta (11): the dynamic parameters, Y theta = tau (dynamic_parameters.hpp).
  const Theta& theta() const noexcept { return theta_; }

 private:
  friend Base;
  SlotModelT(const ParametersT<Scalar>& p, typename Base::UncheckedTag) noexcept(kNoThrow)
      : Base(p), theta_(slot::dynamicParameters(p)) {}

  Theta theta_;
};

/// One evaluation of the pin and slot at (q, q_N_dot): the geometry, nu,
/// phi_dot, d_dot, B, B_dot, the beam's velocity, K, the velocity-product
/// forces and the slot force are computed once, on construction.
template <typename Scalar>
class SlotStateT {
 public:
  using Model = SlotModelT<Scalar>;
  using Options = EvaluationOptionsT<Scalar>;
  using Forces = SlotForcesT<Scalar>;
  using ForwardSolution = ForwardSolutionT<Scalar, 0>;
  using Configuration = typename Model::Configuration;
  using Regressor = typename Model::Regressor;
  using Theta = typename Model::Theta;
  using InternalVector = typename Model::InternalVector;
  using InternalForceTorques = typename Model::InternalForceTorques;
  using ConstraintResidual = typename Model::ConstraintResidual;
  static constexpr bool kNoThrow = Model::kNoThrow;

  /// Always inlined: what a caller does not read is then dead code.
  template <typename DerivedQ, typename DerivedV>
  COOPDYN_INLINE SlotStateT(const Model& model, const Eigen::MatrixBase<DerivedQ>& q,
                            const Eigen::MatrixBase<DerivedV>& qN_dot) noexcept(kNoThrow)
      : model_(&model),
        geometry_(q, model.parameters().l),
        phi_(q(kPhi)),
        beta1_(q(kBeta1)),
        beta2_(q(kBeta2)),
        qN_dot_(qN_dot),
        nu_(coopdyn::robotVelocities(model.parameters(), qN_dot)),
        map_(BeamVelocityMapT<Scalar>::at(geometry_)) {
    const SlotGeometryT<Scalar>& g = geometry_;
    const Theta& theta = model.theta();
    const Scalar v1 = nu_(0), v2 = nu_(2);
    beam_velocity_ = map_.apply(v1, v2);
    d_dot_ = v1 * g.c1 - v2 * g.c2;
    map_rate_ =
        BeamVelocityMapT<Scalar>::rate(g, Scalar(nu_(1) - phiDot()), Scalar(nu_(3) - phiDot()), d_dot_);
    slot_force_ = theta(kThetaStiffness) * (g.d - model.parameters().l) + theta(kThetaDamping) * d_dot_;

    // K = diag(translation, yaw, translation, yaw) + B^T M_b B on (v_1, v_2).
    const Scalar m0 = theta(kThetaBeamMass), I0z = theta(kThetaBeamInertia);
    K_.setZero();
    K_(0, 0) = theta(kThetaTranslation) + m0 * (map_.e1 * map_.e1 + map_.n1 * map_.n1) +
               I0z * map_.turn1 * map_.turn1;
    K_(2, 2) = theta(kThetaTranslation) + m0 * map_.n2 * map_.n2 + I0z * map_.turn2 * map_.turn2;
    K_(0, 2) = K_(2, 0) = m0 * map_.n1 * map_.n2 + I0z * map_.turn1 * map_.turn2;
    K_(1, 1) = K_(3, 3) = theta(kThetaYaw);
    h_ = velocityProducts(nu_, theta);
  }

  /// The model this state was evaluated from (it must outlive the state).
  const Model& model() const noexcept { return *model_; }
  /// q_N_dot (4, rad/s).
  const WheelVectorT<Scalar>& qN_dot() const noexcept { return qN_dot_; }
  /// nu = T q_N_dot (4): [v_1, omega_1, v_2, omega_2].
  const WheelVectorT<Scalar>& robotVelocities() const noexcept { return nu_; }
  /// The geometry: cos, sin of gamma_j = beta_j - phi, d, 1/d, lambda = l/(2 d).
  const SlotGeometryT<Scalar>& geometry() const noexcept { return geometry_; }
  /// K(q) (4x4, SPD for d != 0): the inertia in robot velocities, E = nu^T K nu / 2.
  const WheelMatrixT<Scalar>& robotInertia() const noexcept { return K_; }
  /// phi_dot (rad/s) = (v_1 sin gamma_1 - v_2 sin gamma_2) / d.
  const Scalar& phiDot() const noexcept { return beam_velocity_(2); }
  /// d_dot (m/s) = v_1 cos gamma_1 - v_2 cos gamma_2: how fast robot 2's pin slides.
  const Scalar& distanceRate() const noexcept { return d_dot_; }
  /// S = k (d - l) + c d_dot (N, tension positive): the spring and damper's
  /// force; robot 2's pin pushes the beam at A_2 with F_2 . e(phi) = -S.
  const Scalar& slotForce() const noexcept { return slot_force_; }

  /// M_N = T^T K T (4x4, kg m^2, symmetric positive definite for d != 0).
  WheelMatrixT<Scalar> massMatrix() const noexcept(kNoThrow) {
    return coopdyn::wheelSpaceMatrix(model_->parameters(), K_);
  }

  /// C_N = T^T C_nu T (4x4, N m s): the velocity products, C_N q_N_dot the
  /// velocity part of bias(); M_N_dot - 2 C_N is skew-symmetric.
  WheelMatrixT<Scalar> coriolisMatrix() const noexcept(kNoThrow) {
    const Theta& theta = model_->theta();
    WheelMatrixT<Scalar> C;
    for (int k = 0; k < 4; ++k) {
      C.col(k) = velocityProducts(WheelVectorT<Scalar>::Unit(k), theta);
    }
    return coopdyn::wheelSpaceMatrix(model_->parameters(), C);
  }

  /// T^T (C_nu nu + S g) (4, N m): the torques at q_N_ddot = 0 without
  /// rolling resistance, the velocity products and the spring and damper.
  WheelVectorT<Scalar> bias() const noexcept(kNoThrow) {
    return coopdyn::wheelForces(model_->parameters(),
                                WheelVectorT<Scalar>(h_ + slot_force_ * slotDirection()));
  }

  /// T^T S g (4, N m): the part of bias() the spring and damper exert;
  /// q_N_dot . elementTorques() = S d_dot = dV/dt + c d_dot^2, so
  /// dE/dt = power(Q_N) - q_N_dot . elementTorques().
  WheelVectorT<Scalar> elementTorques() const noexcept(kNoThrow) {
    return coopdyn::wheelForces(model_->parameters(), WheelVectorT<Scalar>(slot_force_ * slotDirection()));
  }

  /// N_ij f_ij sign(alpha_ij_dot) (4, N m), or its tanh law (options.resistance_width, rad/s).
  WheelVectorT<Scalar> resistanceTorque(const Options& options = Options{}) const noexcept(kNoThrow) {
    WheelVectorT<Scalar> R;
    for (int i = 0; i < kNumWheels; ++i) {
      R(i) = model_->theta()(kThetaResistance11 + i) *
             resistanceDirection(Scalar(qN_dot_(i)), options.resistance_width);
    }
    return R;
  }

  /// Q_N = tau - resistanceTorque() (4, N m), eq. 4.3.
  template <typename DerivedT>
  WheelVectorT<Scalar> generalizedForces(const Eigen::MatrixBase<DerivedT>& tau,
                                         const Options& options = Options{}) const noexcept(kNoThrow) {
    return tau - resistanceTorque(options);
  }

  /// W (4x0): the pin and slot has no internal force.
  InternalForceTorques internalForceTorques() const noexcept { return InternalForceTorques(); }

  /// tau = T^T (K nu_dot + C_nu nu + S g) + N f sign(q_N_dot) (4, N m), nu_dot = T q_N_ddot.
  /// @param qN_ddot wheel accelerations (4, rad/s^2); every one is a motion
  /// @param options the model's evaluation options (e.g. resistance_width, rad/s)
  template <typename DerivedA>
  COOPDYN_INLINE WheelVectorT<Scalar> inverseDynamics(const Eigen::MatrixBase<DerivedA>& qN_ddot,
                                                      const Options& options = Options{}) const
      noexcept(kNoThrow) {
    const ParametersT<Scalar>& p = model_->parameters();
    const WheelVectorT<Scalar> nu_dot = coopdyn::robotVelocities(p, qN_ddot);
    const WheelVectorT<Scalar> f =
        coopdyn::robotDynamicForces(K_, nu_dot, h_) + slot_force_ * slotDirection();
    return coopdyn::wheelForces(p, f) + resistanceTorque(options);
  }

  /// Solves K nu_dot = T^-T Q_N - C_nu nu - S g: the yaw rows are decoupled
  /// (a pin passes no moment), the 2x2 speed block by Cramer's rule (SPD:
  /// its diagonal holds each robot's own mass). No internal forces.
  /// @param tau wheel driving torques (4, N m)
  /// @param options the model's evaluation options (e.g. resistance_width, rad/s)
  template <typename DerivedT>
  COOPDYN_INLINE ForwardSolution forwardSolution(const Eigen::MatrixBase<DerivedT>& tau,
                                                 const Options& options = Options{}) const
      noexcept(kNoThrow) {
    const ParametersT<Scalar>& p = model_->parameters();
    const WheelVectorT<Scalar> rhs =
        coopdyn::robotForces(p, generalizedForces(tau, options)) - h_ - slot_force_ * slotDirection();
    const Scalar K00 = K_(0, 0), K02 = K_(0, 2), K22 = K_(2, 2);
    const Scalar inverseDet = Scalar(1) / (K00 * K22 - K02 * K02);
    const WheelVectorT<Scalar> nu_dot((K22 * rhs(0) - K02 * rhs(2)) * inverseDet, rhs(1) / K_(1, 1),
                                      (K00 * rhs(2) - K02 * rhs(0)) * inverseDet, rhs(3) / K_(3, 3));
    ForwardSolution out;
    out.qN_ddot = coopdyn::wheelSpeeds(p, nu_dot);
    return out;
  }

  /// q_N_ddot (4, rad/s^2) under torques tau: forwardSolution(tau, options).qN_ddot.
  template <typename DerivedT>
  WheelVectorT<Scalar> forwardDynamics(const Eigen::MatrixBase<DerivedT>& tau,
                                       const Options& options = Options{}) const noexcept(kNoThrow) {
    return forwardSolution(tau, options).qN_ddot;
  }

  /// E = nu^T K nu / 2 (J): the bodies' kinetic energy along generalizedVelocity().
  Scalar kineticEnergy() const noexcept(kNoThrow) { return nu_.dot(K_ * nu_) / Scalar(2); }

  /// V = k (d - l)^2 / 2 (J): the energy stored in the slot's spring.
  Scalar springEnergy() const noexcept(kNoThrow) {
    const Scalar stretch = geometry_.d - model_->parameters().l;
    return model_->theta()(kThetaStiffness) * stretch * stretch / Scalar(2);
  }

  /// dE/dt (W) = nu . (K nu_dot + C_nu nu), since nu^T C_nu nu = nu^T K_dot nu / 2.
  /// Along a motion under tau: dE/dt + dV/dt + c d_dot^2 = tau . q_N_dot - resistance power.
  template <typename DerivedA>
  Scalar kineticEnergyRate(const Eigen::MatrixBase<DerivedA>& qN_ddot) const noexcept(kNoThrow) {
    return nu_.dot(K_ * coopdyn::robotVelocities(model_->parameters(), qN_ddot) + h_);
  }

  /// tau . q_N_dot (W): the power of the wheel torques.
  template <typename DerivedT>
  Scalar power(const Eigen::MatrixBase<DerivedT>& tau) const noexcept(kNoThrow) {
    return tau.dot(qN_dot_);
  }

  /// q_dot (10): M_dot = (v_1 e(beta_1) + v_2 e(beta_2))/2, phi_dot,
  /// beta_j_dot = omega_j, the wheel rates and d_dot. Takes the sin/cos
  /// pairs of beta_1, beta_2.
  Configuration generalizedVelocity() const noexcept(kNoThrow) {
    Configuration qd;
    writeSharedVelocityRows(nu_, qN_dot_, beta1_, beta2_, qd);
    qd(kPhi) = phiDot();
    qd(kDistance) = d_dot_;
    return qd;
  }

  /// q_ddot (10) along a motion with accelerations q_N_ddot: the time
  /// derivative of generalizedVelocity(); phi_ddot and d_ddot from
  /// d/dt (B (v_1, v_2)) and d/dt (g . nu).
  template <typename DerivedA>
  Configuration generalizedAcceleration(const Eigen::MatrixBase<DerivedA>& qN_ddot) const noexcept(kNoThrow) {
    const SlotGeometryT<Scalar>& g = geometry_;
    const WheelVectorT<Scalar> a = coopdyn::robotVelocities(model_->parameters(), qN_ddot);
    const Scalar v1 = nu_(0), w1 = nu_(1), v2 = nu_(2), w2 = nu_(3);
    const Scalar gamma1_dot = w1 - phiDot(), gamma2_dot = w2 - phiDot();
    Configuration qdd;
    writeSharedAccelerationRows(nu_, a, qN_ddot, beta1_, beta2_, qdd);
    qdd(kPhi) = map_.turn1 * a(0) + map_.turn2 * a(2) + map_rate_.turn1 * v1 + map_rate_.turn2 * v2;
    qdd(kDistance) = a(0) * g.c1 - a(2) * g.c2 - v1 * g.s1 * gamma1_dot + v2 * g.s2 * gamma2_dot;
    return qdd;
  }

  /// J(q) q_dot (6) for any q_dot (10): per robot j, A_j_dot - v_j e(beta_j)
  /// (2, m/s, world x and y) and beta_j_dot - omega_j (rad/s), with
  /// A_1,2_dot = M_dot +- (d_dot/2) e(phi) +- (d/2) phi_dot n(phi) and v_j,
  /// omega_j from q_dot's wheel rates; rows [robot 1: x, y, heading; robot 2:
  /// x, y, heading]. Zero on generalizedVelocity().
  template <typename DerivedV>
  ConstraintResidual constraintResidual(const Eigen::MatrixBase<DerivedV>& q_dot) const noexcept(kNoThrow) {
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedV, kNumSlotCoordinates);
    const ParametersT<Scalar>& p = model_->parameters();
    const WheelVectorT<Scalar> wheel_rates(q_dot(kAlpha11), q_dot(kAlpha21), q_dot(kAlpha12),
                                           q_dot(kAlpha22));
    const WheelVectorT<Scalar> nu = coopdyn::robotVelocities(p, wheel_rates);
    Scalar sp, cp, sb1, cb1, sb2, cb2;
    sinCos(phi_, sp, cp);
    sinCos2(beta1_, beta2_, sb1, cb1, sb2, cb2);
    const Scalar half(0.5);
    // The ends' velocity relative to M: (d_dot/2) e(phi) + (d/2) phi_dot n(phi).
    const Scalar rx = half * (q_dot(kDistance) * cp - geometry_.d * q_dot(kPhi) * sp);
    const Scalar ry = half * (q_dot(kDistance) * sp + geometry_.d * q_dot(kPhi) * cp);
    ConstraintResidual out;
    out(0) = q_dot(kXM) + rx - nu(0) * cb1;
    out(1) = q_dot(kYM) + ry - nu(0) * sb1;
    out(2) = q_dot(kBeta1) - nu(1);
    out(3) = q_dot(kXM) - rx - nu(2) * cb2;
    out(4) = q_dot(kYM) - ry - nu(2) * sb2;
    out(5) = q_dot(kBeta2) - nu(3);
    return out;
  }

  /// Size 0: every wheel speed is a motion of the pin and slot.
  InternalVector speedResidual() const noexcept { return InternalVector(); }
  /// Size 0: every wheel acceleration keeps the speeds feasible.
  template <typename DerivedA>
  InternalVector accelerationResidual(const Eigen::MatrixBase<DerivedA>&) const noexcept {
    return InternalVector();
  }
  /// q_N_dot itself: every wheel speed is feasible.
  WheelVectorT<Scalar> feasibleWheelSpeeds() const noexcept(kNoThrow) { return qN_dot_; }
  /// q_N_ddot itself: every wheel acceleration is feasible.
  template <typename DerivedA>
  WheelVectorT<Scalar> feasibleAcceleration(const Eigen::MatrixBase<DerivedA>& qN_ddot) const
      noexcept(kNoThrow) {
    return qN_ddot;
  }

  /// The forces of the motion with accelerations q_N_ddot, by Newton-Euler
  /// of the bodies. Beam, with W = M_b a_b + S_b u its momentum rate in its
  /// own frame (force along e(phi), along n(phi), moment about G):
  /// F_2 . e = -S, F_1 . e = W_e + S, F_2 . n = lambda W_n - W_phi / d,
  /// F_1 . n = W_n - F_2 . n. Robots as the pinned beam's (docs/model.md):
  /// along e(beta_j), about A_j and across. The torques tau_ij = Iz11
  /// alpha_ij_ddot + r Fx_ij + N_ij f_ij sign(alpha_ij_dot) are inverseDynamics().
  /// Takes one more sin/cos pair, that of phi, for the world-frame F_j.
  template <typename DerivedA>
  Forces forces(const Eigen::MatrixBase<DerivedA>& qN_ddot, const Options& options = Options{}) const
      noexcept(kNoThrow) {
    static_cast<void>(options);  // the forces do not depend on the resistance law
    const ParametersT<Scalar>& p = model_->parameters();
    const SlotGeometryT<Scalar>& g = geometry_;
    const Theta& theta = model_->theta();
    const WheelVectorT<Scalar> a = coopdyn::robotVelocities(p, qN_ddot);
    const BeamVelocityT<Scalar> W = beamMomentumRate(a(0), a(2), theta);
    const Scalar S = slot_force_;
    const Scalar F1e = W(0) + S, F2e = -S;
    const Scalar F2n = g.lambda * W(1) - W(2) * g.inverse_d;
    const Scalar F1n = W(1) - F2n;

    const Scalar half(0.5);
    const Scalar mass = p.m1 + Scalar(2) * p.m11;  // without the wheels' spin, which acts through tau
    const Scalar mu = theta(kThetaOffset);
    const Scalar yaw = p.Iz1 + mu * p.l2 + Scalar(2) * p.Ix11 + Scalar(2) * p.m11 * p.l1 * p.l1;
    const Scalar c[2] = {g.c1, g.c2}, sn[2] = {g.s1, g.s2};
    const Scalar Fe[2] = {F1e, F2e}, Fn[2] = {F1n, F2n};
    Forces out;
    for (int j = 0; j < 2; ++j) {
      const Scalar v = nu_(2 * j), w = nu_(2 * j + 1), v_dot = a(2 * j), w_dot = a(2 * j + 1);
      const Scalar along = Fe[j] * c[j] + Fn[j] * sn[j];    // F_j . e(beta_j)
      const Scalar across = -Fe[j] * sn[j] + Fn[j] * c[j];  // F_j . n(beta_j)
      const Scalar sum = along + mass * v_dot + mu * w * w;
      const Scalar difference = (yaw * w_dot - mu * v * w) / p.l1;
      out.Fx(2 * j) = half * (sum + difference);
      out.Fx(2 * j + 1) = half * (sum - difference);
      out.Fy(j) = across + mass * v * w - mu * w_dot;
    }
    Scalar sp, cp;
    sinCos(phi_, sp, cp);
    out.F1 << F1e * cp - F1n * sp, F1e * sp + F1n * cp;
    out.F2 << F2e * cp - F2n * sp, F2e * sp + F2n * cp;
    out.slot_force = S;
    out.mu = coopdyn::wheelFrictionDemand(p, out.Fx, out.Fy);
    return out;
  }

  /// The Slotine-Li regressor Y (4 x 11, N m per unit of theta):
  /// Y theta = M_N q_Nr_ddot + C_N q_Nr_dot + T^T S g + N f sign(q_N_dot),
  /// C_N of coriolisMatrix() at the state's q_N_dot; column k is T^T of the
  /// robot-space forces with theta_k = 1 and the others 0.
  /// @param qNr_dot reference wheel speeds (4, rad/s)
  /// @param qNr_ddot reference wheel accelerations (4, rad/s^2)
  /// @param options the model's evaluation options (e.g. resistance_width, rad/s)
  template <typename DerivedR, typename DerivedA>
  Regressor referenceRegressor(const Eigen::MatrixBase<DerivedR>& qNr_dot,
                               const Eigen::MatrixBase<DerivedA>& qNr_ddot,
                               const Options& options = Options{}) const noexcept(kNoThrow) {
    const ParametersT<Scalar>& p = model_->parameters();
    const WheelVectorT<Scalar> nu_r = coopdyn::robotVelocities(p, qNr_dot);
    const WheelVectorT<Scalar> nu_r_dot = coopdyn::robotVelocities(p, qNr_ddot);
    const SlotGeometryT<Scalar>& g = geometry_;
    const Scalar zero(0);
    const Scalar w1 = nu_(1), w2 = nu_(3);
    // Robot-space columns for theta 0..6.
    Eigen::Matrix<Scalar, 4, kThetaResistance11> Yr;
    Yr.col(kThetaTranslation) << nu_r_dot(0), zero, nu_r_dot(2), zero;
    Yr.col(kThetaYaw) << zero, nu_r_dot(1), zero, nu_r_dot(3);
    Yr.col(kThetaOffset) << w1 * nu_r(1), -w1 * nu_r(0), w2 * nu_r(3), -w2 * nu_r(2);
    const BeamVelocityT<Scalar> u_r = map_.apply(nu_r(0), nu_r(2));
    const BeamVelocityT<Scalar> a_r =
        map_.apply(nu_r_dot(0), nu_r_dot(2)) + map_rate_.apply(nu_r(0), nu_r(2));
    const Scalar rate = phiDot();
    const Eigen::Matrix<Scalar, 2, 1> mass =
        map_.transposeApply(BeamVelocityT<Scalar>(a_r(0) - rate * u_r(1), a_r(1) + rate * u_r(0), zero));
    const Eigen::Matrix<Scalar, 2, 1> inertia =
        map_.transposeApply(BeamVelocityT<Scalar>(zero, zero, a_r(2)));
    Yr.col(kThetaBeamMass) << mass(0), zero, mass(1), zero;
    Yr.col(kThetaBeamInertia) << inertia(0), zero, inertia(1), zero;
    Yr.col(kThetaStiffness) = (g.d - p.l) * slotDirection();
    Yr.col(kThetaDamping) = d_dot_ * slotDirection();
    return wheelRegressor(p, Yr, qN_dot_, options.resistance_width);
  }

  /// The inverse-dynamics regressor Y(q, q_N_dot, q_N_ddot) (4 x 11):
  /// Y theta = inverseDynamics(qN_ddot, options).
  template <typename DerivedA>
  Regressor regressor(const Eigen::MatrixBase<DerivedA>& qN_ddot, const Options& options = Options{}) const
      noexcept(kNoThrow) {
    return referenceRegressor(qN_dot_, qN_ddot, options);
  }

 private:
  /// g = (c_1, 0, -c_2, 0): d_dot = g . nu, and S g the slot force in robot space.
  WheelVectorT<Scalar> slotDirection() const noexcept(kNoThrow) {
    return WheelVectorT<Scalar>(geometry_.c1, Scalar(0), -geometry_.c2, Scalar(0));
  }

  /// The beam's momentum rate W (force along e(phi), along n(phi), moment
  /// about G) when the speeds change at v_1_dot, v_2_dot:
  /// W = M_b (B v_dot + B_dot v) + m0 phi_dot (-u_n, u_e, 0).
  BeamVelocityT<Scalar> beamMomentumRate(const Scalar& v1_dot, const Scalar& v2_dot, const Theta& theta) const
      noexcept(kNoThrow) {
    const BeamVelocityT<Scalar> a = map_.apply(v1_dot, v2_dot) + map_rate_.apply(nu_(0), nu_(2));
    const Scalar m0 = theta(kThetaBeamMass), rate = phiDot();
    return BeamVelocityT<Scalar>(m0 * (a(0) - rate * beam_velocity_(1)),
                                 m0 * (a(1) + rate * beam_velocity_(0)), theta(kThetaBeamInertia) * a(2));
  }

  /// C_nu(q, nu) x (4: N, N m, N, N m) for robot velocities x: the robots'
  /// gyroscopic terms C_r(nu) x, C_r = [0, mu omega_j; -mu omega_j, 0] per
  /// robot, and the beam's B^T (M_b B_dot x_v + m0 phi_dot (-(B x_v)_n,
  /// (B x_v)_e, 0)), with B_dot and phi_dot of the state's nu. K_dot - 2 C_nu
  /// is skew-symmetric; C_nu nu = h.
  COOPDYN_INLINE WheelVectorT<Scalar> velocityProducts(const WheelVectorT<Scalar>& x,
                                                       const Theta& theta) const noexcept(kNoThrow) {
    const Scalar mu = theta(kThetaOffset), m0 = theta(kThetaBeamMass);
    const BeamVelocityT<Scalar> u = map_.apply(x(0), x(2));
    const BeamVelocityT<Scalar> a = map_rate_.apply(x(0), x(2));
    const Scalar rate = phiDot();
    const Eigen::Matrix<Scalar, 2, 1> beam = map_.transposeApply(BeamVelocityT<Scalar>(
        m0 * (a(0) - rate * u(1)), m0 * (a(1) + rate * u(0)), theta(kThetaBeamInertia) * a(2)));
    return WheelVectorT<Scalar>(mu * nu_(1) * x(1) + beam(0), -mu * nu_(1) * x(0),
                                mu * nu_(3) * x(3) + beam(1), -mu * nu_(3) * x(2));
  }

  const Model* model_;
  SlotGeometryT<Scalar> geometry_;
  Scalar phi_, beta1_, beta2_;
  WheelVectorT<Scalar> qN_dot_;
  WheelVectorT<Scalar> nu_;
  BeamVelocityMapT<Scalar> map_;
  BeamVelocityMapT<Scalar> map_rate_;
  BeamVelocityT<Scalar> beam_velocity_;  ///< (u_e, u_n, phi_dot)
  Scalar d_dot_;
  Scalar slot_force_;
  WheelMatrixT<Scalar> K_;
  WheelVectorT<Scalar> h_;  ///< C_nu nu (4: N, N m, N, N m)
};

using SlotModel = SlotModelT<double>;
using SlotState = SlotStateT<double>;

}  // namespace slot
}  // namespace coopdyn
