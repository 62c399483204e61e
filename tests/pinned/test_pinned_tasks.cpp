// Both models along the default (tandem) task and an abreast task: the motion
// is feasible for the pinned beam, both torque sets meet the power balance
// with dE/dt from autodiff of eq. 3.8, and the paper's torques are not in the
// pinned family (the lambda_3 tie). Prints the figures docs/model.md quotes.
#include <catch2/catch.hpp>

#include <cstdio>

#include "coopdyn/coopdyn.hpp"
#include "coopdyn/pinned.hpp"
#include "support/autodiff.hpp"
#include "support/tasks.hpp"

using namespace coopdyn;
using coopdyn_test::TimeAD;

namespace {

using coopdyn_test::abreastTask;

struct Summary {
  double paperPeak = 0, pinnedPeak = 0, minTorquePeak = 0, distance = 0, distanceTime = 0, internalPeak = 0;
  double distanceMax = 0;  // min over s of max_ij |tau_paper - tau(s)|
  double muPeak = 0, fPeak = 0;
  double speedResidual = 0, accelerationResidual = 0, velocityGap = 0;
  double balancePaper = 0, balancePinned = 0, balanceMinTorque = 0, powerGap = 0, energyGap = 0;
  bool allPerpendicular = true, nonePerpendicular = true;
  long samples = 0;
};

Summary run(const Parameters& p, const Task& task) {
  const Trajectory tr(p, task);
  Summary out;
  const long count = tr.sampleCount(100.0);
  for (long i = 0; i < count; ++i) {
    const double t = i / 100.0;
    const FormationState s = tr.kinematics(t);
    const Configuration& q = s.q;
    const WheelVector &u = s.qN_dot, &a = s.qN_ddot;
    ++out.samples;
    // The pinned beam's kinematics hold on the task's motion.
    const Configuration qd = generalizedVelocity(p, q, u);  // the paper's D q_N_dot
    const double speed = robotVelocities(p, u).norm() + 1e-3;
    out.speedResidual = std::max(out.speedResidual, std::abs(pinned::speedResidual(p, q, u)) / speed);
    out.accelerationResidual = std::max(out.accelerationResidual,
                                        std::abs(pinned::accelerationResidual(p, q, u, a)) / (speed * (1 + robotVelocities(p, a).norm())));
    out.velocityGap = std::max(out.velocityGap, (pinned::generalizedVelocity(p, q, u) - qd).norm() / speed);

    // dE/dt by autodiff in time of eq. 3.8 along q_dot = D u, q_ddot = D a + D_dot u.
    const Configuration qdd = kinematicMatrix(p, q) * a + kinematicMatrixDerivative(p, q, u) * u;
    const TimeAD E = kineticEnergy(p.cast<TimeAD>(), coopdyn_test::alongTime<9>(q, qd),
                                   coopdyn_test::alongTime<9>(qd, qdd));
    const double dEdt = E.derivatives()(0), loss = resistancePower(p, u);
    out.energyGap = std::max(out.energyGap, std::abs(pinned::kineticEnergy(p, q, u) - E.value()) / (E.value() + 1e-9));

    const WheelVector paper = inverseDynamics(p, q, u, a);
    const pinned::TorqueFamilyT<double> family = pinned::torqueFamily(p, q, u, a);
    const WheelVector pinnedTau = family.torques(0.0);
    const double sMin = family.internalForce(pinned::Allocation::minimumTorque());
    const WheelVector minTau = family.torques(sMin);
    const auto balance = [&](const WheelVector& tau) {
      const double power = torquePower(u, tau);
      return std::abs(power + loss - dEdt) / (std::abs(power) + std::abs(loss) + std::abs(dEdt) + 1e-9);
    };
    out.balancePaper = std::max(out.balancePaper, balance(paper));
    out.balancePinned = std::max(out.balancePinned, balance(pinnedTau));
    out.balanceMinTorque = std::max(out.balanceMinTorque, balance(minTau));
    out.powerGap = std::max(out.powerGap, std::abs(torquePower(u, paper) - torquePower(u, pinnedTau)) /
                                              (std::abs(torquePower(u, paper)) + 1e-9));

    // Distance of the paper's torques from the pinned family {tau(0) + s w}.
    WheelVector d = paper - pinnedTau;
    const WheelVector& w = family.per_newton;
    if (!family.perpendicular) d -= w * (d.dot(w) / w.squaredNorm());
    if (d.norm() > out.distance) {
      out.distance = d.norm();
      out.distanceTime = t;
    }
    // The same in the largest wheel torque: min_s max_ij |paper - tau(s)| is
    // convex in s, found by golden-section search.
    {
      const auto worstWheel = [&](double sx) { return (paper - family.torques(sx)).cwiseAbs().maxCoeff(); };
      double best = worstWheel(0.0);
      if (!family.perpendicular) {
        double lo = -1e4, hi = 1e4;
        for (int it = 0; it < 200; ++it) {
          const double m1 = lo + (hi - lo) * 0.381966, m2 = hi - (hi - lo) * 0.381966;
          if (worstWheel(m1) < worstWheel(m2)) hi = m2; else lo = m1;
        }
        best = std::min(best, worstWheel((lo + hi) / 2));
      }
      out.distanceMax = std::max(out.distanceMax, best);
    }
    out.allPerpendicular = out.allPerpendicular && family.perpendicular;
    out.nonePerpendicular = out.nonePerpendicular && !family.perpendicular;
    out.paperPeak = std::max(out.paperPeak, paper.cwiseAbs().maxCoeff());
    out.pinnedPeak = std::max(out.pinnedPeak, pinnedTau.cwiseAbs().maxCoeff());
    out.minTorquePeak = std::max(out.minTorquePeak, minTau.cwiseAbs().maxCoeff());
    out.internalPeak = std::max(out.internalPeak, std::abs(sMin));
    const pinned::Forces F = pinned::forces(p, q, u, a, 0.0);
    out.muPeak = std::max(out.muPeak, F.mu.maxCoeff());
    out.fPeak = std::max(out.fPeak, std::max(F.F1.norm(), F.F2.norm()));
  }
  return out;
}

void print(const char* name, const Summary& s) {
  std::printf(
      "pinned vs paper, %s task (%ld samples at 100 Hz): peak |tau| paper %.4f N m, pinned (zero internal force) "
      "%.4f N m, pinned (minimum torque) %.4f N m; largest distance of the paper's torques from the pinned family "
      "%.4f N m (Euclidean, at t = %.2f s), %.4f N m (largest wheel torque); peak minimum-torque internal force %.4f N; peak |F_j| %.4f N; peak friction demand "
      "%.5f; feasibility: speed residual %.2e, acceleration residual %.2e, q_dot gap %.2e; power balance (relative): "
      "paper %.2e, pinned %.2e, minimum torque %.2e; power gap %.2e; E gap %.2e\n",
      name, s.samples, s.paperPeak, s.pinnedPeak, s.minTorquePeak, s.distance, s.distanceTime, s.distanceMax, s.internalPeak,
      s.fPeak, s.muPeak, s.speedResidual, s.accelerationResidual, s.velocityGap, s.balancePaper, s.balancePinned,
      s.balanceMinTorque, s.powerGap, s.energyGap);
}

void checkBoth(const Summary& s) {
  CHECK(s.speedResidual < 1e-13);
  CHECK(s.accelerationResidual < 1e-12);
  CHECK(s.velocityGap < 1e-13);
  CHECK(s.energyGap < 1e-13);
  CHECK(s.balancePaper < 1e-10);
  CHECK(s.balancePinned < 1e-10);
  CHECK(s.balanceMinTorque < 1e-10);
  CHECK(s.powerGap < 1e-10);
  // The physical point: the paper's torques fight a tie a pin cannot carry.
  CHECK(s.distance > 0.5);
}

}  // namespace

TEST_CASE("default task: feasible for both models, same power, paper torques outside the pinned family",
          "[pinned][task]") {
  const Summary s = run(Parameters::defaults(), Task::defaultTask());
  print("default (tandem)", s);
  checkBoth(s);
  CHECK(s.nonePerpendicular);
}

TEST_CASE("abreast task: on the perpendicular set throughout, feasible, same power, paper torques differ",
          "[pinned][task][perpendicular]") {
  const Summary s = run(Parameters::defaults(), abreastTask());
  print("abreast", s);
  checkBoth(s);
  CHECK(s.allPerpendicular);
  CHECK(s.internalPeak == 0.0);
}

TEST_CASE("forward(inverse) along the abreast and default tasks", "[pinned][task][forward]") {
  const Parameters p = Parameters::defaults();
  for (const Task& task : {Task::defaultTask(), abreastTask()}) {
    const Trajectory tr(p, task);
    double worst = 0.0;
    for (long i = 0; i < tr.sampleCount(100.0); ++i) {
      const FormationState s = tr.kinematics(i / 100.0);
      const WheelVector tau = pinned::inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot);
      const WheelVector a = pinned::forwardDynamics(p, s.q, s.qN_dot, tau);
      worst = std::max(worst, (a - s.qN_ddot).norm() / (s.qN_ddot.norm() + 1e-3));
    }
    INFO(formationName(task.formation) << ": largest relative error " << worst);
    CHECK(worst < 1e-9);
  }
}
