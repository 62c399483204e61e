#pragma once
// Shared by the benchmark translation units: the parameters and states every
// benchmark uses, the registration helper, and the start-up agreement check.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_states.hpp"
#include "coopdyn/core/parameters.hpp"

namespace coopdyn_bench {

/// The documented default parameters (docs/model.md), validated.
inline const coopdyn::Parameters& benchParameters() {
  static const coopdyn::Parameters p = [] {
    const coopdyn::Parameters d = coopdyn::Parameters::defaults();
    d.validate();
    return d;
  }();
  return p;
}

/// Model of the benchmark's parameters, built (and validated) once, as a
/// control loop holds it.
template <typename Model>
const Model& benchModel() {
  static const Model m(benchParameters());
  return m;
}

inline const std::vector<State>& benchStates() {
  static const std::vector<State> states = makeStates(benchParameters());
  return states;
}

/// Registers "<evaluation>/<variant>": f(state) is evaluated on the cycled
/// states and its result (a concrete type, never an expression) goes
/// through DoNotOptimize.
template <typename F>
void add(const std::string& name, F f) {
  benchmark::RegisterBenchmark(name.c_str(), [f](benchmark::State& st) {
    Cycle cycle(benchStates());
    for (auto _ : st) {
      const State& s = cycle.next();
      auto result = f(s);
      benchmark::DoNotOptimize(result);
    }
  });
}

/// Relative agreement of two results, reported by name when it fails.
class Check {
 public:
  explicit Check(double tolerance = 1e-10) : tolerance_(tolerance) {}

  template <typename A, typename B>
  void operator()(const char* what, const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
    const double den = std::max(b.norm(), 1e-12);
    report(what, (a - b).norm() / den);
  }
  void scalar(const char* what, double a, double b) {
    report(what, std::abs(a - b) / std::max(std::abs(b), 1e-12));
  }
  bool ok() const { return ok_; }
  double worst() const { return worst_; }

 private:
  void report(const char* what, double error) {
    worst_ = std::max(worst_, error);
    if (!(error <= tolerance_)) {
      if (ok_)
        std::fprintf(stderr, "coopdyn_bench: %s: relative error %.3g > %.1g\n", what, error, tolerance_);
      ok_ = false;
    }
  }
  double tolerance_;
  double worst_ = 0.0;
  bool ok_ = true;
};

#ifdef COOPDYN_BENCH_HAVE_PINOCCHIO
void registerPinocchio();  // bench_pinocchio.cpp
bool checkPinocchio();
std::string pinocchioVersion();
#endif
#ifdef COOPDYN_BENCH_HAVE_TASK
void registerTask();  // bench_task.cpp
bool checkTask();
#endif
void registerControl();  // bench_control.cpp
bool checkControl();
void registerPinned();  // bench_pinned.cpp
bool checkPinned();
void registerModels();  // bench_models.cpp: every registered model
bool checkModels();
void registerLinearizations();  // bench_linearization.cpp: every registered model's f + A + B
bool checkLinearizations();
void registerPlan();  // bench_plan.cpp
bool checkPlan();

}  // namespace coopdyn_bench
