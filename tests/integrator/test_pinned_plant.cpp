// ForwardSimulator with the pinned beam as the plant (model "pinned"):
// the energy balance under torques and resistance, the round trip of the
// pinned model's own inverse-dynamics torques on the default (tandem) and an
// abreast task, the drift of the rolling constraints (by construction +
// Baumgarte), the refusal of infeasible initial wheel speeds and the typed
// error for a non-finite torque.
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "coopdyn/models/model_options.hpp"
#include "coopdyn/pinned.hpp"
#include "coopdyn/simulation/forward_simulation.hpp"
#include "coopdyn/task/task.hpp"
#include "support/linspace.hpp"
#include "support/random_model.hpp"

using coopdyn::Configuration;
using coopdyn::ForwardSimulator;
using coopdyn::IntegrationMethod;
using coopdyn::IntegratorError;
using coopdyn::IntegratorOptions;
using coopdyn::Parameters;
using coopdyn::SimulationSample;
using coopdyn::Task;
using coopdyn::Trajectory;
using coopdyn::WheelVector;
using coopdyn_test::linspace;

namespace {

IntegratorOptions pinnedOptions() {
  IntegratorOptions o;
  o.model = "pinned";
  return o;
}

// The pinned model's torques of the task's motion (zero internal force),
// with the integrator's resistance law.
WheelVector pinnedTorques(const Trajectory& trajectory, double t, double width) {
  const coopdyn::FormationState s = trajectory.kinematics(t);
  return coopdyn::pinned::inverseDynamics(trajectory.parameters(), s.q, s.qN_dot, s.qN_ddot,
                                          coopdyn::pinned::Allocation::zeroInternalForce(), width);
}

struct PinnedRoundTrip {
  double position = 0.0;        // max |x_M, y_M error| (m)
  double angle = 0.0;           // max |phi, beta, alpha error| (rad)
  double speed_residual = 0.0;  // max |g . nu| (m/s)
  double constraint = 0.0;      // max |J_p q_dot| (m/s, rad/s)
  double internal_force = 0.0;  // max |s| of the forward dynamics (N)
  coopdyn::IntegratorStatistics statistics;
  double seconds = 0.0;
};

PinnedRoundTrip pinnedRoundTrip(const Parameters& p, const Task& task, const IntegratorOptions& options,
                                int outputs = 2001) {
  const Trajectory trajectory(p, task, options.resistance_width);
  const double width = options.resistance_width;
  const auto torque = [&](double t, const Configuration&, const WheelVector&) {
    return pinnedTorques(trajectory, t, width);
  };
  const coopdyn::FormationState start = trajectory.kinematics(0.0);
  const coopdyn::Breakpoints& knots = trajectory.path().breakpoints();
  const std::vector<double> breakpoints(knots.t.begin(), knots.t.begin() + knots.count);
  const auto begin = std::chrono::steady_clock::now();
  const coopdyn::SimulationResult r = coopdyn::simulate(
      p, torque, 0.0, start.q, start.qN_dot, linspace(0.0, task.duration, outputs), options, breakpoints);
  PinnedRoundTrip out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  out.statistics = r.statistics;
  for (const SimulationSample& s : r.samples) {
    const Configuration q = s.q;
    const Configuration e = q - trajectory.kinematics(s.t).q;
    out.position = std::max({out.position, std::abs(e(coopdyn::kXM)), std::abs(e(coopdyn::kYM))});
    out.angle = std::max(out.angle, e.tail<7>().cwiseAbs().maxCoeff());
    REQUIRE(s.speed_residual.size() == 1);
    REQUIRE(s.internal_forces.size() == 1);
    out.speed_residual = std::max(out.speed_residual, std::abs(s.speed_residual(0)));
    CHECK(s.speed_residual(0) == coopdyn::pinned::speedResidual(p, q, s.qN_dot));
    const Configuration q_dot = coopdyn::pinned::generalizedVelocity(p, q, s.qN_dot);
    out.constraint =
        std::max(out.constraint, coopdyn::pinned::constraintResidual(p, q, q_dot).cwiseAbs().maxCoeff());
    out.internal_force = std::max(out.internal_force, std::abs(s.internal_forces(0)));
  }
  return out;
}

void report(const char* name, const PinnedRoundTrip& r) {
  std::printf(
      "[pinned round trip] %s: %.3g m, %.3g rad; max |g.nu| %.3g m/s, max |J_p q_dot| %.3g; max |s| %.3g N; "
      "%ld steps, %ld rhs, %ld error-test failures, %.3f s\n",
      name, r.position, r.angle, r.speed_residual, r.constraint, r.internal_force, r.statistics.steps,
      r.statistics.rhs_evaluations + r.statistics.rhs_evaluations_for_jacobian,
      r.statistics.error_test_failures, r.seconds);
}

}  // namespace

TEST_CASE("pinned plant: the default task's pinned torques, open loop, reproduce it to 1e-6 m and rad",
          "[integrator][pinned][round-trip]") {
  const Parameters p = Parameters::defaults();
  const Task task = Task::defaultTask();
  SECTION("Adams, default options") {
    const PinnedRoundTrip r = pinnedRoundTrip(p, task, pinnedOptions());
    report("default task, Adams, defaults", r);
    CHECK(r.position < 1e-6);
    CHECK(r.angle < 1e-6);
    // The drift of the rolling constraints: J_p q_dot is g . nu / 2 at the
    // ends by construction, and g . nu stays at the integration error.
    CHECK(r.speed_residual < 1e-9);
    CHECK(r.constraint <= 0.5 * r.speed_residual * (1 + 1e-12) + 1e-15);
  }
  SECTION("BDF (order <= 5: measured 7e-7 m, 1.1e-5 rad at the default tolerances)") {
    IntegratorOptions o = pinnedOptions();
    o.method = IntegrationMethod::kBdf;
    const PinnedRoundTrip r = pinnedRoundTrip(p, task, o);
    report("default task, BDF", r);
    CHECK(r.position < 1e-5);
    CHECK(r.angle < 1e-4);
    CHECK(r.speed_residual < 1e-9);
  }
}

TEST_CASE("pinned plant: the constraint stabilization bounds the speed residual (measured per k)",
          "[integrator][pinned][stabilization]") {
  // The measurement behind kDefaultConstraintStabilization: the round trip
  // and the residual for k = 0 .. 1000 1/s at the default and a loose tolerance.
  const Parameters p = Parameters::defaults();
  const Task task = Task::defaultTask();
  for (const double tol : {1e-12, 1e-8}) {
    for (const double k : {0.0, 1.0, 10.0, 100.0, 1000.0}) {
      IntegratorOptions o = pinnedOptions();
      o.constraint_stabilization = k;
      o.relative_tolerance = o.absolute_tolerance = tol;
      const PinnedRoundTrip r = pinnedRoundTrip(p, task, o, 401);
      char name[64];
      std::snprintf(name, sizeof name, "default task, tol %.0e, k = %g 1/s", tol, k);
      report(name, r);
      // The residual stays far below what the tolerance allows for every k;
      // the round trip error is the open loop's amplification of local
      // errors, not constraint drift.
      CHECK(r.speed_residual < 1e3 * tol);
      if (k == coopdyn::kDefaultConstraintStabilization) {
        CHECK(r.position < (tol < 1e-10 ? 1e-6 : 1e-3));
        CHECK(r.angle < (tol < 1e-10 ? 1e-6 : 1e-2));
        CHECK(r.speed_residual < 0.1 * tol);
      }
    }
  }
}

TEST_CASE("pinned plant: the abreast task round-trips while it drives straight on the perpendicular set",
          "[integrator][pinned][round-trip][abreast]") {
  // On the perpendicular set (both robots across the beam) the feasibility
  // row vanishes. While the abreast formation drives straight (to 3 s),
  // rounding keeps cos(beta_j - phi) at 6e-17, the state stays on the set and
  // the round trip holds. Once the first turn starts (3.1 s), the two robots'
  // speeds differ, an O(1e-16) error moves the state off the set, where the
  // row is back with O(eps) coefficients: the internal force jumps to
  // O(1/eps) (hundreds of N), CVODE's step collapses (t + h = t at 3.106 s)
  // and the formation leaves the perpendicular set open loop (0.06 rad at
  // 3.5 s, metres by 10 s), with Adams and BDF alike. The full run is printed.
  const Parameters p = Parameters::defaults();
  Task task = Task::defaultTask();
  task.formation = coopdyn::Formation::kAbreast;
  Task straight = task;
  straight.duration = 3.0;
  for (const IntegrationMethod method : {IntegrationMethod::kAdams, IntegrationMethod::kBdf}) {
    IntegratorOptions o = pinnedOptions();
    o.method = method;
    const char* m = method == IntegrationMethod::kAdams ? "Adams" : "BDF";
    const PinnedRoundTrip r = pinnedRoundTrip(p, straight, o, 301);
    std::printf("abreast task to 3 s, %s: ", m);
    report("", r);
    CHECK(r.position < 1e-6);
    CHECK(r.angle < 1e-6);
    CHECK(r.internal_force == 0.0);  // on the set the forward dynamics needs none
    const PinnedRoundTrip full = pinnedRoundTrip(p, task, o, 401);
    std::printf(
        "[pinned round trip] abreast task, full 20 s, %s: %.3g m, %.3g rad (off the perpendicular set)\n", m,
        full.position, full.angle);
  }
}

TEST_CASE("pinned plant: under torques and rolling resistance E(t) - E(0) = W_tau + W_res",
          "[integrator][pinned][energy]") {
  coopdyn_test::RandomModel rnd(coopdyn_test::kSeed + 40);
  for (const IntegrationMethod method : {IntegrationMethod::kAdams, IntegrationMethod::kBdf}) {
    for (int trial = 0; trial < 3; ++trial) {
      const Parameters p = rnd.parameters();
      const Configuration q0 = rnd.configuration();
      // Feasible initial speeds (at rest for the first trial: the wheels pass
      // through the regularised sign).
      const WheelVector w0 = trial == 0 ? WheelVector::Zero().eval()
                                        : coopdyn::pinned::feasibleWheelSpeeds(p, q0, rnd.vector4(-3.0, 3.0));
      const WheelVector amplitude = rnd.vector4(-2.0, 2.0), frequency = rnd.vector4(0.5, 3.0),
                        phase = rnd.vector4(0.0, 2.0 * M_PI);
      const auto torque = [&](double t, const Configuration&, const WheelVector& w) {
        WheelVector tau;
        for (int i = 0; i < 4; ++i) tau(i) = amplitude(i) * std::sin(frequency(i) * t + phase(i));
        return (tau - 0.05 * w).eval();
      };
      IntegratorOptions o = pinnedOptions();
      o.method = method;
      o.relative_tolerance = method == IntegrationMethod::kAdams ? 1e-11 : 1e-12;
      o.absolute_tolerance = o.relative_tolerance;
      const coopdyn::SimulationResult r =
          coopdyn::simulate(p, torque, 0.0, q0, w0, linspace(0.0, 10.0, 2001), o);
      double scale = 0.0, balance = 0.0, resistance = 0.0, residual = 0.0;
      for (const SimulationSample& s : r.samples) {
        scale = std::max({scale, s.energy, std::abs(s.torque_work)});
        balance = std::max(balance,
                           std::abs(s.energy - r.samples.front().energy - s.torque_work - s.resistance_work));
        resistance = std::min(resistance, s.resistance_work);
        residual = std::max(residual, std::abs(s.speed_residual(0)));
        CHECK(s.energy == coopdyn::pinned::kineticEnergy(p, Configuration(s.q), s.qN_dot));
      }
      std::printf(
          "[pinned balance] %s trial %d: energy scale %.4g J, resistance work %.4g J, max |dE - W| %.3g J, "
          "max |g.nu| %.3g m/s\n",
          method == IntegrationMethod::kAdams ? "Adams" : "BDF", trial, scale, resistance, balance, residual);
      CHECK(resistance < 0.0);
      CHECK(balance < 1e-9 * scale);
      CHECK(residual < 1e-9);
    }
  }
}

TEST_CASE("pinned plant: reset() refuses infeasible initial wheel speeds, naming the residual",
          "[integrator][pinned][errors]") {
  const Parameters p = Parameters::defaults();
  const auto zero = [](double, const Configuration&, const WheelVector&) {
    return WheelVector::Zero().eval();
  };
  ForwardSimulator sim(p, zero, pinnedOptions());
  Configuration q0 = Configuration::Zero();  // tandem at rest: both robots along the beam
  WheelVector w0;
  w0 << 2.0, 2.0, 1.0, 1.0;  // robot 1 faster than robot 2 along the beam: stretches it
  const double residual = coopdyn::pinned::speedResidual(p, q0, w0);
  REQUIRE(std::abs(residual) > 1e-3);
  try {
    sim.reset(0.0, q0, w0);
    FAIL("no InfeasibleStateError");
  } catch (const coopdyn::InfeasibleStateError& e) {
    CHECK(e.residual() == residual);
    CHECK(e.field() == "qN_dot0");
    CHECK(std::string(e.what()).find("speed residual") != std::string::npos);
  }
  // The nearest feasible speeds are accepted, and the paper's plant takes any.
  CHECK_NOTHROW(sim.reset(0.0, q0, coopdyn::pinned::feasibleWheelSpeeds(p, q0, w0)));
  ForwardSimulator paper(p, zero, IntegratorOptions{});
  CHECK_NOTHROW(paper.reset(0.0, q0, w0));
  // The paper's model has neither internal forces nor speed residuals.
  CHECK(paper.advance(0.1).speed_residual.size() == 0);
  CHECK(paper.current().internal_forces.size() == 0);
}

TEST_CASE("pinned plant: a NaN torque raises IntegratorError with the flag and the time",
          "[integrator][pinned][errors]") {
  const Parameters p = Parameters::defaults();
  const auto torque = [](double t, const Configuration&, const WheelVector&) {
    WheelVector tau = WheelVector::Constant(0.1);
    if (t > 0.5) tau(2) = std::numeric_limits<double>::quiet_NaN();
    return tau;
  };
  for (const IntegrationMethod method : {IntegrationMethod::kAdams, IntegrationMethod::kBdf}) {
    IntegratorOptions o = pinnedOptions();
    o.method = method;
    ForwardSimulator sim(p, torque, o);
    sim.reset(0.0, Configuration::Zero(), WheelVector::Zero());
    try {
      sim.advance(1.0);
      FAIL("no IntegratorError");
    } catch (const IntegratorError& e) {
      INFO(e.what());
      CHECK(e.function() == "CVode");
      CHECK((e.flagName() == "CV_RHSFUNC_FAIL" || e.flagName() == "CV_CONV_FAILURE"));
      CHECK(e.time() > 0.0);
      CHECK(e.time() <= 0.5);  // the last successful step, before the first NaN
      CHECK(std::string(e.what()).find("nan") != std::string::npos);
    }
  }
}

TEST_CASE("pinned plant: options out of range raise IntegratorOptionError", "[integrator][pinned][errors]") {
  const Parameters p = Parameters::defaults();
  const auto zero = [](double, const Configuration&, const WheelVector&) {
    return WheelVector::Zero().eval();
  };
  for (const double k :
       {-1.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    IntegratorOptions o = pinnedOptions();
    o.constraint_stabilization = k;
    CHECK_THROWS_AS(ForwardSimulator(p, zero, o), coopdyn::IntegratorOptionError);
  }
  // The model is chosen by its registry name; another name lists the registered ones.
  IntegratorOptions rigid;
  rigid.model = "rigid";
  try {
    ForwardSimulator(p, zero, rigid);
    FAIL("no UnknownModelError");
  } catch (const coopdyn::UnknownModelError& e) {
    CHECK_THAT(e.what(), Catch::Contains("'rigid'") && Catch::Contains("registered: paper, pinned"));
  }
  // The pinned beam's own option is refused by a model without it, not ignored.
  IntegratorOptions paper;
  paper.constraint_stabilization = 1.0;
  try {
    ForwardSimulator(p, zero, paper);
    FAIL("no ModelOptionError");
  } catch (const coopdyn::ModelOptionError& e) {
    CHECK(e.option() == "constraint_stabilization");
    CHECK_THAT(e.what(), Catch::Contains("paper model") && Catch::Contains("models with it: pinned"));
  }
}

TEST_CASE("pinned plant: torques that spin the abreast formation off its perpendicular set fail typed",
          "[integrator][pinned][errors]") {
  // Opposite torques on each robot's wheels turn both robots off the
  // perpendicular set, where the feasibility row returns with vanishing
  // coefficients: the internal force grows without bound, the step collapses
  // and CVODE gives up after max_steps (the CLI's integrator-failure case).
  const Parameters p = Parameters::defaults();
  Task task = Task::defaultTask();
  task.formation = coopdyn::Formation::kAbreast;
  const Trajectory trajectory(p, task);
  const coopdyn::FormationState start = trajectory.kinematics(0.0);
  const auto spin = [](double t, const Configuration&, const WheelVector&) {
    const double a = 50.0 * std::max(0.0, 1.0 - std::abs(t - 1.0));  // the hat 0 -> 50 -> 0 N m over [0, 2] s
    WheelVector tau;
    tau << a, -a, -a, a;
    return tau;
  };
  IntegratorOptions o = pinnedOptions();
  o.max_steps = 20000;
  ForwardSimulator sim(p, spin, o);
  sim.reset(0.0, start.q, start.qN_dot);
  try {
    for (int k = 1; k <= 200; ++k) sim.advance(0.01 * k);
    FAIL("no IntegratorError");
  } catch (const IntegratorError& e) {
    INFO(e.what());
    CHECK(e.function() == "CVode");
    CHECK(e.flagName() == "CV_TOO_MUCH_WORK");
    CHECK(e.time() > 0.0);
    CHECK(e.time() < 1.0);
  }
}

TEST_CASE("pinned plant: with stabilization k a speed residual decays as exp(-k t); without it, it stays",
          "[integrator][pinned][stabilization]") {
  const Parameters p = Parameters::defaults();
  const auto coast = [](double, const Configuration&, const WheelVector& w) { return (0.05 * w).eval(); };
  const Configuration q0 = Configuration::Zero();  // tandem: both robots along the beam
  WheelVector w0 = WheelVector::Constant(2.0);
  const WheelVector nu = coopdyn::robotVelocities(p, w0);
  // Robot 1's wheels a little faster: a residual just inside reset()'s tolerance.
  const double residual0 = 0.9 * coopdyn::kFeasibilityTolerance * (1.0 + std::abs(nu(0)) + std::abs(nu(2)));
  w0(coopdyn::kWheel11) += residual0 / p.r;
  w0(coopdyn::kWheel21) += residual0 / p.r;
  REQUIRE(coopdyn::pinned::speedResidual(p, q0, w0) == Approx(residual0).epsilon(1e-6));
  for (const double k : {0.0, 1.0, 5.0}) {
    IntegratorOptions o = pinnedOptions();
    o.constraint_stabilization = k;
    ForwardSimulator sim(p, coast, o);
    sim.reset(0.0, q0, w0);
    const double residual = sim.advance(3.0).speed_residual(0);
    std::printf("[pinned stabilization] k = %g 1/s: g.nu %.3g m/s at 0 s, %.3g m/s at 3 s (exp(-3k) %.3g)\n",
                k, residual0, residual, std::exp(-3.0 * k));
    if (k == 0.0) {
      CHECK(residual == Approx(residual0).epsilon(1e-3));
    } else {
      CHECK(residual == Approx(residual0 * std::exp(-3.0 * k)).epsilon(1e-2).margin(1e-15));
    }
  }
}
