#pragma once
/// @file pinned_model.hpp
/// @brief The pinned beam as a model you hold, in the shape of the paper's
/// PaperModelT / PaperStateT (paper/paper_model.hpp) and Pinocchio's
/// Model/Data split: PinnedModelT is built once from the parameters
/// (validated once; it keeps the constant inertias of RobotInertiasT), and
/// PinnedStateT is one evaluation at (q, q_N_dot) that computes the shared
/// terms once: the sin/cos pairs of gamma_j = beta_j - phi, nu = T q_N_dot,
/// phi_dot, K(q), h(q, nu), the feasibility row g, its bias b and whether the
/// state is on the perpendicular set. Every member reads them
/// (docs/model.md, "The pinned beam").
///
///     const coopdyn::pinned::PinnedModel model(p);               // validates p, throws ParameterError
///     const coopdyn::pinned::PinnedState s = model.at(q, qN_dot);  // one evaluation per state
///     const coopdyn::WheelVector tau = s.inverseDynamics(qN_ddot);  // zero internal force
///     const coopdyn::pinned::Forces F = s.forces(qN_ddot, 0.0);
///
/// The free functions (pinned::inverseDynamics(p, ...), pinned::forces(p,
/// ...), ...) are one-line wrappers over these classes.
///
/// Evaluation is fixed-size and allocation-free; for double and float it is
/// noexcept. A PinnedStateT refers to its model: it must not outlive it.
/// The class meets the model contract (docs/model-contract.md,
/// core/model_base.hpp).
///
/// Where PaperStateT's names are kept and the physics differs: the pinned
/// beam's equations of motion in wheel speeds are
///     M_N q_N_ddot + bias + s w = Q_N,   w . q_N_ddot = b,   w = T^T g,
/// with the internal force s (N) as the multiplier of the one feasibility
/// row, so massMatrix() and bias() alone do not give the torques: the
/// torques of a motion are a family in s (torqueFamily()). There is no
/// coriolisMatrix() (h is derived as a vector, not as C nu with the skew
/// property) and no constraintForces(): the pinned beam's forces are forces().

#include <type_traits>

#include "coopdyn/core/formation_rates.hpp"
#include "coopdyn/core/friction_demand.hpp"
#include "coopdyn/core/inline.hpp"
#include "coopdyn/core/model_base.hpp"
#include "coopdyn/core/parameters.hpp"
#include "coopdyn/core/robot_dynamic_forces.hpp"
#include "coopdyn/core/robot_velocities.hpp"
#include "coopdyn/core/rolling_resistance.hpp"
#include "coopdyn/core/select.hpp"
#include "coopdyn/core/sin_cos.hpp"
#include "coopdyn/core/types.hpp"
#include "coopdyn/core/wheel_regressor.hpp"
#include "coopdyn/pinned/beam_frame_terms.hpp"
#include "coopdyn/pinned/constraint_types.hpp"
#include "coopdyn/pinned/dynamic_parameters.hpp"
#include "coopdyn/pinned/robot_dynamics.hpp"
#include "coopdyn/pinned/solution_types.hpp"

namespace coopdyn {
namespace pinned {

template <typename Scalar>
class PinnedModelT;
template <typename Scalar>
class PinnedStateT;

}  // namespace pinned

/// The pinned beam in the contract's terms (docs/model-contract.md).
template <typename S>
struct ModelTraits<pinned::PinnedModelT<S>> {
  using Scalar = S;
  using State = pinned::PinnedStateT<S>;
  using Options = pinned::PinnedOptionsT<S>;
  using Forces = pinned::ForcesT<S>;
  using ForwardSolution = pinned::ForwardSolutionT<S>;
  template <typename NewScalar>
  using Rebind = pinned::PinnedModelT<NewScalar>;
  static constexpr const char* kName = "pinned";
  static constexpr int kNumCoordinates = 9;
  static constexpr int kNumDegreesOfFreedom = 3;
  static constexpr int kNumInternalForces = 1;
  static constexpr int kNumConstraints = 6;
  static constexpr int kNumDynamicParameters = pinned::kNumDynamicParameters;
};

namespace pinned {

/// The pinned beam (docs/model.md, "The pinned beam") for one set of parameters.
template <typename Scalar>
class PinnedModelT : public ModelBase<PinnedModelT<Scalar>> {
  using Base = ModelBase<PinnedModelT<Scalar>>;

 public:
  using Base::kNoThrow;
  using typename Base::Options;

  /// Validates p (ParametersT::validate(): throws ParameterError naming the
  /// field) and keeps the constant inertias.
  explicit PinnedModelT(const ParametersT<Scalar>& p) : PinnedModelT(Base::validated(p), UncheckedTag{}) {}

  using Base::parameters;
  /// The constant inertias (robot_dynamics.hpp): translation, yaw, beamHalf, beamTurn, mu.
  const RobotInertiasT<Scalar>& inertias() const noexcept { return k_; }
  /// theta (9, dynamicParameters()): what K, h and Y read.
  const DynamicParametersT<Scalar>& theta() const noexcept { return theta_; }
  /// The wheels' loads and lateral-force shares the friction demand reads.
  const WheelLoadsT<Scalar>& wheelLoads() const noexcept { return loads_; }

  /// nu = T q_N_dot (4): [v_1 (m/s), omega_1 (rad/s), v_2, omega_2], as
  /// coopdyn::robotVelocities() with r/2 and r/(2 l1) held.
  template <typename Derived>
  COOPDYN_INLINE WheelVectorT<Scalar> robotVelocities(const Eigen::MatrixBase<Derived>& qN_dot) const
      noexcept(kNoThrow) {
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 4);
    return WheelVectorT<Scalar>(rho_ * (qN_dot(0) + qN_dot(1)), kappa_ * (qN_dot(0) - qN_dot(1)),
                                rho_ * (qN_dot(2) + qN_dot(3)), kappa_ * (qN_dot(2) - qN_dot(3)));
  }
  /// T^T X T (4x4) for a robot-space matrix X (K to M_N), as coopdyn::wheelSpaceMatrix().
  WheelMatrixT<Scalar> wheelSpaceMatrix(const WheelMatrixT<Scalar>& X) const noexcept(kNoThrow) {
    return coopdyn::wheelSpaceMatrix(rho_, kappa_, X);
  }
  /// T^T f (4, N m): wheel torques of robot-space forces, as coopdyn::wheelForces().
  template <typename Derived>
  COOPDYN_INLINE WheelVectorT<Scalar> wheelForces(const Eigen::MatrixBase<Derived>& f) const
      noexcept(kNoThrow) {
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 4);
    const Scalar F1 = rho_ * f(0), G1 = kappa_ * f(1), F2 = rho_ * f(2), G2 = kappa_ * f(3);
    return WheelVectorT<Scalar>(F1 + G1, F1 - G1, F2 + G2, F2 - G2);
  }

 private:
  friend Base;
  using typename Base::UncheckedTag;
  PinnedModelT(const ParametersT<Scalar>& p, UncheckedTag) noexcept(kNoThrow)
      : Base(p),
        k_(p),
        theta_(pinned::dynamicParameters(p)),
        loads_(p),
        rho_(p.r / Scalar(2)),
        kappa_(p.r / (Scalar(2) * p.l1)) {}

  RobotInertiasT<Scalar> k_;
  DynamicParametersT<Scalar> theta_;
  WheelLoadsT<Scalar> loads_;
  // T's constants, held so that an evaluation divides by nothing to map
  // between wheel and robot space (the same expressions as robot_velocities.hpp's).
  Scalar rho_;    // r/2
  Scalar kappa_;  // r/(2 l1)
};

/// One evaluation of the pinned beam at (q, q_N_dot): the shared terms are
/// computed once, on construction (PinnedModelT::at()).
template <typename Scalar>
class PinnedStateT {
 public:
  using Model = PinnedModelT<Scalar>;
  using Options = typename Model::Options;
  static constexpr bool kNoThrow = Model::kNoThrow;

  /// Always inlined, as PaperStateT's is: what a caller does not read is
  /// then dead code.
  template <typename DerivedQ, typename DerivedV>
  COOPDYN_INLINE PinnedStateT(const PinnedModelT<Scalar>& model, const Eigen::MatrixBase<DerivedQ>& q,
                              const Eigen::MatrixBase<DerivedV>& qN_dot) noexcept(kNoThrow)
      : model_(&model),
        terms_(q),
        phi_(q(kPhi)),
        beta1_(q(kBeta1)),
        beta2_(q(kBeta2)),
        qN_dot_(qN_dot),
        nu_(model.robotVelocities(qN_dot)),
        phi_dot_(pinned::beamRate(model.parameters(), terms_, nu_)),
        K_(pinned::robotInertia(model.inertias(), terms_)),
        h_(pinned::robotBias(model.parameters(), model.inertias(), terms_, nu_)),
        g_(pinned::feasibilityGradient(terms_)),
        b_(pinned::feasibilityBias(model.parameters(), terms_, nu_)),
        perpendicular_(terms_.perpendicular()) {}

  /// The model this state was evaluated from (it must outlive the state).
  const PinnedModelT<Scalar>& model() const noexcept { return *model_; }
  /// The sin/cos pairs of gamma_j = beta_j - phi (beam_frame_terms.hpp).
  const BeamFrameTermsT<Scalar>& terms() const noexcept { return terms_; }
  /// q_N_dot (4, rad/s).
  const WheelVectorT<Scalar>& qN_dot() const noexcept { return qN_dot_; }
  /// nu = T q_N_dot (4): [v_1, omega_1, v_2, omega_2].
  const WheelVectorT<Scalar>& robotVelocities() const noexcept { return nu_; }
  /// K(q) (4x4, SPD): the inertia in robot velocities, E = nu^T K nu / 2.
  const WheelMatrixT<Scalar>& robotInertia() const noexcept { return K_; }
  /// h(q, nu) (4): the velocity-product forces in robot velocities.
  const WheelVectorT<Scalar>& robotBias() const noexcept { return h_; }
  /// g (4): the feasibility row in robot velocities, g . nu = 0 on every motion.
  const WheelVectorT<Scalar>& feasibilityGradient() const noexcept { return g_; }
  /// b (m/s^2): a motion's accelerations meet g . nu_dot = b.
  const Scalar& feasibilityBias() const noexcept { return b_; }
  /// phi_dot (rad/s) = (v_1 sin gamma_1 - v_2 sin gamma_2) / l.
  const Scalar& beamRate() const noexcept { return phi_dot_; }
  /// On the perpendicular set (BeamFrameTermsT::perpendicular()): g = 0, four
  /// degrees of freedom, and the internal force needs no torque.
  /// A bool for double and float (core/select.hpp).
  ConditionT<Scalar> perpendicular() const noexcept(kNoThrow) { return perpendicular_; }

  /// M_N = T^T K T (4x4, symmetric positive definite): the pinned beam's
  /// inertia in wheel speeds, q_N_dot^T M_N q_N_dot / 2 = E on its
  /// constraints. It is not the whole left-hand side: the equations of
  /// motion are M_N q_N_ddot + bias() + s w = Q_N with the feasibility row
  /// w . q_N_ddot = b (w = internalForceTorque(), s the internal force, N),
  /// so M_N q_N_ddot + bias() + N f sign(q_N_dot) are the torques at s = 0.
  COOPDYN_INLINE WheelMatrixT<Scalar> massMatrix() const noexcept(kNoThrow) {
    return model_->wheelSpaceMatrix(K_);
  }

  /// T^T h (4, N m): the velocity-product torques; q_N_dot . bias() =
  /// q_N_dot^T M_N_dot q_N_dot / 2 (the power balance).
  COOPDYN_INLINE WheelVectorT<Scalar> bias() const noexcept(kNoThrow) { return model_->wheelForces(h_); }

  /// w = T^T g (4, N m per N): the torques one newton of internal force adds;
  /// zero on the perpendicular set.
  COOPDYN_INLINE WheelVectorT<Scalar> internalForceTorque() const noexcept(kNoThrow) {
    return model_->wheelForces(g_);
  }
  /// The torques of springs and dampers between the bodies (4, N m), a part
  /// of bias(): the pinned beam has none.
  WheelVectorT<Scalar> elementTorques() const noexcept(kNoThrow) { return WheelVectorT<Scalar>::Zero(); }

  /// W (4x1): internalForceTorque() as the contract's matrix of internal-force directions.
  Eigen::Matrix<Scalar, kNumWheels, 1> internalForceTorques() const noexcept(kNoThrow) {
    return internalForceTorque();
  }

  /// The rolling-resistance torques N_ij f_ij sign(alpha_ij_dot) (4, N m),
  /// or their tanh law for options.resistance_width > 0.
  COOPDYN_INLINE WheelVectorT<Scalar> resistanceTorque(const Options& options = Options()) const
      noexcept(kNoThrow) {
    return coopdyn::rollingResistanceTorque(model_->parameters(), qN_dot_, options.resistance_width);
  }

  /// Q_N = tau - N f sign(q_N_dot) (4, N m), eq. 4.3.
  /// @param tau wheel driving torques tau_ij (4, N m)
  /// @param options the model's evaluation options (e.g. resistance_width, rad/s)
  template <typename DerivedT>
  COOPDYN_INLINE WheelVectorT<Scalar> generalizedForces(const Eigen::MatrixBase<DerivedT>& tau,
                                                        const Options& options = Options()) const
      noexcept(kNoThrow) {
    return tau - resistanceTorque(options);
  }

  /// The torque family of a feasible motion with accelerations q_N_ddot:
  /// tau(s) = T^T (K nu_dot + h + s g) + N f sign(q_N_dot). The motion must
  /// be feasible (speedResidual() and accelerationResidual(qN_ddot) zero);
  /// for other inputs the torques are those of the Newton-Euler equations
  /// with the bodies' accelerations computed from nu, nu_dot as if it were.
  /// @param qN_ddot wheel accelerations (4, rad/s^2)
  /// @param options the model's evaluation options (e.g. resistance_width, rad/s)
  template <typename DerivedA>
  COOPDYN_INLINE TorqueFamilyT<Scalar> torqueFamily(const Eigen::MatrixBase<DerivedA>& qN_ddot,
                                                    const Options& options = Options()) const
      noexcept(kNoThrow) {
    const WheelVectorT<Scalar> nu_dot = model_->robotVelocities(qN_ddot);
    const WheelVectorT<Scalar> f = coopdyn::robotDynamicForces(K_, nu_dot, h_);
    return TorqueFamilyT<Scalar>{model_->wheelForces(f) + resistanceTorque(options), internalForceTorque(),
                                 perpendicular_};
  }

  /// Wheel driving torques tau_ij (4, N m) of a feasible motion with
  /// accelerations q_N_ddot, at the internal force options.allocation picks
  /// (zero internal force by default). See torqueFamily().
  template <typename DerivedA>
  COOPDYN_INLINE WheelVectorT<Scalar> inverseDynamics(const Eigen::MatrixBase<DerivedA>& qN_ddot,
                                                      const Options& options = Options()) const
      noexcept(kNoThrow) {
    const TorqueFamilyT<Scalar> family = torqueFamily(qN_ddot, options);
    // At zero internal force tau(0) + 0 w is tau(0) itself: w is not needed.
    if (options.allocation.rule == AllocationRule::kZeroInternalForce) return family.zero_internal;
    return family.torques(family.internalForce(options.allocation));
  }

  /// Solves K nu_dot + s g = T^-T Q_N - h, g . nu_dot = b - k (g . nu) for
  /// nu_dot and s, and returns q_N_ddot = T^-1 nu_dot with s.
  ///
  /// The yaw rows are decoupled (a pin passes no moment). The speeds' 2x2
  /// block K_v meets the one feasibility row g_v = (cos gamma_1, -cos gamma_2):
  /// with u = K_v^-1 r and y = K_v^-1 g_v, s = (g_v . u - b) / (g_v . y) and
  /// v_dot = u - s y, the Udwadia-Kalaba solution. On the perpendicular set
  /// g_v = 0: the row is void, the pseudo-inverse gives s = 0 and the
  /// accelerations are the unconstrained ones, so no KKT matrix is inverted
  /// where it is singular. Near the set s grows like 1/|g_v| when the speeds
  /// disagree along the beam: the beam resists being stretched.
  /// The Baumgarte stabilization k (1/s) >= 0 is options.stabilization: it
  /// makes a speed residual g . nu decay as exp(-k t) instead of persisting;
  /// 0 keeps the exact acceleration-level condition (use it for inverse checks).
  /// @param tau wheel driving torques tau_ij (4, N m)
  /// @param options the model's evaluation options (e.g. resistance_width, rad/s)
  template <typename DerivedT>
  COOPDYN_INLINE ForwardSolutionT<Scalar> forwardSolution(const Eigen::MatrixBase<DerivedT>& tau,
                                                          const Options& options = Options()) const
      noexcept(kNoThrow) {
    const ParametersT<Scalar>& p = model_->parameters();
    const WheelVectorT<Scalar> rhs = coopdyn::robotForces(p, generalizedForces(tau, options)) - h_;
    WheelVectorT<Scalar> nu_dot;
    const Scalar yaw = model_->inertias().yaw;
    nu_dot(1) = rhs(1) / yaw;
    nu_dot(3) = rhs(3) / yaw;
    // The 2x2 speed block by Cramer's rule (K_v is SPD: its diagonal holds the
    // robots' own masses, its coupling only the beam's).
    const Scalar K00 = K_(0, 0), K02 = K_(0, 2), K22 = K_(2, 2);
    const Scalar inverseDet = Scalar(1) / (K00 * K22 - K02 * K02);
    const Scalar u0 = (K22 * rhs(0) - K02 * rhs(2)) * inverseDet;
    const Scalar u2 = (K00 * rhs(2) - K02 * rhs(0)) * inverseDet;
    ForwardSolutionT<Scalar> out;
    out.perpendicular = perpendicular_;
    const Scalar g0 = g_(0), g2 = g_(2);
    const Scalar y0 = (K22 * g0 - K02 * g2) * inverseDet;
    const Scalar y2 = (K00 * g2 - K02 * g0) * inverseDet;
    // s = 0 on the perpendicular set (g = 0 to rounding), where u needs no
    // correction and u - 0 y = u exactly; branch() is a select for a
    // symbolic scalar (core/select.hpp).
    const Scalar s = branch(
        perpendicular_, [] { return Scalar(0); },
        [&] {
          const Scalar b = b_ - options.stabilization * stretchRate();
          return Scalar((g0 * u0 + g2 * u2 - b) / (g0 * y0 + g2 * y2));
        });
    out.internal_forces(0) = s;
    nu_dot(0) = u0 - s * y0;
    nu_dot(2) = u2 - s * y2;
    out.qN_ddot = coopdyn::wheelSpeeds(p, nu_dot);
    return out;
  }

  /// Wheel accelerations q_N_ddot (4, rad/s^2) under torques tau; see forwardSolution().
  template <typename DerivedT>
  COOPDYN_INLINE WheelVectorT<Scalar> forwardDynamics(const Eigen::MatrixBase<DerivedT>& tau,
                                                      const Options& options = Options()) const
      noexcept(kNoThrow) {
    return forwardSolution(tau, options).qN_ddot;
  }

  /// forces(qN_ddot, s) at the internal force s that options.allocation
  /// picks from the torque family (torqueFamily()).
  template <typename DerivedA>
  COOPDYN_INLINE ForcesT<Scalar> forces(const Eigen::MatrixBase<DerivedA>& qN_ddot,
                                        const Options& options = Options()) const noexcept(kNoThrow) {
    const Scalar s = options.allocation.rule == AllocationRule::kZeroInternalForce
                         ? Scalar(0)
                         : torqueFamily(qN_ddot, options).internalForce(options.allocation);
    return forces(qN_ddot, s);
  }

  /// The forces of a feasible motion with accelerations q_N_ddot at internal
  /// force s, by Newton-Euler of the bodies (robot_dynamics.hpp): the beam's
  /// equations give F_1 + F_2 and the normal part of F_1 - F_2, s gives its
  /// axial part; each robot's equations along and across its heading and
  /// about A_j give its ground forces. The torques tau_ij = Iz11
  /// alpha_ij_ddot + r Fx_ij + N_ij f_ij sign(alpha_ij_dot) are those of
  /// inverseDynamics() at the same s. Takes one more sin/cos pair, that of
  /// phi, for the world-frame F_j.
  /// @param qN_ddot wheel accelerations (4, rad/s^2), feasible
  /// @param s internal force (N, tension positive), e.g. TorqueFamilyT::internalForce()
  template <typename DerivedA>
  COOPDYN_INLINE ForcesT<Scalar> forces(const Eigen::MatrixBase<DerivedA>& qN_ddot, const Scalar& s) const
      noexcept(kNoThrow) {
    const ParametersT<Scalar>& p = model_->parameters();
    const BeamFrameTermsT<Scalar>& t = terms_;
    const WheelVectorT<Scalar> a = model_->robotVelocities(qN_ddot);
    const Scalar v1 = nu_(0), w1 = nu_(1), v2 = nu_(2), w2 = nu_(3);
    const Scalar half(0.5);

    // Beam: its accelerations in its own frame (e(phi), n(phi)).
    const Scalar phi_ddot =
        (a(0) * t.s1 + v1 * t.c1 * (w1 - phi_dot_) - a(2) * t.s2 - v2 * t.c2 * (w2 - phi_dot_)) / p.l;
    const Scalar aMe = half * (a(0) * t.c1 - v1 * w1 * t.s1 + a(2) * t.c2 - v2 * w2 * t.s2);
    const Scalar aMn = half * (a(0) * t.s1 + v1 * w1 * t.c1 + a(2) * t.s2 + v2 * w2 * t.c2);
    const Scalar shared_e = half * p.m0 * aMe, shared_n = half * p.m0 * aMn;
    const Scalar turn = p.I0z * phi_ddot / p.l;
    const Scalar F1e = shared_e + s, F1n = shared_n + turn;
    const Scalar F2e = shared_e - s, F2n = shared_n - turn;

    // Robots: along e(beta_j), across it, and about A_j (the wheels' spin aside).
    const Scalar mass = p.m1 + Scalar(2) * p.m11;
    const Scalar mu = model_->inertias().mu;
    const Scalar yaw = p.Iz1 + mu * p.l2 + Scalar(2) * p.Ix11 + Scalar(2) * p.m11 * p.l1 * p.l1;
    const Scalar c[2] = {t.c1, t.c2}, sn[2] = {t.s1, t.s2};
    const Scalar Fe[2] = {F1e, F2e}, Fn[2] = {F1n, F2n};
    ForcesT<Scalar> out;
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
    // Entry by entry: GCC does not inline Eigen's comma initializer here,
    // and the call costs more than the four products.
    out.F1(0) = F1e * cp - F1n * sp;
    out.F1(1) = F1e * sp + F1n * cp;
    out.F2(0) = F2e * cp - F2n * sp;
    out.F2(1) = F2e * sp + F2n * cp;
    out.internal_force = s;
    out.mu = wheelFrictionDemand(model_->wheelLoads(), out.Fx, out.Fy);
    return out;
  }

  /// E = nu^T K nu / 2 (J): eq. 3.8 along q_dot = generalizedVelocity().
  COOPDYN_INLINE Scalar kineticEnergy() const noexcept(kNoThrow) { return nu_.dot(K_ * nu_) / Scalar(2); }

  /// dE/dt (W) along (q, q_N_dot, q_N_ddot): nu . (K nu_dot + h), the rate of
  /// kineticEnergy() because nu . h = nu^T K_dot nu / 2. On a feasible motion
  /// it equals tau(s) . q_N_dot minus the resistance power for every s (the
  /// internal force does no work: s g . nu = 0).
  template <typename DerivedA>
  Scalar kineticEnergyRate(const Eigen::MatrixBase<DerivedA>& qN_ddot) const noexcept(kNoThrow) {
    return nu_.dot(K_ * model_->robotVelocities(qN_ddot) + h_);
  }

  /// The power of the torques, tau . q_N_dot (W).
  template <typename DerivedT>
  Scalar power(const Eigen::MatrixBase<DerivedT>& tau) const noexcept(kNoThrow) {
    return tau.dot(qN_dot_);
  }

  /// The speed residual g . nu = v_1 cos gamma_1 - v_2 cos gamma_2 (m/s): the
  /// rate at which q_N_dot would stretch the beam; zero exactly for feasible
  /// wheel speeds.
  Scalar stretchRate() const noexcept(kNoThrow) { return nu_(0) * terms_.c1 - nu_(2) * terms_.c2; }
  /// stretchRate() as the contract's vector of speed residuals (1).
  Eigen::Matrix<Scalar, 1, 1> speedResidual() const noexcept(kNoThrow) {
    return Eigen::Matrix<Scalar, 1, 1>(stretchRate());
  }

  /// The acceleration residual g . nu_dot - b (1, m/s^2): zero exactly when
  /// the wheel accelerations q_N_ddot keep feasible wheel speeds feasible.
  template <typename DerivedA>
  Eigen::Matrix<Scalar, 1, 1> accelerationResidual(const Eigen::MatrixBase<DerivedA>& qN_ddot) const
      noexcept(kNoThrow) {
    return Eigen::Matrix<Scalar, 1, 1>(g_.dot(model_->robotVelocities(qN_ddot)) - b_);
  }

  /// The accelerations nearest to q_N_ddot (4, rad/s^2, Euclidean in wheel
  /// accelerations) that keep feasible wheel speeds feasible: q_N_ddot moved
  /// along w = T^T g until accelerationResidual() is zero. On the
  /// perpendicular set every acceleration is feasible: q_N_ddot unchanged.
  template <typename DerivedA>
  WheelVectorT<Scalar> feasibleAcceleration(const Eigen::MatrixBase<DerivedA>& qN_ddot) const
      noexcept(kNoThrow) {
    return branch(
        perpendicular_, [&] { return WheelVectorT<Scalar>(qN_ddot); },
        [&] {
          const WheelVectorT<Scalar> w = internalForceTorque();  // residual = w . q_N_ddot - b
          return WheelVectorT<Scalar>(qN_ddot - w * (accelerationResidual(qN_ddot)(0) / w.squaredNorm()));
        });
  }

  /// The reference-form regressor Y (4x9, N m per unit of theta):
  /// Y theta = T^T (K nu_r_dot + C(q, nu) nu_r) + N f sign(q_N_dot) with
  /// nu_r = T q_Nr_dot, nu_r_dot = T q_Nr_ddot, and the factorisation
  /// h = C(q, nu) nu for which K_dot - 2 C is skew-symmetric (the property
  /// the Slotine-Li controller needs), per parameter:
  /// - mu: C = mu [0 w1; -w1 0] in each robot's (v_j, omega_j): the frame's
  ///   offset mass centre, a gyroscopic (skew) term;
  /// - beamHalf: C = beamHalf sin(beta_1 - beta_2) [0 w2; -w1 0] in (v_1, v_2);
  /// - beamTurn: K = beamTurn u u^T with u = (sin gamma_1, -sin gamma_2) in
  ///   (v_1, v_2) (l phi_dot = u . v), and C = beamTurn u u_dot^T.
  /// Zero internal force: the internal force's torques s w are not in Y.
  /// @param qNr_dot reference wheel speeds (4, rad/s)
  /// @param qNr_ddot reference wheel accelerations (4, rad/s^2)
  /// @param options the model's evaluation options (e.g. resistance_width, rad/s)
  template <typename DerivedR, typename DerivedA>
  RegressorT<Scalar> referenceRegressor(const Eigen::MatrixBase<DerivedR>& qNr_dot,
                                        const Eigen::MatrixBase<DerivedA>& qNr_ddot,
                                        const Options& options = Options()) const noexcept(kNoThrow) {
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedR, 4);
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedA, 4);
    const BeamFrameTermsT<Scalar>& t = terms_;
    const WheelVectorT<Scalar> nr = model_->robotVelocities(qNr_dot);
    const WheelVectorT<Scalar> nd = model_->robotVelocities(qNr_ddot);
    const Scalar w1 = nu_(1), w2 = nu_(3), zero(0);
    // u . v_r_dot + u_dot . v_r, with u_dot = (cos gamma_1 gamma_1_dot, -cos gamma_2 gamma_2_dot).
    const Scalar turn = t.s1 * nd(0) - t.s2 * nd(2) + t.c1 * (w1 - phi_dot_) * nr(0) -
                        t.c2 * (w2 - phi_dot_) * nr(2);
    Eigen::Matrix<Scalar, 4, 5> Yr;
    Yr.col(kThetaTranslation) << nd(0), zero, nd(2), zero;
    Yr.col(kThetaYaw) << zero, nd(1), zero, nd(3);
    Yr.col(kThetaBeamHalf) << nd(0) + t.cosDelta * nd(2) + t.sinDelta * w2 * nr(2), zero,
        t.cosDelta * nd(0) + nd(2) - t.sinDelta * w1 * nr(0), zero;
    Yr.col(kThetaBeamTurn) << t.s1 * turn, zero, -t.s2 * turn, zero;
    Yr.col(kThetaMu) << w1 * nr(1), -w1 * nr(0), w2 * nr(3), -w2 * nr(2);
    return wheelRegressor(model_->parameters(), Yr, qN_dot_, options.resistance_width);
  }

  /// The inverse-dynamics regressor Y(q, q_N_dot, q_N_ddot) (4x9): Y theta =
  /// the torques of inverseDynamics(qN_ddot, options) at zero internal force.
  template <typename DerivedA>
  RegressorT<Scalar> regressor(const Eigen::MatrixBase<DerivedA>& qN_ddot,
                               const Options& options = Options()) const noexcept(kNoThrow) {
    return referenceRegressor(qN_dot_, qN_ddot, options);
  }

  /// J_p(q) q_dot (6, m/s and rad/s) for a generalised velocity q_dot (9):
  /// how far it is from the pinned beam's constraints (rows as in
  /// pinned::constraintJacobian()). Takes the sin/cos pairs of beta_1, beta_2.
  template <typename DerivedV>
  ConstraintVectorT<Scalar> constraintResidual(const Eigen::MatrixBase<DerivedV>& q_dot) const
      noexcept(kNoThrow) {
    EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedV, 9);
    const ParametersT<Scalar>& p = model_->parameters();
    Scalar sb1, cb1, sb2, cb2;
    sinCos2(beta1_, beta2_, sb1, cb1, sb2, cb2);
    const Scalar hl = p.l / Scalar(2), hr = p.r / Scalar(2), k = p.r / (Scalar(2) * p.l1);
    const Scalar xd = q_dot(kXM), yd = q_dot(kYM), pd = hl * q_dot(kPhi);
    // n(phi) . n(beta_j) = cos gamma_j, n(phi) . e(beta_j) = sin gamma_j.
    ConstraintVectorT<Scalar> c;
    c(0) = -sb1 * xd + cb1 * yd + pd * terms_.c1;
    c(1) = cb1 * xd + sb1 * yd + pd * terms_.s1 - hr * (q_dot(kAlpha11) + q_dot(kAlpha21));
    c(2) = q_dot(kBeta1) - k * (q_dot(kAlpha11) - q_dot(kAlpha21));
    c(3) = -sb2 * xd + cb2 * yd - pd * terms_.c2;
    c(4) = cb2 * xd + sb2 * yd - pd * terms_.s2 - hr * (q_dot(kAlpha12) + q_dot(kAlpha22));
    c(5) = q_dot(kBeta2) - k * (q_dot(kAlpha12) - q_dot(kAlpha22));
    return c;
  }

  /// The feasible wheel speeds nearest to q_N_dot (4, rad/s, Euclidean in
  /// wheel speeds): q_N_dot minus its component along w = T^T g. On the
  /// perpendicular set every wheel speed is feasible: q_N_dot unchanged.
  WheelVectorT<Scalar> feasibleWheelSpeeds() const noexcept(kNoThrow) {
    return branch(
        perpendicular_, [&] { return qN_dot_; },
        [&] {
          const WheelVectorT<Scalar> w = internalForceTorque();  // residual = w . q_N_dot
          return WheelVectorT<Scalar>(qN_dot_ - w * (w.dot(qN_dot_) / w.squaredNorm()));
        });
  }

  /// q_dot (9): M_dot = (v_1 e(beta_1) + v_2 e(beta_2))/2, phi_dot of
  /// beamRate(), beta_j_dot = omega_j, and the wheel rates themselves. For
  /// feasible q_N_dot, J_p q_dot = 0; otherwise A_j_dot = v_j e(beta_j) -+
  /// (g . nu / 2) e(phi) (the speed residual shared between the ends). Takes
  /// the sin/cos pairs of beta_1, beta_2.
  ConfigurationT<Scalar> generalizedVelocity() const noexcept(kNoThrow) {
    ConfigurationT<Scalar> qd;
    writeSharedVelocityRows(nu_, qN_dot_, beta1_, beta2_, qd);
    qd(kPhi) = phi_dot_;
    return qd;
  }

  /// q_ddot (9) along a motion with accelerations q_N_ddot: the time
  /// derivative of generalizedVelocity().
  template <typename DerivedA>
  ConfigurationT<Scalar> generalizedAcceleration(const Eigen::MatrixBase<DerivedA>& qN_ddot) const
      noexcept(kNoThrow) {
    const BeamFrameTermsT<Scalar>& t = terms_;
    const WheelVectorT<Scalar> a = model_->robotVelocities(qN_ddot);
    const Scalar gamma1_dot = nu_(1) - phi_dot_, gamma2_dot = nu_(3) - phi_dot_;
    ConfigurationT<Scalar> qdd;
    writeSharedAccelerationRows(nu_, a, qN_ddot, beta1_, beta2_, qdd);
    qdd(kPhi) = (a(0) * t.s1 + nu_(0) * t.c1 * gamma1_dot - a(2) * t.s2 - nu_(2) * t.c2 * gamma2_dot) /
                model_->parameters().l;
    return qdd;
  }

 private:
  const PinnedModelT<Scalar>* model_;
  BeamFrameTermsT<Scalar> terms_;
  Scalar phi_, beta1_, beta2_;
  WheelVectorT<Scalar> qN_dot_;
  WheelVectorT<Scalar> nu_;
  Scalar phi_dot_;
  WheelMatrixT<Scalar> K_;
  WheelVectorT<Scalar> h_;
  WheelVectorT<Scalar> g_;
  Scalar b_;
  ConditionT<Scalar> perpendicular_;
};

using PinnedModel = PinnedModelT<double>;
using PinnedState = PinnedStateT<double>;

}  // namespace pinned
}  // namespace coopdyn
