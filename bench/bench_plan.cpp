// The planner (include/coopdyn/plan/, docs/planning.md) on the default
// task's path with 1000 gridpoints:
//  - plan/paper_1000, plan/pinned_friction_1000: a whole plan, coefficients
//    included (the path's geometry at every gridpoint, three model
//    evaluations each, the rows, the controllable sets, the forward pass and
//    the times); the pinned beam with the friction polygon of 32 facets per wheel;
//  - plan/paper_1000_coefficients and plan/paper_1000_solve: the two halves;
//  - plan/pinned_friction_1000_solve: the pinned beam's 136 rows per gridpoint;
//  - plan/task_path_at: one evaluation of the path's geometry (s -> t by
//    Newton, the path's quadrature, the formation);
//  - spline/path_evaluate: a waypoint path (spline_path.hpp) at arc length s,
//    position, theta, kappa and its two s-derivatives; spline/curve_evaluate:
//    the quintic alone, value and four derivatives; beside them, in the same
//    binary and run, spline/paper_inverse_dynamics: the paper's inverse
//    dynamics through the class on bench_states.hpp's 1024 random states.
// bench/bench_plan_toppra.py sets these against toppra in the same run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>

#include "bench_registry.hpp"
#include "bench_states.hpp"
#include "coopdyn/pinned.hpp"
#include "coopdyn/plan/plan.hpp"
#include "coopdyn/task/spline_path.hpp"

namespace coopdyn_bench {

namespace {

constexpr int kGridpoints = 1000;

const coopdyn::plan::TaskPathGeometry& taskPath() {
  static const coopdyn::plan::TaskPathGeometry path(benchParameters(), coopdyn::Task::defaultTask());
  return path;
}

coopdyn::plan::PlanLimits limits(bool friction) {
  coopdyn::plan::PlanLimits l;
  l.tau_max.setConstant(0.5);
  l.wheel_speed_max = 8.0;
  if (friction) l.mu = 0.05;
  return l;
}

template <typename Model>
void wholePlan(benchmark::State& st, const Model& model, bool friction) {
  coopdyn::plan::PathPlanner<Model> planner(model, limits(friction));
  planner.plan(taskPath(), kGridpoints);  // the storage, once
  for (auto _ : st) {
    const coopdyn::plan::Plan& result = planner.plan(taskPath(), kGridpoints);
    benchmark::DoNotOptimize(result.t.back());
  }
  st.counters["duration_s"] = planner.result().duration();
}

template <typename Model>
void solveOnly(benchmark::State& st, const Model& model, bool friction) {
  coopdyn::plan::PathPlanner<Model> planner(model, limits(friction));
  planner.plan(taskPath(), kGridpoints);
  for (auto _ : st) {
    planner.solve();
    benchmark::DoNotOptimize(planner.result().t.back());
  }
}

// A slalom of 60 waypoints, unevenly spaced (about 11 m).
const coopdyn::SplinePath& waypointPath() {
  static const coopdyn::SplinePath path = [] {
    coopdyn::SplinePath::Waypoints w(2, 60);
    for (int k = 0; k < 60; ++k) {
      const double t = 0.2 * k;
      w(0, k) = 2.0 * std::cos(0.3 * t) + t;
      w(1, k) = std::sin(t);
    }
    return coopdyn::SplinePath(w);
  }();
  return path;
}

}  // namespace

bool checkPlan() {
  // The planned motion is the one tests/plan and tests/python/test_plan_toppra.py check.
  coopdyn::plan::PathPlanner<coopdyn::PaperModel> planner(benchModel<coopdyn::PaperModel>(), limits(false));
  const double T = planner.plan(taskPath(), kGridpoints).duration();
  Check check(1e-6);
  check.scalar("plan/paper_1000 duration", T, 16.285316966);
  return check.ok();
}

void registerPlan() {
  benchmark::RegisterBenchmark("plan/paper_1000", [](benchmark::State& st) {
    wholePlan(st, benchModel<coopdyn::PaperModel>(), false);
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("plan/pinned_friction_1000", [](benchmark::State& st) {
    wholePlan(st, benchModel<coopdyn::pinned::PinnedModel>(), true);
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("plan/paper_1000_coefficients", [](benchmark::State& st) {
    coopdyn::plan::PathPlanner<coopdyn::PaperModel> planner(benchModel<coopdyn::PaperModel>(), limits(false));
    planner.computeCoefficients(taskPath(), kGridpoints);
    for (auto _ : st) {
      planner.computeCoefficients(taskPath(), kGridpoints);
      benchmark::DoNotOptimize(planner.coefficients().back().a(0));
    }
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("plan/paper_1000_solve", [](benchmark::State& st) {
    solveOnly(st, benchModel<coopdyn::PaperModel>(), false);
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("plan/pinned_friction_1000_solve", [](benchmark::State& st) {
    solveOnly(st, benchModel<coopdyn::pinned::PinnedModel>(), true);
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("spline/path_evaluate", [](benchmark::State& st) {
    const coopdyn::SplinePath& path = waypointPath();
    const double L = path.length();
    double s = 0.0;
    for (auto _ : st) {
      s += 0.618 * L;
      if (s > L) s -= L;
      const coopdyn::PathPoint pt = path.evaluate(s);
      benchmark::DoNotOptimize(pt);  // the whole point: a field left unread would not be computed
    }
  });
  benchmark::RegisterBenchmark("spline/curve_evaluate", [](benchmark::State& st) {
    const coopdyn::QuinticSplineT<double, 2>& curve = waypointPath().curve();
    const double a = curve.front(), range = curve.back() - curve.front();
    double u = 0.0;
    for (auto _ : st) {
      u += 0.618;
      if (u > 1.0) u -= 1.0;
      const coopdyn::SplineDerivativesT<double, 2> d = curve.evaluate(a + u * range);
      benchmark::DoNotOptimize(d);
    }
  });
  benchmark::RegisterBenchmark("spline/paper_inverse_dynamics", [](benchmark::State& st) {
    const coopdyn::PaperModel& model = benchModel<coopdyn::PaperModel>();
    static const std::vector<State> states = makeStates(benchParameters());
    std::size_t i = 0;
    for (auto _ : st) {
      const State& x = states[i];
      benchmark::DoNotOptimize(model.at(x.q, x.qN_dot).inverseDynamics(x.qN_ddot));
      i = (i + 1) & (kNumStates - 1);
    }
  });
  benchmark::RegisterBenchmark("plan/task_path_at", [](benchmark::State& st) {
    const double L = taskPath().length();
    double s = 0.0;
    for (auto _ : st) {
      s += 0.618 * L;
      if (s > L) s -= L;
      const coopdyn::plan::WheelPathPoint pt = taskPath().at(s);
      benchmark::DoNotOptimize(pt);
    }
  });
}

}  // namespace coopdyn_bench
