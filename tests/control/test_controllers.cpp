// The tracking controllers on the paper's model, checked against the model and
// its generic products without an integrator:
// the closed-loop error equations each law promises, the Lyapunov rate of the
// adaptive law, and the agreement of the closed-form and regressor paths.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "coopdyn/control/controllers.hpp"
#include "coopdyn/paper/forward_dynamics.hpp"
#include "coopdyn/paper/kinematics.hpp"
#include "coopdyn/paper/regressor.hpp"
#include "support/control_inputs.hpp"
#include "support/generic_products.hpp"
#include "support/random_model.hpp"
#include "support/tolerance.hpp"

using namespace coopdyn;
using coopdyn_test::RandomModel;
using coopdyn_test::randomReference;
using coopdyn_test::relativeError;
using Options = EvaluationOptionsT<double>;

namespace {

WheelVector positive(RandomModel& rng, double lo, double hi) { return rng.vector4(lo, hi); }

DynamicParameters randomGamma(RandomModel& rng) {
  DynamicParameters g;
  for (int k = 0; k < kNumDynamicParameters; ++k) g(k) = rng.uniform(0.01, 10.0);
  return g;
}

}  // namespace

TEST_CASE("computed torque with an exact model imposes e_ddot + Kd e_dot + Kp e = 0", "[controllers]") {
  RandomModel rng(21);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Parameters p = rng.parameters();
    const double width = (k % 2 == 0) ? 0.0 : 0.05;
    const WheelVector kp = positive(rng, 1.0, 1e4), kd = positive(rng, 1.0, 200.0);
    const ComputedTorque ct(PaperModel(p), kp, kd, Options{width});
    const Configuration q = rng.configuration();
    const WheelVector u = rng.wheelSpeeds();
    const WheelReference ref = randomReference(rng);
    const WheelVector a = forwardDynamics(p, q, u, ct.torque(q, u, ref), width);
    const WheelVector e = wheelAngles(q) - ref.qN, e_dot = u - ref.qN_dot;
    const WheelVector expected = ref.qN_ddot - kd.cwiseProduct(e_dot) - kp.cwiseProduct(e);
    worst = std::max(worst, relativeError(a, expected));
  }
  INFO("worst relative error " << worst);
  CHECK(worst < 1e-10);
}

TEST_CASE("Slotine-Li with an exact model imposes M_N s_dot + C_N s + K_D s = 0", "[controllers]") {
  RandomModel rng(22);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Parameters p = rng.parameters();
    const double width = (k % 2 == 0) ? 0.0 : 0.05;
    const WheelVector lambda = positive(rng, 0.5, 50.0), kD = positive(rng, 0.1, 50.0);
    const SlotineLi sl(PaperModel(p), lambda, kD, Options{width});
    const Configuration q = rng.configuration();
    const WheelVector u = rng.wheelSpeeds();
    const WheelReference ref = randomReference(rng);
    const WheelVector tau = sl.torque(q, u, ref);
    const WheelVector a = forwardDynamics(p, q, u, tau, width);
    const SlidingTerms t = sl.sliding(q, u, ref);
    // Generic products as the independent reference.
    const WheelVector residual = generic::projectedMassMatrix(p, q) * (a - t.qNr_ddot) +
                                 generic::projectedCoriolisMatrix(p, q, u) * t.s + kD.cwiseProduct(t.s);
    worst = std::max(worst, residual.norm() / tau.norm());
  }
  INFO("worst residual / |tau| " << worst);
  CHECK(worst < 1e-10);
}

TEST_CASE("adaptive Slotine-Li with the true theta gives the Slotine-Li torque", "[controllers]") {
  // Regressor path against the closed-form path.
  RandomModel rng(23);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Parameters p = rng.parameters();
    const double width = (k % 2 == 0) ? 0.0 : 0.05;
    const WheelVector lambda = positive(rng, 0.5, 50.0), kD = positive(rng, 0.1, 50.0);
    const SlotineLi sl(PaperModel(p), lambda, kD, Options{width});
    const AdaptiveSlotineLi asl(PaperModel(p), lambda, kD, randomGamma(rng), Options{width});
    const Configuration q = rng.configuration();
    const WheelVector u = rng.wheelSpeeds();
    const WheelReference ref = randomReference(rng);
    const WheelVector expected = sl.torque(q, u, ref);
    const WheelVector tau = asl.evaluate(q, u, ref, dynamicParameters(p)).tau;
    worst = std::max(worst, relativeError(tau, expected));
  }
  INFO("worst relative error " << worst);
  CHECK(worst < 1e-12);
}

TEST_CASE("the adaptive law makes dV/dt = -s^T K_D s for any estimate", "[controllers]") {
  // dV/dt by a central difference along the closed-loop flow: q_dot = D
  // q_N_dot, q_N_ddot from the plant under the controller's torque, the
  // reference moving with its own derivatives (a random jerk), theta_hat with
  // the adaptation law. A wrong sign in the law leaves +- 2 s^T Y theta_err.
  RandomModel rng(24);
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    const Parameters p = rng.parameters();
    const double width = (k % 2 == 0) ? 0.0 : 0.05;
    const WheelVector lambda = positive(rng, 0.5, 20.0), kD = positive(rng, 0.1, 20.0);
    const AdaptiveSlotineLi asl(PaperModel(p), lambda, kD, randomGamma(rng), Options{width});
    const Configuration q = rng.configuration();
    const WheelVector u = rng.vector4(0.5, 5.0).cwiseProduct(rng.vector4(-1.0, 1.0).cwiseSign());
    const WheelReference ref = randomReference(rng);
    const WheelVector jerk = rng.vector4(-50.0, 50.0);
    DynamicParameters theta_hat = dynamicParameters(rng.parameters());
    const AdaptiveSlotineLi::Output out = asl.evaluate(q, u, ref, theta_hat);
    const WheelVector a = forwardDynamics(p, q, u, out.tau, width);
    const Configuration q_dot = generalizedVelocity(p, q, u);
    const SlidingTerms t = asl.sliding(q, u, ref);

    const auto V = [&](double h) {
      WheelReference r;
      r.qN = ref.qN + h * ref.qN_dot;
      r.qN_dot = ref.qN_dot + h * ref.qN_ddot;
      r.qN_ddot = ref.qN_ddot + h * jerk;
      const Configuration qh = q + h * q_dot;
      const WheelVector uh = u + h * a;
      const DynamicParameters th = theta_hat + h * out.thetaHatDot;
      return asl.lyapunov(PaperModel(p), qh, uh, r, th);
    };
    const double h = 1e-6;
    const double V_dot = (V(h) - V(-h)) / (2.0 * h);
    const double expected = -t.s.dot(kD.cwiseProduct(t.s));
    // Scale: the size of the terms that must cancel.
    const double scale = std::abs(expected) + std::abs(t.s.dot(out.tau)) + 1e-12;
    worst = std::max(worst, std::abs(V_dot - expected) / scale);
  }
  INFO("worst |V_dot + s^T K_D s| / scale " << worst);
  CHECK(worst < 1e-6);
}

TEST_CASE("the Lyapunov function is s^T M_N s / 2 + theta_err^T Gamma^-1 theta_err / 2", "[controllers]") {
  RandomModel rng(25);
  const Parameters p = rng.parameters();
  const WheelVector lambda = positive(rng, 0.5, 20.0), kD = positive(rng, 0.1, 20.0);
  const DynamicParameters gamma = randomGamma(rng);
  const PaperModel model(p);
  const AdaptiveSlotineLi asl(model, lambda, kD, gamma);
  const Configuration q = rng.configuration();
  const WheelVector u = rng.wheelSpeeds();
  const WheelReference ref = randomReference(rng);
  const DynamicParameters theta_hat = dynamicParameters(rng.parameters());
  // s = e_dot + Lambda e: the paper's model needs no projection.
  const WheelVector s = (u - ref.qN_dot) + lambda.cwiseProduct(wheelAngles(q) - ref.qN);
  CHECK(relativeError(asl.sliding(q, u, ref).s, s) < 1e-15);
  const DynamicParameters err = theta_hat - dynamicParameters(p);
  const double expected = 0.5 * s.dot(generic::projectedMassMatrix(p, q) * s) +
                          0.5 * err.dot(gamma.cwiseInverse().asDiagonal() * err);
  CHECK(asl.lyapunov(model, q, u, ref, theta_hat) == Approx(expected).epsilon(1e-12));
}

TEST_CASE("mistuned parameters are 20 % off everywhere but in r and l1", "[controllers]") {
  const Parameters p = Parameters::defaults();
  const Parameters m = mistunedParameters(p, 0.2);
  const auto off = [](double wrong, double right) { return std::abs(wrong / right - 1.0); };
  CHECK(m.r == p.r);
  CHECK(m.l1 == p.l1);
  for (const auto& pair :
       {std::make_pair(m.m0, p.m0), std::make_pair(m.m1, p.m1), std::make_pair(m.m11, p.m11),
        std::make_pair(m.I0z, p.I0z), std::make_pair(m.Iz1, p.Iz1), std::make_pair(m.Iz11, p.Iz11),
        std::make_pair(m.Ix11, p.Ix11), std::make_pair(m.l, p.l), std::make_pair(m.l2, p.l2)}) {
    CHECK(off(pair.first, pair.second) == Approx(0.2).epsilon(1e-12));
  }
  for (int i = 0; i < 4; ++i) {
    CHECK(off(m.f(i), p.f(i)) == Approx(0.2).epsilon(1e-12));
    CHECK(off(m.N(i), p.N(i)) == Approx(0.2).epsilon(1e-12));
  }
  CHECK(m.m0 > p.m0);
  CHECK(m.m1 < p.m1);
  CHECK_NOTHROW(m.validate());
}

TEST_CASE("controllers reject non-positive gains and name them", "[controllers]") {
  const Parameters p = Parameters::defaults();
  const PaperModel model(p);
  const WheelVector good = WheelVector::Constant(10.0);
  WheelVector bad = good;
  bad(2) = 0.0;
  const auto field = [](auto make) -> std::string {
    try {
      make();
    } catch (const ParameterError& e) {
      return e.field();
    }
    return "";
  };
  CHECK(field([&] { ComputedTorque(model, bad, good); }) == "kp[2]");
  CHECK(field([&] { ComputedTorque(model, good, bad); }) == "kd[2]");
  CHECK(field([&] { SlotineLi(model, bad, good); }) == "lambda[2]");
  CHECK(field([&] { SlotineLi(model, good, good, Options{-1.0}); }) == "width");
  CHECK(field([&] { ComputedTorque(model, good, good); }).empty());
  CHECK_FALSE(ComputedTorque::validGains(good, bad));
  CHECK(ComputedTorque::validGains(good, good));
  DynamicParameters gamma = DynamicParameters::Ones();
  gamma(kThetaMuL) = -1.0;
  CHECK(field([&] { AdaptiveSlotineLi(model, good, good, gamma); }) ==
        "gamma[" + std::to_string(kThetaMuL) + "]");
  Parameters broken = p;
  broken.r = -1.0;
  CHECK(field([&] { SlotineLi(PaperModel(broken), good, good); }) == "r");
}
