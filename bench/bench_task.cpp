// Whole-task figures on the default task (include/coopdyn/task/task.hpp):
//  - task/inverse_dynamics_20000: the wheel torques at 20000 samples of
//    pre-evaluated kinematics (the inverse dynamics alone, no I/O);
//  - task/torques_20000: the same with the task's kinematics evaluated at
//    each sample (Trajectory::torques(t), what a feed-forward loop calls);
//  - task/evaluate_20000: everything of a trajectory point (torques, lambda,
//    energy, power, rigid-beam residual) at each sample;
//  - task/forward_simulation: CVODE (coopdyn::ForwardSimulator, default
//    options, breakpoints at the task's knots) under the task's torques, with
//    its steps and right-hand-side calls as counters;
//  - task/rhs_plant and task/rhs_torque: the two halves of one right-hand
//    side, the plant (D q_N_dot, the forward dynamics with the regularised
//    resistance, the two power quadratures) and the torque callable, to set
//    against the integrator's cost per step (bench/report.py).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "bench_registry.hpp"
#include "coopdyn/paper/energy.hpp"
#include "coopdyn/paper/forward_dynamics.hpp"
#include "coopdyn/simulation/forward_simulation.hpp"
#include "coopdyn/paper/inverse_dynamics.hpp"
#include "coopdyn/paper/kinematics.hpp"
#include "coopdyn/task/task.hpp"

namespace coopdyn_bench {

namespace {

using coopdyn::Configuration;
using coopdyn::WheelVector;

constexpr int kSamples = 20000;
constexpr int kOutputs = 400;  // output samples of the simulation (every 50 ms)

const coopdyn::IntegratorOptions& simulationOptions() {
  static const coopdyn::IntegratorOptions options{};
  return options;
}

// The default task, with the resistance regularised as the integrator's
// right-hand side is (the torques then reproduce the motion).
const coopdyn::Trajectory& trajectory() {
  static const coopdyn::Trajectory t(benchParameters(), coopdyn::Task::defaultTask(),
                                     simulationOptions().resistance_width);
  return t;
}

std::vector<double> sampleTimes(int n) {
  std::vector<double> times(n);
  const double T = trajectory().task().duration;
  for (int k = 0; k < n; ++k) times[k] = T * k / (n - 1);
  return times;
}

const std::vector<coopdyn::FormationState>& taskStates() {
  static const std::vector<coopdyn::FormationState> states = [] {
    std::vector<coopdyn::FormationState> s;
    for (double t : sampleTimes(kSamples)) s.push_back(trajectory().kinematics(t));
    return s;
  }();
  return states;
}

coopdyn::SimulationResult simulateTask() {
  const coopdyn::Trajectory& tr = trajectory();
  const coopdyn::FormationState start = tr.kinematics(0.0);
  const coopdyn::Breakpoints& knots = tr.path().breakpoints();
  const std::vector<double> breakpoints(knots.t.begin(), knots.t.begin() + knots.count);
  const auto torque = [&tr](double t, const Configuration&, const WheelVector&) { return tr.torques(t); };
  return coopdyn::simulate(benchParameters(), torque, 0.0, start.q, start.qN_dot, sampleTimes(kOutputs + 1),
                           simulationOptions(), breakpoints);
}

void inverseDynamicsAlongTask(benchmark::State& st) {
  const coopdyn::Parameters& p = benchParameters();
  const std::vector<coopdyn::FormationState>& states = taskStates();
  const double width = simulationOptions().resistance_width;
  for (auto _ : st) {
    for (const coopdyn::FormationState& s : states) {
      WheelVector tau = coopdyn::inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot, width);
      benchmark::DoNotOptimize(tau);
    }
  }
  st.counters["samples"] = kSamples;
}

void torquesAlongTask(benchmark::State& st) {
  const std::vector<double> times = sampleTimes(kSamples);
  const coopdyn::Trajectory& tr = trajectory();
  for (auto _ : st) {
    for (double t : times) {
      WheelVector tau = tr.torques(t);
      benchmark::DoNotOptimize(tau);
    }
  }
  st.counters["samples"] = kSamples;
}

void evaluateAlongTask(benchmark::State& st) {
  const std::vector<double> times = sampleTimes(kSamples);
  const coopdyn::Trajectory& tr = trajectory();
  for (auto _ : st) {
    for (double t : times) {
      coopdyn::TrajectoryPoint point = tr.evaluate(t);
      benchmark::DoNotOptimize(point);
    }
  }
  st.counters["samples"] = kSamples;
}

void forwardSimulation(benchmark::State& st) {
  coopdyn::IntegratorStatistics stats;
  for (auto _ : st) {
    coopdyn::SimulationResult r = simulateTask();
    stats = r.statistics;
    benchmark::DoNotOptimize(r);
  }
  st.counters["steps"] = static_cast<double>(stats.steps);
  st.counters["rhs_calls"] = static_cast<double>(stats.rhs_evaluations);
  st.counters["error_test_failures"] = static_cast<double>(stats.error_test_failures);
}

// The plant's half of one right-hand side, as in src/forward_simulation.cpp:
// q_dot = D q_N_dot, q_N_ddot by the forward dynamics, and the two powers.
struct PlantRhs {
  Configuration q_dot;
  WheelVector qN_ddot;
  double torquePower, resistancePower;
};

PlantRhs plantRhs(const coopdyn::Parameters& p, const Configuration& q, const WheelVector& w,
                  const WheelVector& tau, double width) {
  PlantRhs d;
  d.q_dot = coopdyn::generalizedVelocity(p, q, w);
  d.qN_ddot = coopdyn::forwardDynamics(p, q, w, tau, width);
  d.torquePower = coopdyn::torquePower(w, tau);
  d.resistancePower = coopdyn::resistancePower(p, w, width);
  return d;
}

}  // namespace

void registerTask() {
  benchmark::RegisterBenchmark("task/inverse_dynamics_20000", inverseDynamicsAlongTask)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("task/torques_20000", torquesAlongTask)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("task/evaluate_20000", evaluateAlongTask)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("task/forward_simulation", forwardSimulation)->Unit(benchmark::kMillisecond);
  const double width = simulationOptions().resistance_width;
  add("task/rhs_plant", [width](const State& s) -> PlantRhs {
    return plantRhs(benchParameters(), s.q, s.qN_dot, s.tau, width);
  });
  add("task/rhs_torque", [](const State& s) -> WheelVector {
    // A time in [0, 20 s] from the state, so that consecutive calls differ.
    return trajectory().torques(10.0 + 10.0 * std::sin(s.q(2)));
  });
}

// The simulation timed must be the right one: the task's torques, open loop,
// reproduce the task's motion (tests/integrator checks this to 1e-6).
bool checkTask() {
  const coopdyn::SimulationResult r = simulateTask();
  double error = 0.0;
  for (const coopdyn::SimulationSample& s : r.samples) {
    const coopdyn::FormationState ref = trajectory().kinematics(s.t);
    error = std::max(error, (s.q - ref.q).cwiseAbs().maxCoeff());
  }
  if (!(error < 1e-5)) {
    std::fprintf(stderr, "coopdyn_bench: the simulated task departs from the task by %.3g (> 1e-5)\n", error);
    return false;
  }
  return true;
}

}  // namespace coopdyn_bench
