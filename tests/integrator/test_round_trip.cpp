// Round trip: the default task's analytic inverse-dynamics torques (eq. 4.4),
// applied open loop from the task's initial state, reproduce the task's
// trajectory (independent reference: the analytic inverse kinematics).
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "coopdyn/simulation/forward_simulation.hpp"
#include "coopdyn/task/task.hpp"

using coopdyn::Configuration;
using coopdyn::IntegrationMethod;
using coopdyn::IntegratorOptions;
using coopdyn::Parameters;
using coopdyn::Task;
using coopdyn::Trajectory;
using coopdyn::WheelVector;

namespace {

struct RoundTrip {
  double position = 0.0;  // max |x_M, y_M error| (m)
  double angle = 0.0;     // max |phi, beta, alpha error| (rad)
  double speed = 0.0;     // max |wheel speed error| (rad/s)
  double energy = 0.0;    // max |E - E_task| (J)
  coopdyn::IntegratorStatistics statistics;
  double seconds = 0.0;
};

RoundTrip roundTrip(const Parameters& p, const Task& task, const IntegratorOptions& options) {
  const Trajectory trajectory(p, task, options.resistance_width);
  const auto torque = [&](double t, const Configuration&, const WheelVector&) {
    return trajectory.torques(t);
  };
  const coopdyn::FormationState start = trajectory.kinematics(0.0);
  std::vector<double> times;
  for (int k = 0; k <= 400; ++k) times.push_back(task.duration * k / 400.0);
  const auto begin = std::chrono::steady_clock::now();
  // The profiles' knots, where the jerk and so the torques' slope jump.
  const coopdyn::Breakpoints& knots = trajectory.path().breakpoints();
  const std::vector<double> breakpoints(knots.t.begin(), knots.t.begin() + knots.count);
  const coopdyn::SimulationResult r =
      coopdyn::simulate(p, torque, 0.0, start.q, start.qN_dot, times, options, breakpoints);
  RoundTrip out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  out.statistics = r.statistics;
  for (const coopdyn::SimulationSample& s : r.samples) {
    const coopdyn::TrajectoryPoint ref = trajectory.evaluate(s.t);
    const Configuration e = s.q - ref.state.q;
    out.position = std::max({out.position, std::abs(e(coopdyn::kXM)), std::abs(e(coopdyn::kYM))});
    out.angle = std::max(out.angle, e.tail<7>().cwiseAbs().maxCoeff());
    out.speed = std::max(out.speed, (s.qN_dot - ref.state.qN_dot).cwiseAbs().maxCoeff());
    out.energy = std::max(out.energy, std::abs(s.energy - ref.energy));
  }
  return out;
}

void report(const char* name, const RoundTrip& r) {
  std::printf(
      "[round trip] %s: %.3g m, %.3g rad, %.3g rad/s, %.3g J; %ld steps, %ld rhs, %ld error-test "
      "failures, %.3f s\n",
      name, r.position, r.angle, r.speed, r.energy, r.statistics.steps, r.statistics.rhs_evaluations,
      r.statistics.error_test_failures, r.seconds);
}

}  // namespace

TEST_CASE(
    "the default task's inverse-dynamics torques, open loop, reproduce its trajectory to 1e-6 m and rad",
    "[integrator][round-trip]") {
  const Parameters p = Parameters::defaults();
  const Task task = Task::defaultTask();
  SECTION("Adams, default options (regularised resistance, width 1e-2 rad/s)") {
    const RoundTrip r = roundTrip(p, task, IntegratorOptions{});
    report("Adams, defaults", r);
    CHECK(r.position < 1e-6);
    CHECK(r.angle < 1e-6);
    CHECK(r.speed < 1e-6);
  }
  SECTION("BDF") {
    IntegratorOptions options;
    options.method = IntegrationMethod::kBdf;
    const RoundTrip r = roundTrip(p, task, options);
    report("BDF", r);
    CHECK(r.position < 1e-6);
    CHECK(r.angle < 1e-6);
    CHECK(r.speed < 1e-6);
  }
  SECTION("the exact sign (width 0): the task's wheels never reverse, so it round-trips too") {
    IntegratorOptions options;
    options.resistance_width = 0.0;
    const RoundTrip r = roundTrip(p, task, options);
    report("Adams, exact sign", r);
    CHECK(r.position < 1e-6);
    CHECK(r.angle < 1e-6);
    CHECK(r.speed < 1e-6);
  }
}

TEST_CASE("the round trip error falls as the tolerances tighten", "[integrator][round-trip]") {
  const Parameters p = Parameters::defaults();
  const Task task = Task::defaultTask();
  double previous = 1e300;
  for (const double tol : {1e-8, 1e-10, 1e-12}) {
    IntegratorOptions options;
    options.relative_tolerance = tol;
    options.absolute_tolerance = tol;
    const RoundTrip r = roundTrip(p, task, options);
    char name[32];
    std::snprintf(name, sizeof name, "tol %.0e", tol);
    report(name, r);
    const double e = std::max(r.position, r.angle);
    CHECK(e < previous / 10.0);
    previous = e;
  }
}
