// The three controllers on every registered model (TEMPLATE_LIST_TEST_CASE
// over RegisteredModels), checked against the model itself: what the closed
// loop must do by construction (the feasible commanded acceleration, the
// Slotine-Li rate dV/dt = -s^T K_D s), and closed loops integrated by RK4
// (controller evaluated at every stage) in which a wheel-angle error the
// model can correct decays and V never increases. For a model with internal
// forces, the Slotine-Li law without the projection onto the feasible motions
// breaks the rate, and an error the model cannot correct stays.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <tuple>

#include "coopdyn/control/controllers.hpp"
#include "coopdyn/control/linearization.hpp"
#include "coopdyn/models/registry.hpp"
#include "coopdyn/task/task.hpp"
#include "support/control_inputs.hpp"
#include "support/random_model.hpp"

using namespace coopdyn;
using coopdyn_test::RandomModel;
using coopdyn_test::randomReference;
using coopdyn_test::widthOptions;

namespace {

template <typename Model>
using Coordinates = Eigen::Matrix<double, ModelTraits<Model>::kNumCoordinates, 1>;
template <typename Model>
using Theta = typename ModelBase<Model>::Theta;
template <typename Model>
using ModelOptions = typename ModelTraits<Model>::Options;
template <typename Model>
constexpr bool kHasInternalForces = ModelTraits<Model>::kNumInternalForces > 0;

/// q of Model from nine coordinates: a model with more (the slot's d) gets l.
template <typename Model>
Coordinates<Model> coordinates(const Configuration& q9, const Parameters& p) {
  Coordinates<Model> q;
  q.template head<9>() = q9;
  for (int i = 9; i < q.size(); ++i) q(i) = p.l;
  return q;
}

/// A random configuration away from the pinned beam's perpendicular set:
/// the robots' headings within 60 degrees of the beam's.
Configuration headingsNearTheBeam(RandomModel& rng) {
  Configuration q = rng.configuration();
  q(kBeta1) = q(kPhi) + rng.uniform(-1.0, 1.0);
  q(kBeta2) = q(kPhi) + rng.uniform(-1.0, 1.0);
  return q;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("computed torque with an exact model commands the feasible PD acceleration",
                        "[controllers][models]", RegisteredModels) {
  using Model = TestType;
  RandomModel rng(61);
  double worst = 0.0, worstResidual = 0.0;
  for (int k = 0; k < 100; ++k) {
    const Parameters p = rng.parameters();
    const Model model(p);
    const ModelOptions<Model> options = widthOptions<Model>(k % 2 == 0 ? 0.0 : 0.05);
    const WheelVector kp = rng.vector4(1.0, 1e4), kd = rng.vector4(1.0, 200.0);
    const ComputedTorqueT<Model> ct(model, kp, kd, options);
    const Coordinates<Model> q = coordinates<Model>(headingsNearTheBeam(rng), p);
    const WheelVector u = model.at(q, rng.wheelSpeeds()).feasibleWheelSpeeds();
    const auto s = model.at(q, u);
    const WheelReference ref = randomReference(rng);
    const WheelVector a = s.forwardDynamics(ct.torque(q, u, ref), options);
    const WheelVector command =
        ref.qN_ddot - kd.cwiseProduct(u - ref.qN_dot) - kp.cwiseProduct(wheelAngles(q) - ref.qN);
    worst = std::max(worst, (a - s.feasibleAcceleration(command)).norm() / command.norm());
    worstResidual = std::max(worstResidual,
                             s.accelerationResidual(a).template lpNorm<Eigen::Infinity>() / command.norm());
    // Where every acceleration is feasible, the PD law itself.
    if constexpr (!kHasInternalForces<Model>) worst = std::max(worst, (a - command).norm() / command.norm());
  }
  INFO("worst relative error " << worst << ", acceleration residual " << worstResidual);
  CHECK(worst < 1e-9);
  CHECK(worstResidual < 1e-9);
}

TEMPLATE_LIST_TEST_CASE("Slotine-Li: s is feasible and the adaptive law makes dV/dt = -s^T K_D s",
                        "[controllers][models]", RegisteredModels) {
  // dV/dt by a central difference along the closed-loop flow: q_dot =
  // generalizedVelocity(), q_N_ddot = forwardDynamics() of the plant (the same
  // model) under the controller's torque, the reference moving with its own
  // derivatives (a random jerk), theta_hat with the adaptation law.
  using Model = TestType;
  RandomModel rng(62);
  double worst = 0.0, worstUnprojected = 0.0, worstFeasible = 0.0;
  for (int k = 0; k < 60; ++k) {
    const Parameters p = rng.parameters();
    const Model truth(p);
    const ModelOptions<Model> options = widthOptions<Model>(0.05);
    const WheelVector lambda = rng.vector4(0.5, 20.0), kD = rng.vector4(0.1, 20.0);
    Theta<Model> gamma;
    for (int i = 0; i < gamma.size(); ++i) gamma(i) = rng.uniform(0.01, 10.0);
    const AdaptiveSlotineLiT<Model> asl(truth, lambda, kD, gamma, options);
    const Coordinates<Model> q = coordinates<Model>(headingsNearTheBeam(rng), p);
    const WheelVector u = truth.at(q, rng.wheelSpeeds()).feasibleWheelSpeeds();
    const auto s = truth.at(q, u);
    const WheelReference ref = randomReference(rng);
    const WheelVector jerk = rng.vector4(-50.0, 50.0);
    const Theta<Model> theta_hat = Model(rng.parameters()).theta();
    const auto out = asl.evaluate(q, u, ref, theta_hat);
    const WheelVector a = s.forwardDynamics(out.tau, options);
    const Coordinates<Model> q_dot = s.generalizedVelocity();
    const SlidingTermsT<double> t = asl.sliding(q, u, ref);
    worstFeasible =
        std::max(worstFeasible,
                 truth.at(q, t.s).speedResidual().template lpNorm<Eigen::Infinity>() / (t.s.norm() + 1e-12));

    const auto V = [&](double h, bool projected) {
      WheelReference r;
      r.qN = ref.qN + h * ref.qN_dot;
      r.qN_dot = ref.qN_dot + h * ref.qN_ddot;
      r.qN_ddot = ref.qN_ddot + h * jerk;
      const Coordinates<Model> qh = q + h * q_dot;
      const WheelVector uh = u + h * a;
      const Theta<Model> th = theta_hat + h * out.thetaHatDot;
      if (projected) return asl.lyapunov(truth, qh, uh, r, th);
      const WheelVector sr = uh - (r.qN_dot - lambda.cwiseProduct(wheelAngles(qh) - r.qN));
      const Theta<Model> err = th - truth.theta();
      return 0.5 * sr.dot(truth.at(qh, uh).massMatrix() * sr) +
             0.5 * err.cwiseProduct(err).cwiseQuotient(gamma).sum();
    };
    const double h = 1e-6;
    const double expected = -t.s.dot(kD.cwiseProduct(t.s));
    const double scale = std::abs(expected) + std::abs(t.s.dot(out.tau)) + 1e-12;
    worst = std::max(worst, std::abs((V(h, true) - V(-h, true)) / (2 * h) - expected) / scale);

    // Negative control: the law without the projection, against V of its own s.
    if constexpr (kHasInternalForces<Model>) {
      const WheelVector e = wheelAngles(q) - ref.qN;
      const WheelVector qr_dot = ref.qN_dot - lambda.cwiseProduct(e);
      const WheelVector qr_ddot = ref.qN_ddot - lambda.cwiseProduct(u - ref.qN_dot);
      const WheelVector sr = u - qr_dot;
      const auto Y = s.referenceRegressor(qr_dot, qr_ddot, options);
      const WheelVector tau = Y * theta_hat - kD.cwiseProduct(sr);
      const WheelVector ar = s.forwardDynamics(tau, options);
      const Theta<Model> thd = -gamma.cwiseProduct(Y.transpose() * sr);
      const auto Vr = [&](double hh) {
        WheelReference r;
        r.qN = ref.qN + hh * ref.qN_dot;
        r.qN_dot = ref.qN_dot + hh * ref.qN_ddot;
        r.qN_ddot = ref.qN_ddot + hh * jerk;
        const Coordinates<Model> qh = q + hh * q_dot;
        const WheelVector uh = u + hh * ar;
        const WheelVector sh = uh - (r.qN_dot - lambda.cwiseProduct(wheelAngles(qh) - r.qN));
        const Theta<Model> err = theta_hat + hh * thd - truth.theta();
        return 0.5 * sh.dot(truth.at(qh, uh).massMatrix() * sh) +
               0.5 * err.cwiseProduct(err).cwiseQuotient(gamma).sum();
      };
      const double expectedr = -sr.dot(kD.cwiseProduct(sr));
      const double scaler = std::abs(expectedr) + std::abs(sr.dot(tau)) + 1e-12;
      worstUnprojected =
          std::max(worstUnprojected, std::abs((Vr(h) - Vr(-h)) / (2 * h) - expectedr) / scaler);
    }
  }
  INFO("worst |V_dot + s^T K_D s| / scale " << worst << "; without the projection " << worstUnprojected
                                            << "; speed residual of s " << worstFeasible);
  CHECK(worst < 1e-6);
  CHECK(worstFeasible < 1e-12);
  if constexpr (kHasInternalForces<Model>) CHECK(worstUnprojected > 1e-3);
}

namespace {

/// A closed loop on Model at 1 kHz: the plant is the model itself (RK4 on
/// x = (q, q_N_dot) with forwardDynamics()), the reference a feasible motion
/// of the model integrated alongside (its accelerations feasibleAcceleration()
/// of a smooth demand), the adaptive estimate with the plant. The tandem
/// start (headings along the beam) keeps the pinned beam far from its
/// perpendicular set.
template <typename Model>
struct ClosedLoop {
  static constexpr int kQ = ModelTraits<Model>::kNumCoordinates;
  static constexpr int kTheta = ModelTraits<Model>::kNumDynamicParameters;
  using Vector = Eigen::VectorXd;  // [q, u, q_ref, u_ref, theta_hat]
  /// tau and theta_hat_dot at (t, plant state, reference, theta_hat).
  using Law = std::function<void(const Coordinates<Model>&, const WheelVector&, const WheelReference&,
                                 const Theta<Model>&, WheelVector&, Theta<Model>&)>;

  Parameters p = Parameters::defaults();
  Model model{p};
  ModelOptions<Model> options = widthOptions<Model>(0.05);

  static WheelVector demand(double t) {
    return WheelVector(0.6 * std::sin(1.3 * t), 0.9 * std::sin(1.1 * t + 0.4), 0.5 * std::cos(0.9 * t),
                       0.7 * std::sin(1.7 * t + 1.0));
  }

  Vector derivative(double t, const Vector& x, const Law& law) const {
    const Coordinates<Model> q = x.template segment<kQ>(0);
    const WheelVector u = x.template segment<4>(kQ);
    const Coordinates<Model> qr = x.template segment<kQ>(kQ + 4);
    const WheelVector ur = x.template segment<4>(2 * kQ + 4);
    const Theta<Model> th = x.template segment<kTheta>(2 * kQ + 8);
    const auto sr = model.at(qr, ur);
    WheelReference ref;
    ref.qN = wheelAngles(qr);
    ref.qN_dot = ur;
    ref.qN_ddot = sr.feasibleAcceleration(demand(t));
    WheelVector tau;
    Theta<Model> thd = Theta<Model>::Zero();
    law(q, u, ref, th, tau, thd);
    const auto s = model.at(q, u);
    Vector xd(x.size());
    xd.template segment<kQ>(0) = s.generalizedVelocity();
    xd.template segment<4>(kQ) = s.forwardDynamics(tau, options);
    xd.template segment<kQ>(kQ + 4) = sr.generalizedVelocity();
    xd.template segment<4>(2 * kQ + 4) = ref.qN_ddot;
    xd.template segment<kTheta>(2 * kQ + 8) = thd;
    return xd;
  }

  /// The start: the reference at rest-free tandem speeds; the plant with the
  /// wheel-angle error e0 and the estimate theta0.
  Vector start(const WheelVector& e0, const Theta<Model>& theta0) const {
    Configuration q9 = Configuration::Zero();
    const Coordinates<Model> q = coordinates<Model>(q9, p);
    const WheelVector u = model.at(q, WheelVector::Constant(3.0)).feasibleWheelSpeeds();
    Vector x(2 * kQ + 8 + kTheta);
    x << q, u, q, u, theta0;
    x(kAlpha11) += e0(0);
    x(kAlpha21) += e0(1);
    x(kAlpha12) += e0(2);
    x(kAlpha22) += e0(3);
    return x;
  }

  /// The wheel-angle error q_N - q_N_ref of x.
  static WheelVector error(const Vector& x) {
    const Coordinates<Model> q = x.template segment<kQ>(0), qr = x.template segment<kQ>(kQ + 4);
    return wheelAngles(q) - wheelAngles(qr);
  }

  /// Runs for `duration` s; calls sample(t, x) after every step. The step,
  /// 0.2 ms, resolves the stiffest mode, K_D over the wheel-spin inertia.
  void run(Vector& x, double duration, const Law& law,
           const std::function<void(double, const Vector&)>& sample) const {
    const double dt = 2e-4;
    const long n = std::lround(duration / dt);
    for (long k = 0; k < n; ++k) {
      const double t = k * dt;
      const Vector k1 = derivative(t, x, law);
      const Vector k2 = derivative(t + dt / 2, x + dt / 2 * k1, law);
      const Vector k3 = derivative(t + dt / 2, x + dt / 2 * k2, law);
      const Vector k4 = derivative(t + dt, x + dt * k3, law);
      x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      sample(t + dt, x);
    }
  }

  /// A wheel-angle error the model can correct: the same head start on
  /// every wheel in the tandem start, which the model removes by rolling
  /// less than the reference, leaving the formation translated along its
  /// heading (no model's dynamics depends on x_M, y_M). An error in another
  /// direction changes the pinned beam's angle relative to the headings once
  /// corrected, so that the reference's wheel speeds are not feasible there:
  /// four wheel angles do not determine the pinned beam's configuration.
  static WheelVector correctableError() { return WheelVector::Constant(0.05); }
};

}  // namespace

TEMPLATE_LIST_TEST_CASE("computed torque on the model itself removes a correctable wheel-angle error",
                        "[controllers][models][closed-loop]", RegisteredModels) {
  using Model = TestType;
  using Loop = ClosedLoop<Model>;
  const Loop loop;
  const WheelVector kp = WheelVector::Constant(100.0), kd = WheelVector::Constant(20.0);
  const ComputedTorqueT<Model> ct(loop.model, kp, kd, loop.options);
  const WheelVector e0 = loop.correctableError();
  typename Loop::Vector x = loop.start(e0, loop.model.theta());
  const typename Loop::Law law = [&](const auto& q, const auto& u, const WheelReference& ref, const auto&,
                                     WheelVector& tau, auto&) { tau = ct.torque(q, u, ref); };
  loop.run(x, 3.0, law, [](double, const typename Loop::Vector&) {});
  const double final = Loop::error(x).norm();
  INFO("|e(0)| = " << e0.norm() << " rad, |e(3 s)| = " << final << " rad");
  CHECK(final < 1e-3 * e0.norm());

  // Negative control: for a model with internal forces, an error along the
  // internal-force direction w (robot 1's wheels ahead, robot 2's behind: a
  // stretch of the beam in the tandem start) is one the model cannot
  // correct, and the same check must fail for it.
  if constexpr (kHasInternalForces<Model>) {
    const WheelVector ew = WheelVector(0.05, 0.05, -0.05, -0.05);
    typename Loop::Vector xw = loop.start(ew, loop.model.theta());
    loop.run(xw, 3.0, law, [](double, const typename Loop::Vector&) {});
    INFO("along w: |e(0)| = " << ew.norm() << " rad, |e(3 s)| = " << Loop::error(xw).norm() << " rad");
    CHECK(Loop::error(xw).norm() > 0.1 * ew.norm());
  }
}

TEMPLATE_LIST_TEST_CASE(
    "Slotine-Li and adaptive Slotine-Li on the model itself: V never increases, the error decays",
    "[controllers][models][closed-loop]", RegisteredModels) {
  using Model = TestType;
  using Loop = ClosedLoop<Model>;
  const Loop loop;
  const WheelVector lambda = WheelVector::Constant(10.0), kD = WheelVector::Constant(5.0);
  const WheelVector e0 = loop.correctableError();

  SECTION("Slotine-Li with the exact model") {
    const SlotineLiT<Model> sl(loop.model, lambda, kD, loop.options);
    typename Loop::Vector x = loop.start(e0, loop.model.theta());
    const typename Loop::Law law = [&](const auto& q, const auto& u, const WheelReference& ref, const auto&,
                                       WheelVector& tau, auto&) { tau = sl.torque(q, u, ref); };
    const auto V = [&](const typename Loop::Vector& xs) {
      const Coordinates<Model> q = xs.template segment<Loop::kQ>(0);
      const WheelVector u = xs.template segment<4>(Loop::kQ);
      const Coordinates<Model> qr = xs.template segment<Loop::kQ>(Loop::kQ + 4);
      WheelReference ref;
      ref.qN = wheelAngles(qr);
      ref.qN_dot = xs.template segment<4>(2 * Loop::kQ + 4);
      ref.qN_ddot.setZero();  // s does not read it
      const WheelVector s = sl.sliding(q, u, ref).s;
      return 0.5 * s.dot(loop.model.at(q, u).massMatrix() * s);
    };
    const double V0 = V(x);
    double previous = V0, largestIncrease = -1.0;
    loop.run(x, 3.0, law, [&](double, const typename Loop::Vector& xs) {
      const double v = V(xs);
      largestIncrease = std::max(largestIncrease, v - previous);
      previous = v;
    });
    INFO("V(0) = " << V0 << " J, V(3 s) = " << previous << " J, largest increase " << largestIncrease
                   << " J; |e(3 s)| = " << Loop::error(x).norm() << " rad of " << e0.norm());
    CHECK(V0 > 0.0);
    CHECK(largestIncrease <= 1e-12 * V0);
    CHECK(previous < 1e-6 * V0);
    CHECK(Loop::error(x).norm() < 1e-2 * e0.norm());
  }

  SECTION("adaptive Slotine-Li from a 20 % wrong estimate") {
    Theta<Model> gamma = Theta<Model>(Model::unchecked(mistunedParameters(loop.p, 0.2)).theta()).cwiseAbs2();
    for (int i = 0; i < gamma.size(); ++i) gamma(i) = gamma(i) > 0 ? gamma(i) : 1.0;
    const AdaptiveSlotineLiT<Model> asl(loop.model, lambda, kD, gamma, loop.options);
    const Theta<Model> theta0 = Model::unchecked(mistunedParameters(loop.p, 0.2)).theta();
    typename Loop::Vector x = loop.start(e0, theta0);
    const typename Loop::Law law = [&](const auto& q, const auto& u, const WheelReference& ref,
                                       const auto& th, WheelVector& tau, auto& thd) {
      const auto out = asl.evaluate(q, u, ref, th);
      tau = out.tau;
      thd = out.thetaHatDot;
    };
    const auto V = [&](const typename Loop::Vector& xs) {
      WheelReference ref;
      ref.qN = wheelAngles(Coordinates<Model>(xs.template segment<Loop::kQ>(Loop::kQ + 4)));
      ref.qN_dot = xs.template segment<4>(2 * Loop::kQ + 4);
      ref.qN_ddot.setZero();
      return asl.lyapunov(loop.model, Coordinates<Model>(xs.template segment<Loop::kQ>(0)),
                          WheelVector(xs.template segment<4>(Loop::kQ)), ref,
                          Theta<Model>(xs.template segment<Loop::kTheta>(2 * Loop::kQ + 8)));
    };
    const double V0 = V(x);
    double previous = V0, largestIncrease = -1.0;
    loop.run(x, 3.0, law, [&](double, const typename Loop::Vector& xs) {
      const double v = V(xs);
      largestIncrease = std::max(largestIncrease, v - previous);
      previous = v;
    });
    INFO("V(0) = " << V0 << " J, V(3 s) = " << previous << " J, largest increase " << largestIncrease
                   << " J; |e(3 s)| = " << Loop::error(x).norm() << " rad of " << e0.norm());
    CHECK(largestIncrease <= 1e-12 * V0);
    CHECK(previous < V0);
    CHECK(Loop::error(x).norm() < 0.1 * e0.norm());
  }
}

TEST_CASE("controllers accept a run-time sized Map over a message's buffer", "[controllers]") {
  const Parameters p = Parameters::defaults();
  const PaperModel model(p);
  const ComputedTorque ct(model, WheelVector::Constant(100.0), WheelVector::Constant(20.0));
  double message[13] = {0.1, 0.2, 0.3, 0.1, 1.0, 2.0, 0.2, 3.0, 4.0, 1.0, 2.0, 3.0, 4.0};
  const Eigen::Map<Eigen::VectorXd> q(message, 9), u(message + 9, 4);
  WheelReference ref;
  ref.qN.setZero();
  ref.qN_dot.setOnes();
  ref.qN_ddot.setZero();
  const WheelVector expected = ct.torque(Configuration(q), WheelVector(u), ref);
  CHECK(ct.torque(q, u, ref) == expected);
}

// noexcept where the documentation says evaluation neither throws nor allocates.
namespace {
const Parameters kP = Parameters::defaults();
const Configuration kQ9 = Configuration::Zero();
const WheelVector kU = WheelVector::Ones();
const WheelReference kRef{};
const PaperModel kPaper(kP);
const pinned::PinnedModel kPinned(kP);
const Eigen::Vector2d kFy = Eigen::Vector2d::Zero();
const Eigen::Matrix<double, 13, 1> kX = Eigen::Matrix<double, 13, 1>::Zero();
}  // namespace
static_assert(noexcept(wheelAngles(kQ9)));
static_assert(noexcept(std::declval<const Trajectory&>().kinematics(0.0)));
static_assert(noexcept(std::declval<const Trajectory&>().evaluate(0.0)));
static_assert(noexcept(std::declval<const Trajectory&>().torques(0.0)));
static_assert(noexcept(pinned::frictionDemand(kP, kU, kFy)));
static_assert(noexcept(std::declval<const ComputedTorqueT<PaperModel>&>().torque(kQ9, kU, kRef)));
static_assert(noexcept(std::declval<const ComputedTorqueT<pinned::PinnedModel>&>().torque(kQ9, kU, kRef)));
static_assert(noexcept(std::declval<const SlotineLiT<pinned::PinnedModel>&>().torque(kQ9, kU, kRef)));
static_assert(noexcept(
    std::declval<const AdaptiveSlotineLiT<pinned::PinnedModel>&>().evaluate(kQ9, kU, kRef, kPinned.theta())));
static_assert(noexcept(stateDerivative(kPaper, kX, kU)));
