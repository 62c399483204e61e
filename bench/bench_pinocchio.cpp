// The Pinocchio peer (bench/pinocchio/) beside coopdyn: the same
// evaluations, "<evaluation>/pinocchio" with M by CRBA and the bias by
// nonLinearEffects, and "<evaluation>/pinocchio_rnea" where one RNEA call
// does the work. Pinocchio's headers stay in pinocchio_peer.cpp.
#include <string>

#include "bench_registry.hpp"
#include "coopdyn/paper/energy.hpp"
#include "coopdyn/paper/forward_dynamics.hpp"
#include "coopdyn/core/generalized_dynamics.hpp"
#include "coopdyn/paper/inverse_dynamics.hpp"
#include "coopdyn/paper/projected_dynamics.hpp"
#include "coopdyn/core/rolling_resistance.hpp"
#include "pinocchio_peer.hpp"

namespace coopdyn_bench {

namespace {

using coopdyn::Configuration;
using coopdyn::GeneralizedMatrix;
using coopdyn::WheelMatrix;
using coopdyn::WheelVector;

const coopdyn_pinocchio::Peer& peer() {
  static const coopdyn_pinocchio::Peer instance([] {
    const coopdyn::Parameters& p = benchParameters();
    return coopdyn_pinocchio::BodyParameters{p.m0,   p.m1, p.m11, p.I0z, p.Iz1, p.Iz11,
                                             p.Ix11, p.r,  p.l,   p.l1,  p.l2};
  }());
  return instance;
}

GeneralizedMatrix pinMass(const State& s) {
  GeneralizedMatrix M;
  peer().massMatrix(s.q.data(), M.data());
  return M;
}
Configuration pinBias(const State& s) {
  Configuration h;
  peer().bias(s.q.data(), s.q_dot.data(), h.data());
  return h;
}
WheelMatrix pinProjectedMass(const State& s) {
  WheelMatrix MN;
  peer().projectedMassMatrix(s.q.data(), MN.data());
  return MN;
}
WheelVector pinProjectedBias(const State& s) {
  WheelVector h;
  peer().projectedBias(s.q.data(), s.qN_dot.data(), h.data());
  return h;
}
WheelVector pinProjectedBiasRnea(const State& s) {
  WheelVector h;
  peer().projectedBiasRnea(s.q.data(), s.qN_dot.data(), h.data());
  return h;
}
WheelVector pinInverse(const State& s) {
  WheelVector QN;
  peer().projectedForces(s.q.data(), s.qN_dot.data(), s.qN_ddot.data(), QN.data());
  return QN + coopdyn::rollingResistanceTorque(benchParameters(), s.qN_dot);
}
WheelVector pinInverseRnea(const State& s) {
  WheelVector QN;
  peer().projectedForcesRnea(s.q.data(), s.qN_dot.data(), s.qN_ddot.data(), QN.data());
  return QN + coopdyn::rollingResistanceTorque(benchParameters(), s.qN_dot);
}
WheelVector pinForward(const State& s) {
  const WheelVector QN = coopdyn::projectedGeneralizedForces(benchParameters(), s.qN_dot, s.tau);
  WheelVector acc;
  peer().projectedAccelerations(s.q.data(), s.qN_dot.data(), QN.data(), acc.data());
  return acc;
}
double pinEnergy(const State& s) { return peer().kineticEnergy(s.q.data(), s.qN_dot.data()); }

}  // namespace

std::string pinocchioVersion() { return COOPDYN_BENCH_PINOCCHIO_VERSION; }

void registerPinocchio() {
  add("M/pinocchio", pinMass);
  add("C_q_dot/pinocchio", pinBias);
  add("M_N/pinocchio", pinProjectedMass);
  add("C_N_qN_dot/pinocchio", pinProjectedBias);
  add("C_N_qN_dot/pinocchio_rnea", pinProjectedBiasRnea);
  add("inverse_dynamics/pinocchio", pinInverse);
  add("inverse_dynamics/pinocchio_rnea", pinInverseRnea);
  add("forward_dynamics/pinocchio", pinForward);
  add("energy/pinocchio", pinEnergy);
}

bool checkPinocchio() {
  const coopdyn::Parameters& p = benchParameters();
  Check check;
  for (std::size_t i = 0; i < 64; ++i) {
    const State& s = benchStates()[i];
    check("M pinocchio", pinMass(s), coopdyn::massMatrix(p, s.q));
    check("C q_dot pinocchio", pinBias(s), coopdyn::coriolisMatrix(p, s.q, s.q_dot) * s.q_dot);
    check("M_N pinocchio", pinProjectedMass(s), coopdyn::projectedMassMatrix(p, s.q));
    const WheelVector h = coopdyn::projectedBias(p, s.q, s.qN_dot);
    check("C_N q_N_dot pinocchio", pinProjectedBias(s), h);
    check("C_N q_N_dot pinocchio rnea", pinProjectedBiasRnea(s), h);
    const WheelVector tau = coopdyn::inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot);
    check("inverse dynamics pinocchio", pinInverse(s), tau);
    check("inverse dynamics pinocchio rnea", pinInverseRnea(s), tau);
    check("forward dynamics pinocchio", pinForward(s), coopdyn::forwardDynamics(p, s.q, s.qN_dot, s.tau));
    check.scalar("energy pinocchio", pinEnergy(s), coopdyn::projectedKineticEnergy(p, s.q, s.qN_dot));
  }
  return check.ok();
}

}  // namespace coopdyn_bench
