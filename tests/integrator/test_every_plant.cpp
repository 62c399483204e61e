// ForwardSimulator for every registered model (models/registry.hpp), chosen
// by its name: the model's own inverse-dynamics torques of the default task,
// applied open loop from the task's start, reproduce the task (independent
// reference: the task's analytic inverse kinematics); under arbitrary
// torques E(t) - E(0) = W_tau + W_res (the work quadratures, against the
// model's own kineticEnergy()); the sample's internal forces and speed
// residuals are the model's, sized per model. A negative control shows that
// the round-trip bound rejects torques 0.1 % off.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "coopdyn/models/formation_configuration.hpp"
#include "coopdyn/models/model_options.hpp"
#include "coopdyn/models/registry.hpp"
#include "coopdyn/simulation/forward_simulation.hpp"
#include "coopdyn/task/task.hpp"
#include "support/linspace.hpp"
#include "support/random_model.hpp"

using coopdyn::IntegratorOptions;
using coopdyn::Parameters;
using coopdyn::PlantConfiguration;
using coopdyn::SimulationSample;
using coopdyn::Task;
using coopdyn::Trajectory;
using coopdyn::WheelVector;
using coopdyn_test::linspace;

namespace {

template <typename Model>
IntegratorOptions optionsOf() {
  IntegratorOptions o;
  o.model = coopdyn::ModelTraits<Model>::kName;
  return o;
}

struct Deviation {
  double position = 0.0;  // max |x_M, y_M error| (m)
  double angle = 0.0;     // max error of the other coordinates (rad; m for a distance d)
  double speed = 0.0;     // max |wheel speed error| (rad/s)
  long steps = 0;
};

// The model's torques of the task's motion (the default allocation: zero
// internal force where it has one) times scale, open loop from the task's start.
template <typename Model>
Deviation roundTrip(const Task& task, double scale) {
  const Parameters p = Parameters::defaults();
  const IntegratorOptions options = optionsOf<Model>();
  const Trajectory trajectory(p, task, options.resistance_width);
  const Model model(p);
  typename Model::Options evaluation{};
  evaluation.resistance_width = options.resistance_width;
  const auto torque = [&](double t, const PlantConfiguration&, const WheelVector&) {
    const coopdyn::FormationState s = trajectory.kinematics(t);
    const WheelVector tau = model.at(coopdyn::formationConfiguration<Model>(p, s.q), s.qN_dot)
                                .inverseDynamics(s.qN_ddot, evaluation);
    return (scale * tau).eval();
  };
  const coopdyn::FormationState start = trajectory.kinematics(0.0);
  const coopdyn::Breakpoints& knots = trajectory.path().breakpoints();
  const std::vector<double> breakpoints(knots.t.begin(), knots.t.begin() + knots.count);
  const coopdyn::SimulationResult r =
      coopdyn::simulate(p, torque, 0.0, coopdyn::formationConfiguration<Model>(p, start.q), start.qN_dot,
                        linspace(0.0, task.duration, 401), options, breakpoints);
  Deviation out;
  out.steps = r.statistics.steps;
  for (const SimulationSample& s : r.samples) {
    const coopdyn::FormationState ref = trajectory.kinematics(s.t);
    REQUIRE(s.q.size() == Model::kNumCoordinates);
    const typename Model::Configuration e = s.q - coopdyn::formationConfiguration<Model>(p, ref.q);
    out.position = std::max({out.position, std::abs(e(coopdyn::kXM)), std::abs(e(coopdyn::kYM))});
    out.angle = std::max(out.angle, e.tail(Model::kNumCoordinates - 2).cwiseAbs().maxCoeff());
    out.speed = std::max(out.speed, (s.qN_dot - ref.qN_dot).cwiseAbs().maxCoeff());
  }
  return out;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE(
    "every plant: its inverse-dynamics torques of the default task, open loop, reproduce the "
    "task to 1e-6 m and 1e-5 rad; 0.1 % more torque does not",
    "[integrator][models][round-trip]", coopdyn::RegisteredModels) {
  using Model = TestType;
  const char* name = coopdyn::ModelTraits<Model>::kName;
  const Deviation d = roundTrip<Model>(Task::defaultTask(), 1.0);
  std::printf("[every plant] %s, default task open loop: %.3g m, %.3g rad, %.3g rad/s, %ld steps\n", name,
              d.position, d.angle, d.speed, d.steps);
  // Measured at the default tolerances (1e-12): paper 1.8e-10 m, 7.7e-9 rad;
  // pinned 2.6e-8 m, 4.4e-7 rad; slot 5.7e-8 m, 1.5e-6 rad (its free slot
  // along the tandem beam is the least damped mode). One bound for every model.
  CHECK(d.position < 1e-6);
  CHECK(d.angle < 1e-5);
  CHECK(d.speed < 1e-5);
  // Negative control: the bound is tight enough to see a 0.1 % torque error.
  const Deviation wrong = roundTrip<Model>(Task::defaultTask(), 1.001);
  std::printf("[every plant] %s, torques 0.1 %% high: %.3g m, %.3g rad\n", name, wrong.position, wrong.angle);
  CHECK(std::max(wrong.position, wrong.angle) > 1e-4);
}

TEMPLATE_LIST_TEST_CASE(
    "every plant: under torques and rolling resistance E(t) - E(0) = W_tau + W_res, with "
    "the model's energy, internal forces and speed residuals in each sample",
    "[integrator][models][energy]", coopdyn::RegisteredModels) {
  using Model = TestType;
  const char* name = coopdyn::ModelTraits<Model>::kName;
  coopdyn_test::RandomModel rnd(coopdyn_test::kSeed + 70);
  for (int trial = 0; trial < 3; ++trial) {
    const Parameters p = rnd.parameters();
    const Model model(p);
    const typename Model::Configuration q0 = coopdyn::formationConfiguration<Model>(p, rnd.configuration());
    // Feasible initial speeds (at rest for the first trial: the wheels pass
    // through the regularised sign).
    const WheelVector w0 = trial == 0
                               ? WheelVector::Zero().eval()
                               : WheelVector(model.at(q0, rnd.vector4(-3.0, 3.0)).feasibleWheelSpeeds());
    const WheelVector amplitude = rnd.vector4(-2.0, 2.0), frequency = rnd.vector4(0.5, 3.0),
                      phase = rnd.vector4(0.0, 2.0 * M_PI);
    const auto torque = [&](double t, const PlantConfiguration&, const WheelVector& w) {
      WheelVector tau;
      for (int i = 0; i < 4; ++i) tau(i) = amplitude(i) * std::sin(frequency(i) * t + phase(i));
      return (tau - 0.05 * w).eval();
    };
    IntegratorOptions o = optionsOf<Model>();
    o.relative_tolerance = 1e-11;
    o.absolute_tolerance = 1e-11;
    coopdyn::ForwardSimulator sim(p, torque, o);
    CHECK(sim.numCoordinates() == Model::kNumCoordinates);
    CHECK(sim.numInternalForces() == Model::kNumInternalForces);
    sim.reset(0.0, q0, w0);
    double scale = 0.0, balance = 0.0, resistance = 0.0, e0 = 0.0;
    for (const double t : linspace(0.0, 5.0, 501)) {
      const SimulationSample s = sim.advance(t);
      if (t == 0.0) e0 = s.energy;
      const typename Model::Configuration q = s.q;
      const auto state = model.at(q, s.qN_dot);
      // The sample's quantities are the model's own, sized per model.
      CHECK(s.energy == state.kineticEnergy());
      REQUIRE(s.internal_forces.size() == Model::kNumInternalForces);
      REQUIRE(s.speed_residual.size() == Model::kNumInternalForces);
      typename Model::Options evaluation{};
      evaluation.resistance_width = o.resistance_width;
      if constexpr (coopdyn::HasStabilization<typename Model::Options>::value) {
        evaluation.stabilization = coopdyn::kDefaultConstraintStabilization;
      }
      const auto f = state.forwardSolution(s.tau, evaluation);
      CHECK(s.qN_ddot == f.qN_ddot);
      for (int k = 0; k < Model::kNumInternalForces; ++k) {
        CHECK(s.internal_forces(k) == f.internal_forces(k));
        CHECK(s.speed_residual(k) == state.speedResidual()(k));
        CHECK(std::abs(s.speed_residual(k)) < 1e-9);
      }
      scale = std::max({scale, s.energy, std::abs(s.torque_work)});
      balance = std::max(balance, std::abs(s.energy - e0 - s.torque_work - s.resistance_work));
      resistance = std::min(resistance, s.resistance_work);
    }
    std::printf(
        "[every plant] %s balance, trial %d: energy scale %.4g J, resistance work %.4g J, "
        "max |dE - W| %.3g J\n",
        name, trial, scale, resistance, balance);
    CHECK(resistance < 0.0);
    CHECK(balance < 1e-8 * scale);
  }
}

TEST_CASE("every plant: a model is chosen by its registry name; other names and foreign options are refused",
          "[integrator][models][errors]") {
  const Parameters p = Parameters::defaults();
  const auto zero = [](double, const PlantConfiguration&, const WheelVector&) {
    return WheelVector::Zero().eval();
  };
  for (const std::string& name : coopdyn::modelNames()) {
    IntegratorOptions o;
    o.model = name;
    CHECK_NOTHROW(coopdyn::ForwardSimulator(p, zero, o));
    // constraint_stabilization: accepted exactly by the models that list it.
    o.constraint_stabilization = 2.0;
    if (coopdyn::modelHasOption(name, "constraint_stabilization")) {
      CHECK_NOTHROW(coopdyn::ForwardSimulator(p, zero, o));
    } else {
      CHECK_THROWS_AS(coopdyn::ForwardSimulator(p, zero, o), coopdyn::ModelOptionError);
    }
  }
  IntegratorOptions unknown;
  unknown.model = "Paper";  // names are exact
  CHECK_THROWS_WITH(
      coopdyn::ForwardSimulator(p, zero, unknown),
      Catch::Contains("unknown model 'Paper'") && Catch::Contains("registered: " + coopdyn::modelNameList()));
  // A q0 of the wrong size is refused, naming both sizes.
  coopdyn::ForwardSimulator sim(p, zero, IntegratorOptions{});
  CHECK_THROWS_WITH(
      sim.reset(0.0, PlantConfiguration::Zero(coopdyn::kNumCoordinates + 1), WheelVector::Zero()),
      Catch::Contains("q0") && Catch::Contains("10 coordinates") && Catch::Contains("model 9"));
}
