// Microbenchmarks of every coopdyn evaluation, each closed form side by side
// with the generic formulation of the paper, with dynamic-size matrices
// (generic_dynamic.hpp) and with fixed-size ones (generic_fixed.hpp), and,
// when Pinocchio is found, with the same system as a Pinocchio tree
// (bench_pinocchio.cpp); the whole task (bench_task.cpp) and the controller
// designer's evaluations (bench_control.cpp) follow. Names are "<evaluation>/<variant>"; bench/report.py
// turns a JSON run into the table of medians and ratios.
//
// Before anything is timed, every variant is checked against the closed form
// on the first states: a benchmark of a wrong formula would be worthless.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_registry.hpp"
#include "bench_states.hpp"
#include "coopdyn/core/generalized_dynamics.hpp"
#include "coopdyn/core/rolling_resistance.hpp"
#include "coopdyn/core/sin_cos.hpp"
#include "coopdyn/paper/constraint_forces.hpp"
#include "coopdyn/paper/energy.hpp"
#include "coopdyn/paper/forward_dynamics.hpp"
#include "coopdyn/paper/inverse_dynamics.hpp"
#include "coopdyn/paper/kinematics.hpp"
#include "coopdyn/paper/paper_model.hpp"
#include "coopdyn/paper/projected_dynamics.hpp"
#include "generic_dynamic.hpp"
#include "generic_fixed.hpp"
#include "support/generic_products.hpp"

namespace {

using coopdyn::Configuration;
using coopdyn::ConstraintJacobian;
using coopdyn::ConstraintVector;
using coopdyn::GeneralizedMatrix;
using coopdyn::KinematicMatrix;
using coopdyn::WheelMatrix;
using coopdyn::WheelVector;
using coopdyn_bench::State;
using Eigen::MatrixXd;
using Eigen::VectorXd;
namespace dyn = coopdyn_bench::dynamic;
namespace fix = coopdyn_bench::fixed;

const coopdyn::Parameters& params() { return coopdyn_bench::benchParameters(); }

/// The model class, built (and validated) once, as a control loop holds it.
const coopdyn::PaperModel& model() { return coopdyn_bench::benchModel<coopdyn::PaperModel>(); }

/// Everything a controller reads at one state.
struct Everything {
  WheelMatrix MN;
  WheelVector bias;
  WheelVector tau;
  ConstraintVector lambda;
  double energy;
};

void registerCore() {
  using coopdyn_bench::add;
  const coopdyn::Parameters& p = params();

  // What bounds the closed forms: the sin/cos they need. FormationTerms takes
  // sin and cos of phi - beta_1 and phi - beta_2; D takes those of beta_1 and
  // beta_2; GCC turns each pair into one sincos call.
  add("sincos/1_pair", [](const State& s) -> double { return std::sin(s.q(3)) + std::cos(s.q(3)); });
  add("sincos/2_pairs", [](const State& s) -> double {
    const double a = s.q(2) - s.q(3), b = s.q(2) - s.q(6);
    return std::sin(a) * std::cos(b) + std::cos(a) * std::sin(b);
  });
  add("sincos/2_pairs_table", [](const State& s) -> double {
    // coopdyn::sinCos (core/sin_cos.hpp), what FormationTermsT uses for double.
    const double a = s.q(2) - s.q(3), b = s.q(2) - s.q(6);
    double sa, ca, sb, cb;
    coopdyn::sinCos(a, sa, ca);
    coopdyn::sinCos(b, sb, cb);
    return sa * cb + ca * sb;
  });
  add("FormationTerms/closed_form", [&p](const State& s) -> double {
    const coopdyn::FormationTerms<double> t(p, s.q);
    return t.a + t.b + t.aCos + t.bCos + t.sinDelta + t.cosDelta;
  });
  add("loop/overhead", [](const State& s) -> double { return s.q(3); });

  add("D/closed_form", [&p](const State& s) -> KinematicMatrix { return coopdyn::kinematicMatrix(p, s.q); });
  add("D/generic_dynamic", [&p](const State& s) -> MatrixXd { return dyn::kinematicMatrix(p, s.qX); });
  add("D_dot/closed_form", [&p](const State& s) -> KinematicMatrix {
    return coopdyn::kinematicMatrixDerivative(p, s.q, s.qN_dot);
  });
  add("D_dot/generic_dynamic",
      [&p](const State& s) -> MatrixXd { return dyn::kinematicMatrixDerivative(p, s.qX, s.qN_dotX); });
  add("J/closed_form",
      [&p](const State& s) -> ConstraintJacobian { return coopdyn::constraintJacobian(p, s.q); });
  add("J/generic_dynamic", [&p](const State& s) -> MatrixXd { return dyn::constraintJacobian(p, s.qX); });
  add("M/closed_form", [&p](const State& s) -> GeneralizedMatrix { return coopdyn::massMatrix(p, s.q); });
  add("M/generic_dynamic", [&p](const State& s) -> MatrixXd { return dyn::massMatrix(p, s.qX); });
  add("C_q_dot/closed_form",
      [&p](const State& s) -> Configuration { return coopdyn::coriolisMatrix(p, s.q, s.q_dot) * s.q_dot; });
  add("C_q_dot/generic_dynamic",
      [&p](const State& s) -> VectorXd { return dyn::coriolisMatrix(p, s.qX, s.q_dotX) * s.q_dotX; });

  add("M_N/closed_form",
      [&p](const State& s) -> WheelMatrix { return coopdyn::projectedMassMatrix(p, s.q); });
  add("M_N/generic_dynamic", [&p](const State& s) -> MatrixXd { return dyn::projectedMassMatrix(p, s.qX); });
  add("M_N/generic_fixed",
      [&p](const State& s) -> WheelMatrix { return coopdyn::generic::projectedMassMatrix(p, s.q); });
  add("C_N/closed_form",
      [&p](const State& s) -> WheelMatrix { return coopdyn::projectedCoriolisMatrix(p, s.q, s.qN_dot); });
  add("C_N/generic_dynamic",
      [&p](const State& s) -> MatrixXd { return dyn::projectedCoriolisMatrix(p, s.qX, s.qN_dotX); });
  add("C_N/generic_fixed", [&p](const State& s) -> WheelMatrix {
    return coopdyn::generic::projectedCoriolisMatrix(p, s.q, s.qN_dot);
  });
  add("C_N_qN_dot/closed_form",
      [&p](const State& s) -> WheelVector { return coopdyn::projectedBias(p, s.q, s.qN_dot); });
  add("C_N_qN_dot/generic_dynamic",
      [&p](const State& s) -> VectorXd { return dyn::projectedBias(p, s.qX, s.qN_dotX); });
  add("C_N_qN_dot/generic_fixed",
      [&p](const State& s) -> WheelVector { return fix::projectedBias(p, s.q, s.qN_dot); });
  add("Q_N/closed_form", [&p](const State& s) -> WheelVector {
    return coopdyn::projectedGeneralizedForces(p, s.qN_dot, s.tau);
  });
  add("Q_N/generic_dynamic", [&p](const State& s) -> VectorXd {
    return dyn::projectedGeneralizedForces(p, s.qX, s.qN_dotX, s.tauX);
  });
  add("Q_N/generic_fixed", [&p](const State& s) -> WheelVector {
    return fix::projectedGeneralizedForces(p, s.q, s.qN_dot, s.tau);
  });
  add("inverse_dynamics/closed_form",
      [&p](const State& s) -> WheelVector { return coopdyn::inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot); });
  add("inverse_dynamics/generic_dynamic",
      [&p](const State& s) -> VectorXd { return dyn::inverseDynamics(p, s.qX, s.qN_dotX, s.qN_ddotX); });
  add("inverse_dynamics/generic_fixed",
      [&p](const State& s) -> WheelVector { return fix::inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot); });
  add("forward_dynamics/closed_form",
      [&p](const State& s) -> WheelVector { return coopdyn::forwardDynamics(p, s.q, s.qN_dot, s.tau); });
  add("forward_dynamics/generic_dynamic",
      [&p](const State& s) -> VectorXd { return dyn::forwardDynamics(p, s.qX, s.qN_dotX, s.tauX); });
  add("forward_dynamics/generic_fixed",
      [&p](const State& s) -> WheelVector { return fix::forwardDynamics(p, s.q, s.qN_dot, s.tau); });
  // The integrator's right-hand side uses the smooth resistance (tanh),
  // which costs four tanh calls more than the exact sign.
  add("forward_dynamics_tanh/closed_form", [&p](const State& s) -> WheelVector {
    return coopdyn::forwardDynamics(p, s.q, s.qN_dot, s.tau, 0.05);
  });
  add("lambda/closed_form", [&p](const State& s) -> ConstraintVector {
    return coopdyn::constraintForces(p, s.q, s.qN_dot, s.qN_ddot);
  });
  add("lambda/generic_dynamic", [&p](const State& s) -> VectorXd {
    return dyn::constraintForces(p, s.qX, s.qN_dotX, s.qN_ddotX, s.tau_idX);
  });
  add("lambda/generic_fixed", [&p](const State& s) -> ConstraintVector {
    return fix::constraintForces(p, s.q, s.qN_dot, s.qN_ddot, s.tau_id);
  });
  add("energy/closed_form",
      [&p](const State& s) -> double { return coopdyn::projectedKineticEnergy(p, s.q, s.qN_dot); });
  add("energy/generic_dynamic",
      [&p](const State& s) -> double { return dyn::kineticEnergy(p, s.qX, s.qN_dotX); });
  add("energy/generic_fixed",
      [&p](const State& s) -> double { return fix::kineticEnergy(p, s.q, s.qN_dot); });
}

// The model class (paper_model.hpp): model built once, one PaperState per
// state; and everything a controller reads at one state, through the class
// and as the sum of the free-function calls.
void registerModel() {
  using coopdyn_bench::add;
  const coopdyn::Parameters& p = params();
  const coopdyn::PaperModel& m = model();
  add("M_N/model_class", [&m](const State& s) -> WheelMatrix { return m.at(s.q, s.qN_dot).massMatrix(); });
  add("C_N/model_class",
      [&m](const State& s) -> WheelMatrix { return m.at(s.q, s.qN_dot).coriolisMatrix(); });
  add("C_N_qN_dot/model_class", [&m](const State& s) -> WheelVector { return m.at(s.q, s.qN_dot).bias(); });
  add("inverse_dynamics/model_class",
      [&m](const State& s) -> WheelVector { return m.at(s.q, s.qN_dot).inverseDynamics(s.qN_ddot); });
  add("forward_dynamics/model_class",
      [&m](const State& s) -> WheelVector { return m.at(s.q, s.qN_dot).forwardDynamics(s.tau); });
  add("lambda/model_class",
      [&m](const State& s) -> ConstraintVector { return m.at(s.q, s.qN_dot).constraintForces(s.qN_ddot); });
  add("energy/model_class", [&m](const State& s) -> double { return m.at(s.q, s.qN_dot).kineticEnergy(); });
  add("everything/model_class", [&m](const State& s) -> Everything {
    const coopdyn::PaperState st = m.at(s.q, s.qN_dot);
    return {st.massMatrix(), st.bias(), st.inverseDynamics(s.qN_ddot), st.constraintForces(s.qN_ddot),
            st.kineticEnergy()};
  });
  add("everything/closed_form", [&p](const State& s) -> Everything {
    return {coopdyn::projectedMassMatrix(p, s.q), coopdyn::projectedBias(p, s.q, s.qN_dot),
            coopdyn::inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot),
            coopdyn::constraintForces(p, s.q, s.qN_dot, s.qN_ddot),
            coopdyn::projectedKineticEnergy(p, s.q, s.qN_dot)};
  });
}

// Every variant against the closed form on the first states; a relative
// error above 1e-10 means a benchmark would time a wrong formula.
bool checkCore() {
  using coopdyn_bench::Check;
  const coopdyn::Parameters& p = params();
  Check check;
  for (std::size_t i = 0; i < 64; ++i) {
    const State& s = coopdyn_bench::benchStates()[i];
    check("D", dyn::kinematicMatrix(p, s.qX), coopdyn::kinematicMatrix(p, s.q));
    check("D_dot", dyn::kinematicMatrixDerivative(p, s.qX, s.qN_dotX),
          coopdyn::kinematicMatrixDerivative(p, s.q, s.qN_dot));
    check("J", dyn::constraintJacobian(p, s.qX), coopdyn::constraintJacobian(p, s.q));
    check("M", dyn::massMatrix(p, s.qX), coopdyn::massMatrix(p, s.q));
    check("C", dyn::coriolisMatrix(p, s.qX, s.q_dotX), coopdyn::coriolisMatrix(p, s.q, s.q_dot));
    const WheelMatrix MN = coopdyn::projectedMassMatrix(p, s.q);
    check("M_N dynamic", dyn::projectedMassMatrix(p, s.qX), MN);
    check("M_N fixed", coopdyn::generic::projectedMassMatrix(p, s.q), MN);
    const WheelMatrix CN = coopdyn::projectedCoriolisMatrix(p, s.q, s.qN_dot);
    check("C_N dynamic", dyn::projectedCoriolisMatrix(p, s.qX, s.qN_dotX), CN);
    check("C_N fixed", coopdyn::generic::projectedCoriolisMatrix(p, s.q, s.qN_dot), CN);
    const WheelVector h = coopdyn::projectedBias(p, s.q, s.qN_dot);
    check("C_N q_N_dot dynamic", dyn::projectedBias(p, s.qX, s.qN_dotX), h);
    check("C_N q_N_dot fixed", fix::projectedBias(p, s.q, s.qN_dot), h);
    const WheelVector QN = coopdyn::projectedGeneralizedForces(p, s.qN_dot, s.tau);
    check("Q_N dynamic", dyn::projectedGeneralizedForces(p, s.qX, s.qN_dotX, s.tauX), QN);
    check("Q_N fixed", fix::projectedGeneralizedForces(p, s.q, s.qN_dot, s.tau), QN);
    const WheelVector tau = coopdyn::inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot);
    check("inverse dynamics dynamic", dyn::inverseDynamics(p, s.qX, s.qN_dotX, s.qN_ddotX), tau);
    check("inverse dynamics fixed", fix::inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot), tau);
    const WheelVector acc = coopdyn::forwardDynamics(p, s.q, s.qN_dot, s.tau);
    check("forward dynamics dynamic", dyn::forwardDynamics(p, s.qX, s.qN_dotX, s.tauX), acc);
    check("forward dynamics fixed", fix::forwardDynamics(p, s.q, s.qN_dot, s.tau), acc);
    const ConstraintVector lambda = coopdyn::constraintForces(p, s.q, s.qN_dot, s.qN_ddot);
    check("lambda dynamic", dyn::constraintForces(p, s.qX, s.qN_dotX, s.qN_ddotX, s.tau_idX), lambda);
    check("lambda fixed", fix::constraintForces(p, s.q, s.qN_dot, s.qN_ddot, s.tau_id), lambda);
    const double E = coopdyn::projectedKineticEnergy(p, s.q, s.qN_dot);
    check.scalar("energy dynamic", dyn::kineticEnergy(p, s.qX, s.qN_dotX), E);
    check.scalar("energy fixed", fix::kineticEnergy(p, s.q, s.qN_dot), E);
    const coopdyn::PaperState st = model().at(s.q, s.qN_dot);
    check("M_N model class", st.massMatrix(), MN);
    check("C_N model class", st.coriolisMatrix(), CN);
    check("C_N q_N_dot model class", st.bias(), h);
    check("inverse dynamics model class", st.inverseDynamics(s.qN_ddot), tau);
    check("forward dynamics model class", st.forwardDynamics(s.tau), acc);
    check("lambda model class", st.constraintForces(s.qN_ddot), lambda);
    check.scalar("energy model class", st.kineticEnergy(), E);
  }
  return check.ok();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string buildType = COOPDYN_BENCH_BUILD_TYPE;
  bool release = buildType == "Release";
#ifndef NDEBUG
  release = false;
#endif
  if (!release) {
    std::fprintf(stderr,
                 "\n"
                 "**********************************************************************\n"
                 "* WARNING: coopdyn_bench was built as '%s'%s.\n"
                 "* Timings of a non-Release build say nothing about coopdyn. Rebuild\n"
                 "* with -DCMAKE_BUILD_TYPE=Release (bench/run.sh does).\n"
                 "**********************************************************************\n\n",
                 buildType.c_str(),
#ifndef NDEBUG
                 " with assertions on"
#else
                 ""
#endif
    );
  }
  benchmark::AddCustomContext("coopdyn_build_type", buildType);
  benchmark::AddCustomContext("coopdyn_compiler", COOPDYN_BENCH_COMPILER);
  benchmark::AddCustomContext("coopdyn_cxx_flags", COOPDYN_BENCH_CXX_FLAGS);
  benchmark::AddCustomContext("coopdyn_eigen", std::to_string(EIGEN_WORLD_VERSION) + "." +
                                                   std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                                   std::to_string(EIGEN_MINOR_VERSION));

  bool ok = checkCore();
  registerCore();
  registerModel();
#ifdef COOPDYN_BENCH_HAVE_PINOCCHIO
  ok = coopdyn_bench::checkPinocchio() && ok;
  coopdyn_bench::registerPinocchio();
  benchmark::AddCustomContext("coopdyn_pinocchio", coopdyn_bench::pinocchioVersion());
#else
  benchmark::AddCustomContext("coopdyn_pinocchio", "not found");
#endif
#ifdef COOPDYN_BENCH_HAVE_TASK
  ok = coopdyn_bench::checkTask() && ok;
  coopdyn_bench::registerTask();
#endif
  ok = coopdyn_bench::checkControl() && ok;
  coopdyn_bench::registerControl();
  ok = coopdyn_bench::checkPinned() && ok;
  coopdyn_bench::registerPinned();
  ok = coopdyn_bench::checkModels() && ok;
  coopdyn_bench::registerModels();
  ok = coopdyn_bench::checkLinearizations() && ok;
  coopdyn_bench::registerLinearizations();
  ok = coopdyn_bench::checkPlan() && ok;
  coopdyn_bench::registerPlan();
  if (!ok) {
    std::fprintf(stderr, "coopdyn_bench: a variant disagrees with the closed form; nothing is timed.\n");
    return 1;
  }

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
