// Uses the installed headers (and the compiled integrator when installed):
// exits 0 only if the inverse/forward round trip closes.
#include <coopdyn/coopdyn.hpp>
#include <iostream>

int main() {
  coopdyn::Parameters p = coopdyn::Parameters::defaults();
  p.validate();
  coopdyn::Configuration q = coopdyn::Configuration::Zero();
  q(coopdyn::kBeta1) = 0.2;
  const coopdyn::WheelVector w(3.0, 2.0, 3.5, 2.5), a(1.0, -1.0, 0.5, 0.0);
  const coopdyn::WheelVector tau = coopdyn::inverseDynamics(p, q, w, a);
  const double error = (coopdyn::forwardDynamics(p, q, w, tau) - a).norm();
  std::cout << "consumer: tau = " << tau.transpose() << ", round-trip error " << error << "\n";
  return error < 1e-12 ? 0 : 1;
}
