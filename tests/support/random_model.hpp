#pragma once
// Random parameters and states from a fixed seed, shared by the test suites.
// Ranges cover small laboratory robots up to heavy carts, l2 of either sign.

#include <cmath>
#include <random>

#include "coopdyn/core/parameters.hpp"
#include "coopdyn/core/types.hpp"

namespace coopdyn_test {

constexpr unsigned kSeed = 20211204u;
// Random states and parameter sets per property. The sanitizer build sets
// COOPDYN_TEST_SAMPLES lower: it looks for memory errors, not numerical ones.
#ifndef COOPDYN_TEST_SAMPLES
#define COOPDYN_TEST_SAMPLES 1000
#endif
constexpr int kSamples = COOPDYN_TEST_SAMPLES;

class RandomModel {
 public:
  explicit RandomModel(unsigned seed = kSeed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

  coopdyn::Parameters parameters() {
    coopdyn::Parameters p;
    p.m0 = uniform(0.5, 30.0);
    p.m1 = uniform(1.0, 30.0);
    p.m11 = uniform(0.1, 2.0);
    p.r = uniform(0.03, 0.2);
    p.l = uniform(0.3, 3.0);
    p.l1 = uniform(0.05, 0.4);
    p.l2 = uniform(-0.2, 0.2);
    p.I0z = p.m0 * p.l * p.l / 12.0 * uniform(0.5, 1.5);
    p.Iz1 = uniform(0.01, 1.0);
    p.Iz11 = p.m11 * p.r * p.r / 2.0 * uniform(0.5, 1.5);
    p.Ix11 = p.m11 * p.r * p.r / 4.0 * uniform(0.5, 1.5);
    for (int i = 0; i < coopdyn::kNumWheels; ++i) {
      p.f(i) = uniform(0.0, 0.01);
      p.N(i) = uniform(10.0, 200.0);
    }
    return p;
  }

  coopdyn::Configuration configuration() {
    coopdyn::Configuration q;
    q(coopdyn::kXM) = uniform(-10.0, 10.0);
    q(coopdyn::kYM) = uniform(-10.0, 10.0);
    for (int i = 2; i < coopdyn::kNumCoordinates; ++i) q(i) = uniform(-M_PI, M_PI);
    return q;
  }

  coopdyn::WheelVector wheelSpeeds() { return vector4(-20.0, 20.0); }
  coopdyn::WheelVector wheelAccelerations() { return vector4(-50.0, 50.0); }
  coopdyn::WheelVector torques() { return vector4(-5.0, 5.0); }

  coopdyn::WheelVector vector4(double lo, double hi) {
    coopdyn::WheelVector v;
    for (int i = 0; i < 4; ++i) v(i) = uniform(lo, hi);
    return v;
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace coopdyn_test
