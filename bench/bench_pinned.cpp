// The pinned beam's closed forms side by side with the paper model's closed
// forms and with generic formulations of the same pinned system
// (generic_pinned.hpp: the null-space projection of eq. 3.8, the
// Newton-Euler equations of the bodies as a dense 10x10 linear solve, and
// the KKT system [M J_p^T; J_p 0] (15x15) for forward dynamics). Inputs are feasible states of the pinned beam, pre-generated and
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
#include "generic_pinned.hpp"

namespace coopdyn_bench {
namespace {

using coopdyn::Configuration;
using coopdyn::GeneralizedMatrix;
using coopdyn::Parameters;
using coopdyn::WheelVector;
namespace pinned = coopdyn::pinned;
using namespace pinned_generic;  // the generic formulations (generic_pinned.hpp)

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
    const pinned::PinnedState st = benchModel<pinned::PinnedModel>().at(s.q, s.qN_dot);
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
  const pinned::PinnedModel& m = benchModel<pinned::PinnedModel>();
  const coopdyn::PaperModel& paper = benchModel<coopdyn::PaperModel>();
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
