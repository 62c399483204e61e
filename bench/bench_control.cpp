// The controller designer's evaluations (include/coopdyn/control/regressor.hpp,
// controllers.hpp, linearization.hpp), on the same cycled random states as
// bench_main.cpp. The controllers hold their model (built once, outside the
// timed loop); <model> is closed_form for the paper's model (the name
// bench/report.py reads) and the registry's name for the others:
//  - regressor/closed_form: Y(q, q_N_dot, q_N_ddot) (4x10, eq. 4.4);
//  - reference_regressor/closed_form: Y(q, q_N_dot, q_Nr_dot, q_Nr_ddot);
//  - computed_torque/<model>, slotine_li/<model>: one torque of the
//    fixed-model controllers (a 20 % mistuned model, mistunedParameters());
//    the pinned beam's include the projection onto its feasible motions
//    (Slotine-Li's with the automatic time derivative of the projection);
//  - adaptive_slotine_li/<model>: torque and theta_hat_dot;
//  - plant_rhs/<model>: f(x, tau) = (generalizedVelocity(), forward dynamics);
//  - linearization/autodiff (paper), linearization/<model>_autodiff: f, A
//    (13x13) and B (13x4) by linearizeDynamics()
//    (AutoDiffScalar, 17 derivatives), against
//    linearization/central_difference: the paper's A and B by central
//    differences of stateDerivative() (2 x 17 = 34 evaluations of f).
// The pinned beam is timed on the same states (their wheel speeds are not
// all feasible for it; the evaluation's cost does not depend on that).
// Everything uses the integrator's default rolling-resistance width
// (kDefaultResistanceWidth, tanh), as the tracking controllers and the plant
// of `coopdyn track` do, so A carries the resistance's slope.
//
// The reference motion of each state is pre-generated too (a table parallel
// to the states, found from the state's index), so that nothing but the
// evaluation is timed. The controllers are constructed once, outside the
// timed loop.
//
// Checked before anything is timed (64 states): Y theta = the inverse
// dynamics; the reference regressor's Y theta_hat - K_D s = the Slotine-Li
// torque (which is written through the closed forms, not Y) = the adaptive
// controller's torque at theta_hat = theta(model), to 1e-10; and the
// automatic derivatives A, B against the central differences to 1e-6.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "bench_registry.hpp"
#include "coopdyn/control/controllers.hpp"
#include "coopdyn/control/linearization.hpp"
#include "coopdyn/control/regressor.hpp"
#include "coopdyn/models/registry.hpp"
#include "coopdyn/paper/inverse_dynamics.hpp"
#include "coopdyn/paper/regressor.hpp"
#include "support/control_inputs.hpp"

namespace coopdyn_bench {

namespace {

using coopdyn::DynamicParameters;
using StateVector = coopdyn::StateVectorT<coopdyn::PaperModel>;
using coopdyn::Regressor;
using coopdyn::WheelReference;
using coopdyn::WheelVector;

// coopdyn::kDefaultResistanceWidth (forward_simulation.hpp, which needs the
// integrator library; this file needs only the header-only core).
constexpr double kWidth = 1e-2;

// The tracking defaults (tracking_simulation.hpp): K_p 900, K_d 60,
// Lambda 20, K_D 10; the models 20 % off.
constexpr double kMistuning = 0.2;

/// What a controller or the linearisation takes besides a State.
struct ControlInput {
  WheelReference ref;    // the reference motion near the state
  StateVector x;         // (q, q_N_dot)
  WheelVector qNr_dot;   // Slotine-Li's reference velocity and acceleration,
  WheelVector qNr_ddot;  // for the reference regressor alone
};

const coopdyn::Parameters& model() {
  static const coopdyn::Parameters m = coopdyn::mistunedParameters(benchParameters(), kMistuning);
  return m;
}

/// The paper's model of the benchmark's parameters, held.
const coopdyn::PaperModel& heldPaper() { return benchModel<coopdyn::PaperModel>(); }

/// The evaluation options of Model at resistance width `width`.
template <typename Model = coopdyn::PaperModel>
typename Model::Options options(double width) {
  return coopdyn_test::widthOptions<Model>(width);
}

WheelVector lambdaGain() { return WheelVector::Constant(20.0); }
WheelVector kDGain() { return WheelVector::Constant(10.0); }

const std::vector<ControlInput>& controlInputs() {
  static const std::vector<ControlInput> inputs = [] {
    std::mt19937_64 rng(20261212u);
    const auto uniform = [&rng](double lo, double hi) {
      return std::uniform_real_distribution<double>(lo, hi)(rng);
    };
    const std::vector<State>& states = benchStates();
    std::vector<ControlInput> in(states.size());
    for (std::size_t k = 0; k < states.size(); ++k) {
      const State& s = states[k];
      ControlInput& c = in[k];
      const WheelVector qN = coopdyn::wheelAngles(s.q);
      for (int i = 0; i < coopdyn::kNumWheels; ++i) {
        c.ref.qN(i) = qN(i) + uniform(-0.1, 0.1);
        c.ref.qN_dot(i) = s.qN_dot(i) + uniform(-2.0, 2.0);
        c.ref.qN_ddot(i) = uniform(-50.0, 50.0);
      }
      c.x << s.q, s.qN_dot;
      const WheelVector e = qN - c.ref.qN;
      c.qNr_dot = c.ref.qN_dot - lambdaGain().cwiseProduct(e);
      c.qNr_ddot = c.ref.qN_ddot - lambdaGain().cwiseProduct(s.qN_dot - c.ref.qN_dot);
    }
    return in;
  }();
  return inputs;
}

/// Registers f(state, control input) as "<evaluation>/<variant>" on the
/// cycled states; the input is the state's row of controlInputs().
template <typename F>
void addControl(const std::string& name, F f) {
  const State* states = benchStates().data();
  const ControlInput* inputs = controlInputs().data();
  add(name, [f, states, inputs](const State& s) { return f(s, inputs[&s - states]); });
}

/// A and B of x_dot = f(x, tau) by central differences of
/// stateDerivative(): 2 (13 + 4) = 34 evaluations, step cbrt(eps)
/// scaled by max(1, |x_i|) (the step that balances the O(h^2) truncation
/// against rounding), taken as the representable difference (x + h) - x.
struct CentralDifference {
  coopdyn::StateMatrixT<coopdyn::PaperModel> A;
  coopdyn::InputMatrixT<coopdyn::PaperModel> B;
};

CentralDifference centralDifference(const StateVector& x, const WheelVector& tau, double width) {
  static const double step = std::cbrt(std::numeric_limits<double>::epsilon());
  CentralDifference out;
  StateVector xp = x, xm = x;
  for (int i = 0; i < coopdyn::kStateVectorSize<coopdyn::PaperModel>; ++i) {
    const double h = step * std::max(1.0, std::abs(x(i)));
    xp(i) = x(i) + h;
    xm(i) = x(i) - h;
    out.A.col(i) = (coopdyn::stateDerivative(heldPaper(), xp, tau, options(width)) -
                    coopdyn::stateDerivative(heldPaper(), xm, tau, options(width))) /
                   (xp(i) - xm(i));
    xp(i) = xm(i) = x(i);
  }
  WheelVector tp = tau, tm = tau;
  for (int i = 0; i < coopdyn::kNumWheels; ++i) {
    const double h = step * std::max(1.0, std::abs(tau(i)));
    tp(i) = tau(i) + h;
    tm(i) = tau(i) - h;
    out.B.col(i) = (coopdyn::stateDerivative(heldPaper(), x, tp, options(width)) -
                    coopdyn::stateDerivative(heldPaper(), x, tm, options(width))) /
                   (tp(i) - tm(i));
    tp(i) = tm(i) = tau(i);
  }
  return out;
}

DynamicParameters adaptationGain() {
  // Gamma = gamma diag(theta_k^2) with gamma = 10, as `coopdyn track` sets it.
  const DynamicParameters scale = coopdyn::dynamicParameters(model()).cwiseAbs();
  DynamicParameters g;
  for (int k = 0; k < coopdyn::kNumDynamicParameters; ++k)
    g(k) = 10.0 * (scale(k) > 0.0 ? scale(k) * scale(k) : 1.0);
  return g;
}

}  // namespace

void registerControl() {
  const coopdyn::Parameters& p = benchParameters();
  add("regressor/closed_form",
      [&p](const State& s) -> Regressor { return coopdyn::regressor(p, s.q, s.qN_dot, s.qN_ddot, kWidth); });
  addControl("reference_regressor/closed_form", [&p](const State& s, const ControlInput& c) -> Regressor {
    return coopdyn::referenceRegressor(p, s.q, s.qN_dot, c.qNr_dot, c.qNr_ddot, kWidth);
  });

  coopdyn::forEachModel([](auto tag) {
    using Model = typename decltype(tag)::Model;
    // The cycled states are the nine coordinates of the paper's q; a model with
    // more coordinates needs states of its own.
    if constexpr (coopdyn::ModelTraits<Model>::kNumCoordinates == coopdyn::kNumCoordinates) {
      // The paper's variants keep the names bench/report.py reads.
      const bool paper = std::is_same_v<Model, coopdyn::PaperModel>;
      const std::string name = paper ? "closed_form" : coopdyn::ModelTraits<Model>::kName;
      const std::string ad =
          paper ? "autodiff" : std::string(coopdyn::ModelTraits<Model>::kName) + "_autodiff";
      const Model wrong(model());
      const Model truth(benchParameters());
      const auto o = options<Model>(kWidth);
      const coopdyn::ComputedTorqueT<Model> ct(wrong, WheelVector::Constant(900.0),
                                               WheelVector::Constant(60.0), o);
      addControl("computed_torque/" + name, [ct](const State& s, const ControlInput& c) -> WheelVector {
        return ct.torque(s.q, s.qN_dot, c.ref);
      });
      const coopdyn::SlotineLiT<Model> sl(wrong, lambdaGain(), kDGain(), o);
      addControl("slotine_li/" + name, [sl](const State& s, const ControlInput& c) -> WheelVector {
        return sl.torque(s.q, s.qN_dot, c.ref);
      });
      using Theta = typename coopdyn::ModelBase<Model>::Theta;
      Theta gamma = Theta(wrong.theta()).cwiseAbs2();
      for (int k = 0; k < gamma.size(); ++k) gamma(k) = 10.0 * (gamma(k) > 0.0 ? gamma(k) : 1.0);
      const coopdyn::AdaptiveSlotineLiT<Model> asl(truth, lambdaGain(), kDGain(), gamma, o);
      const Theta thetaHat = wrong.theta();
      addControl("adaptive_slotine_li/" + name,
                 [asl, thetaHat](const State& s, const ControlInput& c) ->
                 typename coopdyn::AdaptiveSlotineLiT<Model>::Output {
                   return asl.evaluate(s.q, s.qN_dot, c.ref, thetaHat);
                 });
      addControl("plant_rhs/" + name,
                 [truth, o](const State& s, const ControlInput& c) -> coopdyn::StateVectorT<Model> {
                   return coopdyn::stateDerivative(truth, c.x, s.tau, o);
                 });
      addControl("linearization/" + ad,
                 [truth, o](const State& s, const ControlInput& c) -> coopdyn::LinearizationT<Model> {
                   return coopdyn::linearizeDynamics(truth, c.x, s.tau, o);
                 });
    }
  });
  addControl("linearization/central_difference",
             [](const State& s, const ControlInput& c) -> CentralDifference {
               return centralDifference(c.x, s.tau, kWidth);
             });
}

bool checkControl() {
  const coopdyn::Parameters& p = benchParameters();
  const coopdyn::Parameters& m = model();
  const DynamicParameters theta = coopdyn::dynamicParameters(p), thetaModel = coopdyn::dynamicParameters(m);
  const coopdyn::SlotineLi sl(coopdyn::PaperModel(m), lambdaGain(), kDGain(), options(kWidth));
  const coopdyn::AdaptiveSlotineLi asl(heldPaper(), lambdaGain(), kDGain(), adaptationGain(),
                                       options(kWidth));
  Check check;
  Check linearization(1e-6);
  for (std::size_t i = 0; i < 64; ++i) {
    const State& s = benchStates()[i];
    const ControlInput& c = controlInputs()[i];
    check("regressor: Y theta against the inverse dynamics",
          coopdyn::regressor(p, s.q, s.qN_dot, s.qN_ddot, kWidth) * theta,
          coopdyn::inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot, kWidth));
    const WheelVector tauSL = sl.torque(s.q, s.qN_dot, c.ref);
    const WheelVector sliding = sl.sliding(s.q, s.qN_dot, c.ref).s;
    check("reference regressor: Y theta_hat - K_D s against Slotine-Li",
          coopdyn::referenceRegressor(m, s.q, s.qN_dot, c.qNr_dot, c.qNr_ddot, kWidth) * thetaModel -
              kDGain().cwiseProduct(sliding),
          tauSL);
    check("adaptive Slotine-Li at theta_hat = theta(model) against Slotine-Li",
          asl.evaluate(s.q, s.qN_dot, c.ref, thetaModel).tau, tauSL);
    const coopdyn::LinearizationT<coopdyn::PaperModel> lin =
        coopdyn::linearizeDynamics(heldPaper(), c.x, s.tau, options(kWidth));
    check("linearization: f against stateDerivative", lin.f,
          coopdyn::stateDerivative(heldPaper(), c.x, s.tau, options(kWidth)));
    const CentralDifference fd = centralDifference(c.x, s.tau, kWidth);
    linearization("linearization: A by central differences against automatic differentiation", fd.A, lin.A);
    linearization("linearization: B by central differences against automatic differentiation", fd.B, lin.B);
  }
  char worst[32];
  std::snprintf(worst, sizeof worst, "%.2g", linearization.worst());
  benchmark::AddCustomContext("coopdyn_linearization_fd_error", worst);
  return check.ok() && linearization.ok();
}

}  // namespace coopdyn_bench
