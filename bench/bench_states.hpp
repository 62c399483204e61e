#pragma once
// Pre-generated random inputs that every benchmark cycles through, so that no
// evaluation sees the same state twice in a row and none can be hoisted out
// of the loop. The same states exist as fixed-size and as dynamic-size
// vectors, so the generic dynamic-size formulation pays for its own
// evaluation only, not for a conversion of its inputs.

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include "coopdyn/paper/inverse_dynamics.hpp"
#include "coopdyn/paper/kinematics.hpp"
#include "coopdyn/core/parameters.hpp"
#include "coopdyn/core/types.hpp"

namespace coopdyn_bench {

struct State {
  coopdyn::Configuration q;
  coopdyn::WheelVector qN_dot, qN_ddot, tau;
  coopdyn::Configuration q_dot;  // D(q) q_N_dot
  coopdyn::WheelVector tau_id;   // the torques of (q, q_N_dot, q_N_ddot), for lambda
  Eigen::VectorXd qX, qN_dotX, qN_ddotX, tauX, q_dotX, tau_idX;  // the same, dynamic-size
};

/// A power of two, so the index wraps with a mask; 1024 states (~0.4 MB with
/// the dynamic copies) stay in the L2 cache, as a controller's would.
constexpr std::size_t kNumStates = 1024;

inline std::vector<State> makeStates(const coopdyn::Parameters& p, unsigned seed = 20211204u) {
  std::mt19937_64 rng(seed);
  const auto uniform = [&rng](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  std::vector<State> states(kNumStates);
  for (State& s : states) {
    s.q(coopdyn::kXM) = uniform(-10.0, 10.0);
    s.q(coopdyn::kYM) = uniform(-10.0, 10.0);
    for (int i = 2; i < coopdyn::kNumCoordinates; ++i) s.q(i) = uniform(-M_PI, M_PI);
    for (int i = 0; i < coopdyn::kNumWheels; ++i) {
      s.qN_dot(i) = uniform(-20.0, 20.0);
      s.qN_ddot(i) = uniform(-50.0, 50.0);
      s.tau(i) = uniform(-5.0, 5.0);
    }
    s.q_dot = coopdyn::generalizedVelocity(p, s.q, s.qN_dot);
    s.tau_id = coopdyn::inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot);
    s.qX = s.q;
    s.qN_dotX = s.qN_dot;
    s.qN_ddotX = s.qN_ddot;
    s.tauX = s.tau;
    s.q_dotX = s.q_dot;
    s.tau_idX = s.tau_id;
  }
  return states;
}

/// Cycles through the states: `const State& s = cycle.next();`.
class Cycle {
 public:
  explicit Cycle(const std::vector<State>& states) : states_(states.data()) {}
  const State& next() {
    const State& s = states_[i_];
    i_ = (i_ + 1) & (kNumStates - 1);
    return s;
  }

 private:
  const State* states_;
  std::size_t i_ = 0;
};

}  // namespace coopdyn_bench
