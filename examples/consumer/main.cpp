// Uses the installed headers (and the compiled integrator when installed):
// exits 0 only if the inverse/forward round trip closes and, with the
// integrator, a short constant-torque run conserves the energy balance.
#include <coopdyn/coopdyn.hpp>
#include <iostream>
#ifdef COOPDYN_CONSUMER_HAS_INTEGRATOR
#include <coopdyn/simulation/forward_simulation.hpp>
#endif

int main() {
  coopdyn::Parameters p = coopdyn::Parameters::defaults();
  p.validate();
  coopdyn::Configuration q = coopdyn::Configuration::Zero();
  q(coopdyn::kBeta1) = 0.2;
  const coopdyn::WheelVector w(3.0, 2.0, 3.5, 2.5), a(1.0, -1.0, 0.5, 0.0);
  const coopdyn::WheelVector tau = coopdyn::inverseDynamics(p, q, w, a);
  const double error = (coopdyn::forwardDynamics(p, q, w, tau) - a).norm();
  std::cout << "consumer: tau = " << tau.transpose() << ", round-trip error " << error << "\n";
  if (!(error < 1e-12)) return 1;
#ifdef COOPDYN_CONSUMER_HAS_INTEGRATOR
  const coopdyn::TorqueFunction constant = [](double, const coopdyn::Configuration&,
                                              const coopdyn::WheelVector&) {
    return coopdyn::WheelVector(0.2, 0.1, 0.2, 0.1);
  };
  const coopdyn::SimulationResult run = coopdyn::simulate(p, constant, 0.0, q, w, {0.0, 1.0});
  const coopdyn::SimulationSample& end = run.samples.back();
  const double start_energy = run.samples.front().energy;
  const double balance = end.energy - start_energy - end.torque_work - end.resistance_work;
  std::cout << "consumer: 1 s simulated in " << run.statistics.steps << " steps, energy balance " << balance
            << " J\n";
  if (!(std::abs(balance) < 1e-8 * std::max(1.0, start_energy))) return 1;
#endif
  return 0;
}
