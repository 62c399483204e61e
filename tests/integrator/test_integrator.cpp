// ForwardSimulator (CVODE): energy conservation and the model's invariants,
// the energy balance under torques and resistance, agreement with an
// independent fixed-step RK4 written here, convergence with the tolerances,
// and clean typed errors (NaN torque, throwing torque, too few steps).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "coopdyn/paper/energy.hpp"
#include "coopdyn/paper/forward_dynamics.hpp"
#include "coopdyn/simulation/forward_simulation.hpp"
#include "coopdyn/paper/kinematics.hpp"
#include "support/linspace.hpp"
#include "support/random_model.hpp"

using coopdyn_test::linspace;
using coopdyn::Configuration;
using coopdyn::ForwardSimulator;
using coopdyn::IntegrationMethod;
using coopdyn::IntegratorError;
using coopdyn::IntegratorOptionError;
using coopdyn::IntegratorOptions;
using coopdyn::Parameters;
using coopdyn::SimulationSample;
using coopdyn::WheelVector;

namespace {

using State = Eigen::Matrix<double, 13, 1>;

// The invariants of docs/model.md: phi - (beta_1 + beta_2)/2 and
// beta_j - r (alpha_1j - alpha_2j) / (2 l1).
Eigen::Vector3d invariants(const Parameters& p, const Configuration& q) {
  using namespace coopdyn;
  return Eigen::Vector3d(q(kPhi) - (q(kBeta1) + q(kBeta2)) / 2.0,
                         q(kBeta1) - p.r * (q(kAlpha11) - q(kAlpha21)) / (2.0 * p.l1),
                         q(kBeta2) - p.r * (q(kAlpha12) - q(kAlpha22)) / (2.0 * p.l1));
}

State stateOf(const SimulationSample& s) {
  State x;
  x << s.q, s.qN_dot;
  return x;
}

// A smooth open-loop schedule plus a smooth feedback part: both fit the callable.
struct SmoothTorque {
  WheelVector amplitude, frequency, phase;
  double damping;
  WheelVector operator()(double t, const Configuration&, const WheelVector& w) const {
    WheelVector tau;
    for (int i = 0; i < 4; ++i) tau(i) = amplitude(i) * std::sin(frequency(i) * t + phase(i));
    return tau - damping * w;
  }
};

SmoothTorque randomTorque(coopdyn_test::RandomModel& rnd, double amplitude, double damping) {
  SmoothTorque f;
  f.amplitude = rnd.vector4(-amplitude, amplitude);
  f.frequency = rnd.vector4(0.5, 3.0);
  f.phase = rnd.vector4(0.0, 2.0 * M_PI);
  f.damping = damping;
  return f;
}

// The independent reference: classical fixed-step RK4 on the same model
// functions (D q_N_dot and eq. 4.4), written here, not taken from the
// integrator under test.
template <typename Torque>
State rk4Derivative(const Parameters& p, const Torque& torque, double width, double t, const State& x) {
  const Configuration q = x.head<9>();
  const WheelVector w = x.tail<4>();
  const WheelVector tau = torque(t, q, w);
  State dx;
  dx << coopdyn::generalizedVelocity(p, q, w), coopdyn::forwardDynamics(p, q, w, tau, width);
  return dx;
}

template <typename Torque>
std::vector<State> rk4(const Parameters& p, const Torque& torque, double width, const State& x0, double t_end,
                       int steps, int outputs) {
  const double h = t_end / steps;
  std::vector<State> out{x0};
  State x = x0;
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    const State k1 = rk4Derivative(p, torque, width, t, x);
    const State k2 = rk4Derivative(p, torque, width, t + h / 2, x + h / 2 * k1);
    const State k3 = rk4Derivative(p, torque, width, t + h / 2, x + h / 2 * k2);
    const State k4 = rk4Derivative(p, torque, width, t + h, x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    if ((k + 1) % (steps / (outputs - 1)) == 0) out.push_back(x);
  }
  return out;
}

double maxError(const std::vector<SimulationSample>& a, const std::vector<State>& b) {
  REQUIRE(a.size() == b.size());
  double e = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, (stateOf(a[i]) - b[i]).cwiseAbs().maxCoeff());
  return e;
}

}  // namespace

TEST_CASE("without torque and resistance the kinetic energy and the invariants stay constant over 100 s",
          "[integrator][energy]") {
  coopdyn_test::RandomModel rnd(coopdyn_test::kSeed + 4);
  IntegratorOptions options;
  options.relative_tolerance = 1e-12;
  options.absolute_tolerance = 1e-12;
  options.resistance_width = 0.0;  // irrelevant with f = 0: the RHS is smooth
  const auto zero = [](double, const Configuration&, const WheelVector&) {
    return WheelVector::Zero().eval();
  };
  for (int trial = 0; trial < 3; ++trial) {
    Parameters p = rnd.parameters();
    p.f.setZero();
    const Configuration q0 = rnd.configuration();
    const WheelVector w0 = rnd.vector4(-5.0, 5.0);
    const coopdyn::SimulationResult r =
        coopdyn::simulate(p, zero, 0.0, q0, w0, linspace(0.0, 100.0, 201), options);
    const double E0 = r.samples.front().energy;
    const Eigen::Vector3d I0 = invariants(p, q0);
    double drift = 0.0, invariant_error = 0.0;
    for (const SimulationSample& s : r.samples) {
      drift = std::max(drift, std::abs(s.energy - E0) / E0);
      invariant_error = std::max(invariant_error, (invariants(p, s.q) - I0).cwiseAbs().maxCoeff());
      CHECK(s.torque_work == 0.0);
      CHECK(s.resistance_work == 0.0);
    }
    INFO("trial " << trial << ": E0 = " << E0 << " J, relative drift " << drift << ", invariants "
                  << invariant_error << " rad, " << r.statistics.steps << " steps");
    std::printf("[energy] trial %d: E0 %.4g J, max |E-E0|/E0 %.3g, invariants %.3g rad, %ld steps, %ld rhs\n",
                trial, E0, drift, invariant_error, r.statistics.steps, r.statistics.rhs_evaluations);
    CHECK(drift < 1e-9);
    CHECK(invariant_error < 1e-9);
  }
}

TEST_CASE("under torques and rolling resistance E(t) - E(0) equals the integrated power",
          "[integrator][energy]") {
  coopdyn_test::RandomModel rnd(coopdyn_test::kSeed + 5);
  for (const IntegrationMethod method : {IntegrationMethod::kAdams, IntegrationMethod::kBdf}) {
    for (int trial = 0; trial < 3; ++trial) {
      const Parameters p = rnd.parameters();
      const Configuration q0 = rnd.configuration();
      // Starts at rest, so the wheels pass through the regularised sign.
      const WheelVector w0 = trial == 0 ? WheelVector::Zero().eval() : rnd.vector4(-3.0, 3.0);
      const SmoothTorque torque = randomTorque(rnd, 2.0, 0.05);
      IntegratorOptions options;
      options.method = method;
      // BDF (order <= 5) needs a tighter tolerance for the same accuracy.
      options.relative_tolerance = method == IntegrationMethod::kAdams ? 1e-11 : 1e-12;
      options.absolute_tolerance = options.relative_tolerance;
      const coopdyn::SimulationResult r =
          coopdyn::simulate(p, torque, 0.0, q0, w0, linspace(0.0, 10.0, 2001), options);
      double scale = 0.0, balance = 0.0, resistance = 0.0;
      for (const SimulationSample& s : r.samples) {
        scale = std::max({scale, s.energy, std::abs(s.torque_work)});
        balance = std::max(balance,
                           std::abs(s.energy - r.samples.front().energy - s.torque_work - s.resistance_work));
        resistance = std::min(resistance, s.resistance_work);
      }
      std::printf("[balance] %s trial %d: energy scale %.4g J, resistance work %.4g J, max |dE - W| %.3g J\n",
                  method == IntegrationMethod::kAdams ? "Adams" : "BDF", trial, scale, resistance, balance);
      CHECK(resistance < 0.0);  // the resistance really acted
      CHECK(balance < 1e-9 * scale);
      // W_tau and W_res are the powers integrated: Simpson's rule over the
      // samples' tau . w and resistance power, computed here, agrees.
      double simpson_tau = 0.0, simpson_res = 0.0;
      for (std::size_t i = 0; i + 2 < r.samples.size(); i += 2) {
        const double h = r.samples[i + 1].t - r.samples[i].t;
        const auto pt = [&](std::size_t k) {
          return coopdyn::torquePower(r.samples[k].qN_dot, r.samples[k].tau);
        };
        const auto pr = [&](std::size_t k) {
          return coopdyn::resistancePower(p, r.samples[k].qN_dot, options.resistance_width);
        };
        simpson_tau += h / 3 * (pt(i) + 4 * pt(i + 1) + pt(i + 2));
        simpson_res += h / 3 * (pr(i) + 4 * pr(i + 1) + pr(i + 2));
      }
      CHECK(std::abs(simpson_tau - r.samples.back().torque_work) < 1e-5 * scale);
      CHECK(std::abs(simpson_res - r.samples.back().resistance_work) < 1e-5 * scale);
    }
  }
}

TEST_CASE("a smooth case agrees with an independent fixed-step RK4", "[integrator][reference]") {
  coopdyn_test::RandomModel rnd(coopdyn_test::kSeed + 6);
  for (int trial = 0; trial < 2; ++trial) {
    const Parameters p = rnd.parameters();
    const Configuration q0 = rnd.configuration();
    const WheelVector w0 = rnd.vector4(-5.0, 5.0);
    const SmoothTorque torque = randomTorque(rnd, 1.0, 0.0);
    State x0;
    x0 << q0, w0;
    const double width = 0.5;  // the resistance is smooth on the RK4 step scale
    const std::vector<State> coarse = rk4(p, torque, width, x0, 2.0, 4000, 21);
    const std::vector<State> fine = rk4(p, torque, width, x0, 2.0, 8000, 21);
    double rk4_error = 0.0;
    for (std::size_t i = 0; i < fine.size(); ++i) {
      rk4_error = std::max(rk4_error, (coarse[i] - fine[i]).cwiseAbs().maxCoeff());
    }
    REQUIRE(rk4_error < 1e-9);  // the reference is converged (RK4 error falls 16x per halving)
    for (const IntegrationMethod method : {IntegrationMethod::kAdams, IntegrationMethod::kBdf}) {
      IntegratorOptions options;
      options.method = method;
      options.relative_tolerance = 1e-12;
      options.absolute_tolerance = 1e-12;
      options.resistance_width = width;
      const auto r = coopdyn::simulate(p, torque, 0.0, q0, w0, linspace(0.0, 2.0, 21), options);
      const double e = maxError(r.samples, fine);
      std::printf("[rk4] trial %d %s: max |x - x_rk4| %.3g (RK4 self-error %.3g)\n", trial,
                  method == IntegrationMethod::kAdams ? "Adams" : "BDF", e, rk4_error);
      CHECK(e < 1e-8);
    }
  }
}

TEST_CASE("the error falls as the tolerances tighten", "[integrator][reference]") {
  coopdyn_test::RandomModel rnd(coopdyn_test::kSeed + 7);
  const Parameters p = rnd.parameters();
  const Configuration q0 = rnd.configuration();
  const WheelVector w0 = rnd.vector4(-5.0, 5.0);
  const SmoothTorque torque = randomTorque(rnd, 1.0, 0.0);
  const double width = 0.5;
  State x0;
  x0 << q0, w0;
  const std::vector<State> reference = rk4(p, torque, width, x0, 2.0, 8000, 21);
  for (const IntegrationMethod method : {IntegrationMethod::kAdams, IntegrationMethod::kBdf}) {
    double previous = std::numeric_limits<double>::infinity();
    for (const double tol : {1e-4, 1e-6, 1e-8, 1e-10}) {
      IntegratorOptions options;
      options.method = method;
      options.relative_tolerance = tol;
      options.absolute_tolerance = tol;
      options.resistance_width = width;
      const auto r = coopdyn::simulate(p, torque, 0.0, q0, w0, linspace(0.0, 2.0, 21), options);
      const double e = maxError(r.samples, reference);
      std::printf("[convergence] %s tol %.0e: max error %.3g, %ld steps, %ld rhs\n",
                  method == IntegrationMethod::kAdams ? "Adams" : "BDF", tol, e, r.statistics.steps,
                  r.statistics.rhs_evaluations);
      CHECK(e < previous / 10.0);  // two decades tighter: at least one decade better
      CHECK(e < 1e3 * tol);        // and within a modest factor of the tolerance
      previous = e;
    }
  }
}

TEST_CASE("a torque callable returning NaN raises IntegratorError with the flag and the time reached",
          "[integrator][errors]") {
  const Parameters p = Parameters::defaults();
  const auto nan_after = [](double t, const Configuration&, const WheelVector&) {
    WheelVector tau = WheelVector::Constant(0.5);
    if (t > 0.5) tau(2) = std::numeric_limits<double>::quiet_NaN();
    return tau;
  };
  for (const IntegrationMethod method : {IntegrationMethod::kAdams, IntegrationMethod::kBdf}) {
    IntegratorOptions options;
    options.method = method;
    ForwardSimulator sim(p, nan_after, options);
    sim.reset(0.0, Configuration::Zero(), WheelVector::Zero());
    try {
      sim.advance(2.0);
      FAIL("no error raised");
    } catch (const IntegratorError& e) {
      // SUNDIALS 6's fixed-point iteration (Adams) reports the RHS failure
      // as non-convergence; Newton (BDF) passes it on.
      const std::string expected =
          method == IntegrationMethod::kAdams ? "CV_CONV_FAILURE" : "CV_RHSFUNC_FAIL";
      CHECK(e.function() == "CVode");
      CHECK(e.flagName() == expected);
      CHECK(e.flag() < 0);
      CHECK(e.time() > 0.0);
      CHECK(e.time() <= 0.5);  // the last successful step, before the first NaN
      CHECK_THAT(e.what(),
                 Catch::Contains(expected) && Catch::Contains("torque callable returned [0.5 0.5 nan 0.5]"));
      // CVODE stopped promptly instead of creeping up to t = 0.5.
      CHECK(sim.statistics().steps < 1000);
    }
    // The simulator stays usable after a reset.
    CHECK_THROWS_AS(sim.advance(3.0), IntegratorError);
    sim.reset(0.0, Configuration::Zero(), WheelVector::Zero());
    sim.setStopTime(0.4);  // CVODE would otherwise step past 0.4 into the NaNs
    CHECK(sim.advance(0.4).t == 0.4);
    CHECK_THROWS_AS(sim.advance(0.45), IntegratorOptionError);  // past the stop time
  }
  // NaN from the very first evaluation.
  const auto always_nan = [](double, const Configuration&, const WheelVector&) {
    return WheelVector::Constant(std::numeric_limits<double>::quiet_NaN()).eval();
  };
  ForwardSimulator sim(p, always_nan);
  sim.reset(0.0, Configuration::Zero(), WheelVector::Zero());
  CHECK_THROWS_AS(sim.advance(1.0), IntegratorError);
  CHECK_THROWS_AS(
      coopdyn::simulate(p, always_nan, 0.0, Configuration::Zero(), WheelVector::Zero(), {0.0, 1.0}),
      IntegratorError);
}

TEST_CASE("an exception thrown by the torque callable reaches the caller unchanged", "[integrator][errors]") {
  const Parameters p = Parameters::defaults();
  const auto throwing = [](double t, const Configuration&, const WheelVector&) {
    if (t > 0.3) throw std::domain_error("controller saturated");
    return WheelVector::Constant(0.2).eval();
  };
  ForwardSimulator sim(p, throwing);
  sim.reset(0.0, Configuration::Zero(), WheelVector::Zero());
  CHECK_THROWS_WITH(sim.advance(1.0), "controller saturated");
  sim.reset(0.0, Configuration::Zero(), WheelVector::Zero());
  CHECK_THROWS_AS(sim.advance(1.0), std::domain_error);
}

TEST_CASE("a step limit too small to finish raises IntegratorError CV_TOO_MUCH_WORK",
          "[integrator][errors]") {
  const Parameters p = Parameters::defaults();
  const SmoothTorque torque{WheelVector::Constant(0.5), WheelVector::Constant(1.0), WheelVector::Zero(), 0.0};
  IntegratorOptions options;
  options.max_steps = 20;
  try {
    coopdyn::simulate(p, torque, 0.0, Configuration::Zero(), WheelVector::Zero(), {0.0, 20.0}, options);
    FAIL("no error raised");
  } catch (const IntegratorError& e) {
    CHECK(e.flagName() == "CV_TOO_MUCH_WORK");
    CHECK(e.flag() == -1);
    CHECK(e.time() > 0.0);
    CHECK(e.time() < 20.0);
    CHECK_THAT(e.what(), Catch::Contains("max_steps = 20"));
  }
  // The same run with the default limit finishes.
  CHECK_NOTHROW(coopdyn::simulate(p, torque, 0.0, Configuration::Zero(), WheelVector::Zero(), {0.0, 20.0}));
}

TEST_CASE("options out of range raise IntegratorOptionError naming the option", "[integrator][errors]") {
  const Parameters p = Parameters::defaults();
  const auto zero = [](double, const Configuration&, const WheelVector&) {
    return WheelVector::Zero().eval();
  };
  const auto rejected = [&](IntegratorOptions o) -> std::string {
    try {
      ForwardSimulator sim(p, zero, o);
    } catch (const IntegratorOptionError& e) {
      return e.field();
    }
    return "";
  };
  IntegratorOptions o;
  CHECK(rejected(o).empty());
  o = {};
  o.relative_tolerance = 0.0;
  CHECK(rejected(o) == "relative_tolerance");
  o = {};
  o.absolute_tolerance = std::numeric_limits<double>::quiet_NaN();
  CHECK(rejected(o) == "absolute_tolerance");
  o = {};
  o.max_steps = 0;
  CHECK(rejected(o) == "max_steps");
  o = {};
  o.max_step = -1.0;
  CHECK(rejected(o) == "max_step");
  o = {};
  o.initial_step = -1.0;
  CHECK(rejected(o) == "initial_step");
  o = {};
  o.method = IntegrationMethod::kBdf;
  o.max_order = 6;
  CHECK(rejected(o) == "max_order");
  o = {};
  o.resistance_width = -1e-3;
  CHECK(rejected(o) == "resistance_width");
  CHECK_THROWS_AS(ForwardSimulator(p, coopdyn::TorqueFunction{}), IntegratorOptionError);
  Parameters bad = p;
  bad.r = -1.0;
  CHECK_THROWS_AS(ForwardSimulator(bad, zero), coopdyn::ParameterError);
  ForwardSimulator sim(p, zero);
  CHECK_THROWS_AS(sim.advance(1.0), IntegratorError);  // before reset()
  sim.reset(0.0, Configuration::Zero(), WheelVector::Zero());
  sim.advance(1.0);
  CHECK_THROWS_AS(sim.advance(0.5), IntegratorOptionError);  // backwards
  CHECK_THROWS_AS(sim.run(0.0, Configuration::Zero(), WheelVector::Zero(), {0.0, 2.0, 1.0}),
                  IntegratorOptionError);
}

TEST_CASE("run() never evaluates the torques outside [t0, t_end] and reports statistics", "[integrator]") {
  const Parameters p = Parameters::defaults();
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
  long calls = 0;
  const auto torque = [&](double t, const Configuration&, const WheelVector& w) {
    t_min = std::min(t_min, t);
    t_max = std::max(t_max, t);
    ++calls;
    return (WheelVector::Constant(0.3 * std::sin(t)) - 0.01 * w).eval();
  };
  for (const IntegrationMethod method : {IntegrationMethod::kAdams, IntegrationMethod::kBdf}) {
    t_min = std::numeric_limits<double>::infinity();
    t_max = -t_min;
    calls = 0;
    IntegratorOptions options;
    options.method = method;
    options.max_step = 0.05;
    ForwardSimulator sim(p, torque, options);
    const std::vector<double> times = linspace(1.0, 4.0, 7);
    const auto samples = sim.run(1.0, Configuration::Zero(), WheelVector::Zero(), times);
    REQUIRE(samples.size() == times.size());
    for (std::size_t i = 0; i < times.size(); ++i) CHECK(samples[i].t == times[i]);
    CHECK(t_min >= 1.0);
    CHECK(t_max <= 4.0);
    const coopdyn::IntegratorStatistics st = sim.statistics();
    CHECK(st.steps >= 60);  // max_step 0.05 s over 3 s
    CHECK(st.rhs_evaluations + st.rhs_evaluations_for_jacobian + static_cast<long>(times.size()) == calls);
    CHECK(st.current_time == Approx(4.0));
    CHECK(st.last_order >= 1);
    if (method == IntegrationMethod::kBdf) {
      CHECK(st.jacobian_evaluations > 0);
      CHECK(st.linear_solver_setups > 0);
    } else {
      CHECK(st.jacobian_evaluations == 0);
    }
    // Moving the simulator keeps its state.
    ForwardSimulator moved = std::move(sim);
    CHECK(moved.time() == 4.0);
    CHECK(moved.current().q == samples.back().q);
  }
}

TEST_CASE("a breakpoint within roundoff of the start or of another is no restart", "[integrator][breakpoints]") {
  // (t_stop - t) h underflows for a gap of 1e-300 s: a stop time there would
  // be CV_ILL_INPUT at once. The run must go through and agree with one
  // without those breakpoints.
  const Parameters p = Parameters::defaults();
  const auto torque = [](double t, const Configuration&, const WheelVector&) {
    return WheelVector(0.3 * std::cos(t), 0.2, -0.1, 0.25 * std::sin(t));
  };
  ForwardSimulator sim(p, torque);
  sim.setBreakpoints({1e-300, 1.0, 1.0 + 1e-300, 1.0 + 1e-15});
  const auto close = sim.run(0.0, Configuration::Zero(), WheelVector::Zero(), linspace(0.0, 2.0, 5));
  sim.setBreakpoints({1.0});
  const auto apart = sim.run(0.0, Configuration::Zero(), WheelVector::Zero(), linspace(0.0, 2.0, 5));
  REQUIRE(close.size() == apart.size());
  CHECK((stateOf(close.back()) - stateOf(apart.back())).cwiseAbs().maxCoeff() < 1e-9);
  // Control: the torques moved the formation.
  CHECK(apart.back().qN_dot.cwiseAbs().maxCoeff() > 0.1);
}

TEST_CASE("with breakpoints CVODE stops at each one and never steps across it", "[integrator][breakpoints]") {
  Parameters p = Parameters::defaults();
  p.f.setZero();  // only the torque's jumps are non-smooth
  // A torque that jumps at t = 0.7 and t = 1.9: without breakpoints CVODE
  // tries steps across each jump, fails them and retries before it.
  std::vector<double> calls;
  const auto torque = [&](double t, const Configuration&, const WheelVector&) {
    calls.push_back(t);
    const double level = t < 0.7 ? 0.4 : (t < 1.9 ? -0.2 : 0.1);
    return WheelVector(level, 0.9 * level, 1.1 * level, level);
  };
  const auto crossings = [&](const std::vector<double>& breaks) {
    // Evaluations before a breakpoint that follow one after it.
    int back = 0;
    for (const double b : breaks) {
      bool passed = false;
      for (const double t : calls) {
        if (t > b) passed = true;
        if (passed && t < b) ++back;
      }
    }
    return back;
  };
  const std::vector<double> breaks{1.9, 0.7, 0.7};  // unsorted, duplicated: both fine
  ForwardSimulator sim(p, torque);
  sim.setBreakpoints(breaks);
  const auto with = sim.run(0.0, Configuration::Zero(), WheelVector::Zero(), linspace(0.0, 3.0, 31));
  const coopdyn::IntegratorStatistics st_with = sim.statistics();
  CHECK(crossings({0.7, 1.9}) == 0);
  calls.clear();
  sim.setBreakpoints({});
  const auto without = sim.run(0.0, Configuration::Zero(), WheelVector::Zero(), linspace(0.0, 3.0, 31));
  const coopdyn::IntegratorStatistics st_without = sim.statistics();
  CHECK(crossings({0.7, 1.9}) > 0);
  std::printf("[breakpoints] with: %ld steps, %ld rhs, %ld error-test failures; without: %ld, %ld, %ld\n",
              st_with.steps, st_with.rhs_evaluations, st_with.error_test_failures, st_without.steps,
              st_without.rhs_evaluations, st_without.error_test_failures);
  // Statistics add up over the restarts: each segment's own steps count.
  CHECK(st_with.steps > 0);
  CHECK(st_with.rhs_evaluations > st_with.steps);
  // Both runs meet the tolerance, so they agree.
  REQUIRE(with.size() == without.size());
  for (std::size_t i = 0; i < with.size(); ++i) {
    CHECK((stateOf(with[i]) - stateOf(without[i])).cwiseAbs().maxCoeff() < 1e-7);
  }
  CHECK_THROWS_AS(sim.setBreakpoints({std::numeric_limits<double>::quiet_NaN()}), IntegratorOptionError);
}
