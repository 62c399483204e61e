// The formation along a path (path_motion.hpp, timed_path.hpp):
// - agreement with the velocity-profile task: the default task's path,
//   sampled as waypoints, gives its torques to the spline's interpolation
//   error, which converges as the spacing shrinks;
// - rigid-beam kinematics for any beam angle, checked with the pinned beam's
//   own kinematics (feasibility residuals, q_dot) and finite differences;
// - the paper model's mismatch against its kinematic matrix D (eq. 2.4);
// - timed trajectories: samples of the default task, stops, refused samples.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "coopdyn/coopdyn.hpp"
#include "coopdyn/pinned.hpp"
#include "coopdyn/task/path_motion.hpp"
#include "coopdyn/task/timed_path.hpp"

using namespace coopdyn;

namespace {

// The time at which the task has travelled s along its path (bisection; v >= 0 throughout).
double timeAt(const Task& task, double s) {
  double lo = 0.0, hi = task.duration;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    (task.v.integral(m) < s ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}

// The task's path sampled every h metres of arc length (and at its end).
Eigen::Matrix2Xd sampledPath(const Task& task, const Trajectory& tr, double h) {
  const double L = task.v.integral(task.duration);
  const int n = static_cast<int>(std::ceil(L / h - 1e-9)) + 1;
  Eigen::Matrix2Xd w(2, n);
  for (int k = 0; k < n; ++k) {
    const double t = k == n - 1 ? task.duration : timeAt(task, k * h);
    const Configuration q = tr.kinematics(t).q;
    w.col(k) << q(kXM), q(kYM);
  }
  return w;
}

struct Agreement {
  double torque;  // largest |tau_path - tau_task| (N m)
  double speed;   // largest |q_N_dot| difference (rad/s)
  double peak;    // largest |tau_task| (N m)
};

// The velocity-profile task against the same motion along its sampled path,
// timed by the task's own s(t) = int v, s_dot = v, s_ddot = v_dot.
Agreement agreement(const Task& task, double h, double psi) {
  const Parameters p = Parameters::defaults();
  const Trajectory tr(p, task);
  const PathMotion motion(p, SplinePath(sampledPath(task, tr, h)), BeamAngleProfile::constant(psi));
  Agreement a{0.0, 0.0, 0.0};
  for (double t = 0.0; t <= task.duration + 1e-9; t += 0.01) {
    const TrajectoryPoint pt = tr.evaluate(t);
    const ProfileSample v = task.v.evaluate(t);
    const PathMotionState s = motion.evaluate(task.v.integral(t), v.value, v.rate);
    const WheelVector tau = inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot);
    a.torque = std::max(a.torque, (tau - pt.tau).cwiseAbs().maxCoeff());
    a.speed = std::max(a.speed, (s.qN_dot - pt.state.qN_dot).cwiseAbs().maxCoeff());
    a.peak = std::max(a.peak, pt.tau.cwiseAbs().maxCoeff());
  }
  return a;
}

// A curved route for the kinematic checks.
Eigen::Matrix2Xd curvedRoute() {
  Eigen::Matrix2Xd w(2, 9);
  w << 0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0,  //
      0.0, 0.2, 0.8, 1.0, 0.5, -0.2, -0.4, 0.0, 0.6;
  return w;
}

}  // namespace

// The default task's path is C4 with a jump of its fifth derivative at every
// breakpoint of omega (omega is a C2 smoothstep profile in t); the quintic
// spline's error in kappa'' is then O(h^2) there, and the tandem torques
// depend on kappa'' (through the steering's acceleration), the abreast ones
// only on kappa' (O(h^3)). Measured with the default parameters, samples every
// 0.01 s over the 20 s (peak |tau| 0.889 N m tandem, 0.808 N m abreast):
//
//   spacing h   tandem max |dtau|   abreast max |dtau|
//   0.1 m       1.59e-2 N m         3.47e-3 N m
//   0.05 m      3.48e-3 N m         4.35e-4 N m
//   0.025 m     8.86e-4 N m         5.49e-5 N m
TEST_CASE("the default task's path sampled as waypoints gives its torques to the interpolation error",
          "[path][agreement]") {
  Task abreast = Task::defaultTask();
  abreast.formation = Formation::kAbreast;
  const double bound[2][3] = {{2.4e-2, 5.2e-3, 1.4e-3}, {5.2e-3, 6.5e-4, 8.5e-5}};
  const double order[2] = {3.4, 6.0};  // the error ratio each halving of h must at least reach
  for (int f = 0; f < 2; ++f) {
    const Task task = f == 0 ? Task::defaultTask() : abreast;
    const double psi = f == 0 ? 0.0 : EIGEN_PI / 2;
    double previous = 0.0;
    int i = 0;
    for (const double h : {0.1, 0.05, 0.025}) {
      const Agreement a = agreement(task, h, psi);
      INFO(formationName(task.formation) << ", h = " << h << " m: max |dtau| " << a.torque << " N m of "
                                         << a.peak << ", max |d q_N_dot| " << a.speed << " rad/s");
      CHECK(a.torque < bound[f][i]);
      if (i > 0) CHECK(previous / a.torque > order[f]);
      previous = a.torque;
      ++i;
    }
  }
  // Negative control: the same path with the beam 3 degrees off the tangent is far outside the bound.
  const Agreement off = agreement(Task::defaultTask(), 0.025, 3.0 * EIGEN_PI / 180.0);
  CHECK(off.torque > 10 * bound[0][2]);
}

TEST_CASE("any beam angle gives rigid-beam kinematics that the pinned beam follows exactly", "[path]") {
  const Parameters p = Parameters::defaults();
  const SplinePath path(curvedRoute());
  const double L = path.length();
  std::vector<BeamAngleProfile> beams = {
      BeamAngleProfile::constant(0.0), BeamAngleProfile::constant(EIGEN_PI / 2),
      BeamAngleProfile::constant(0.6),
      BeamAngleProfile::through({0.0, 0.3 * L, 0.7 * L, L}, {0.2, 0.9, -0.3, 0.1})};
  for (const BeamAngleProfile& beam : beams) {
    const PathMotion motion(p, path, beam);
    double worst = 0.0, worstFd = 0.0;
    for (double s = 0.1; s < L - 0.1; s += 0.173) {
      const double s_dot = 0.3 + 0.1 * std::sin(s), s_ddot = 0.2 * std::cos(3 * s);
      const PathMotionState st = motion.evaluate(s, s_dot, s_ddot);
      const PathFormationGeometry& g = st.geometry;
      // The pinned beam's feasibility rows hold, and its q_dot is the motion's.
      worst = std::max(worst, std::abs(pinned::speedResidual(p, st.q, st.qN_dot)));
      worst = std::max(worst, std::abs(pinned::accelerationResidual(p, st.q, st.qN_dot, st.qN_ddot)));
      const Configuration q_dot = pinned::generalizedVelocity(p, st.q, st.qN_dot);
      worst = std::max(worst, rigidBeamResidual(p, st.q, q_dot).cwiseAbs().maxCoeff());
      worst = std::max(worst, std::abs(q_dot(kXM) - s_dot * std::cos(g.path.theta)));
      worst = std::max(worst, std::abs(q_dot(kYM) - s_dot * std::sin(g.path.theta)));
      worst = std::max(worst, std::abs(q_dot(kPhi) - (g.path.kappa + g.beam.psi_s) * s_dot));
      // Central differences along a motion s(t) = s + s_dot t + s_ddot t^2 / 2: q, q_N_dot.
      const double dt = 1e-5;
      const auto at = [&](double t) {
        return motion.evaluate(s + s_dot * t + 0.5 * s_ddot * t * t, s_dot + s_ddot * t, s_ddot);
      };
      const PathMotionState a = at(-dt), b = at(dt);
      worstFd = std::max(worstFd, ((b.q - a.q) / (2 * dt) - q_dot).cwiseAbs().maxCoeff());
      worstFd = std::max(worstFd, ((b.qN_dot - a.qN_dot) / (2 * dt) - st.qN_ddot).cwiseAbs().maxCoeff());
    }
    CHECK(worst < 1e-12);
    CHECK(worstFd < 1e-5);
  }
}

TEST_CASE("the paper model's mismatch is D's phi row against the motion; zero for tandem and abreast",
          "[path]") {
  const Parameters p = Parameters::defaults();
  const SplinePath path(curvedRoute());
  for (const double psi : {0.0, double(EIGEN_PI / 2), double(-EIGEN_PI / 2), double(EIGEN_PI), 0.5}) {
    const PathMotion motion(p, path, BeamAngleProfile::constant(psi));
    double largest = 0.0, worst = 0.0;
    for (double s = 0.0; s <= path.length(); s += 0.05) {
      const PathMotionState st = motion.evaluate(s, 0.4, 0.0);
      const Configuration paper = generalizedVelocity(p, st.q, st.qN_dot);  // eq. 2.3
      const double phi_dot = (st.geometry.path.kappa + st.geometry.beam.psi_s) * 0.4;
      worst = std::max(worst, std::abs((phi_dot - paper(kPhi)) - st.geometry.paperMismatch * 0.4));
      largest = std::max(largest, std::abs(st.geometry.paperMismatch));
    }
    CHECK(worst < 1e-14);
    if (psi == 0.5) {
      CHECK(largest > 1e-3);
      CHECK(!std::isnan(motion.firstPaperMismatch().first));
    } else {
      CHECK(largest < 1e-14);
      CHECK(std::isnan(motion.firstPaperMismatch().first));
    }
  }
}

TEST_CASE("a timed trajectory sampled from the default task gives its torques", "[path][trajectory]") {
  const Parameters p = Parameters::defaults();
  const Task task = Task::defaultTask();
  const Trajectory tr(p, task);
  TrajectorySamples samples;
  for (int k = 0; k <= 400; ++k) {  // 20 Hz
    const double t = k * 0.05;
    const Configuration q = tr.kinematics(t).q;
    samples.t.push_back(t);
    samples.x.push_back(q(kXM));
    samples.y.push_back(q(kYM));
  }
  const TimedPath timed = timedPathFromSamples(samples);
  const TimedPathMotion motion(PathMotion(p, timed.path), timed.timing);
  double worst = 0.0, peak = 0.0;
  // Not at the two samples at rest: there the fit's speed is its
  // interpolation error (4e-8 m/s), not 0, and the exact-sign rolling
  // resistance N f = 0.0735 N m switches on.
  for (double t = 0.01; t < 19.995; t += 0.01) {
    const PathMotionState s = motion.evaluate(t);
    const WheelVector tau = inverseDynamics(p, s.q, s.qN_dot, s.qN_ddot);
    worst = std::max(worst, (tau - tr.torques(t)).cwiseAbs().maxCoeff());
    peak = std::max(peak, tr.torques(t).cwiseAbs().maxCoeff());
  }
  // Measured 7.3e-4 N m of 0.889 N m (the samples are 0.02 m apart at the cruising speed).
  INFO("max |dtau| " << worst << " N m of " << peak);
  CHECK(worst < 1e-3);
}

TEST_CASE("a timed trajectory: stops add no waypoint, bad samples are refused by index",
          "[path][trajectory]") {
  TrajectorySamples s;
  s.t = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0};
  s.x = {0.0, 0.5, 1.5, 1.5, 1.5, 2.5, 3.0, 3.2};
  s.y = {0.0, 0.0, 0.1, 0.1, 0.1, 0.3, 0.4, 0.4};
  const TimedPath timed = timedPathFromSamples(s);
  CHECK(timed.path.waypointCount() == 6);
  CHECK(timed.timing.evaluate(3.0).s == Approx(timed.path.waypointArcLength(2)).epsilon(1e-12));
  CHECK(timed.timing.evaluate(7.0).s == Approx(timed.path.length()).epsilon(1e-12));
  const auto index = [](const TrajectorySamples& in) {
    try {
      timedPathFromSamples(in);
      return -2L;
    } catch (const TrajectorySampleError& e) {
      return e.index();
    }
  };
  TrajectorySamples bad = s;
  bad.t[4] = bad.t[3];
  CHECK(index(bad) == 4);
  bad = s;
  bad.y[5] = std::nan("");
  CHECK(index(bad) == 5);
  bad = s;
  bad.phi = {0.0, 0.0, 0.1, 0.2, 0.2, 0.2, 0.2, 0.2};
  CHECK(index(bad) == 3);  // the beam turns during the stop
  bad = s;
  bad.x = std::vector<double>(8, 1.0);
  bad.y = std::vector<double>(8, 1.0);
  CHECK(index(bad) == -1);  // M never moves
  bad = s;
  bad.t.resize(1);
  bad.x.resize(1);
  bad.y.resize(1);
  CHECK(index(bad) == -1);
}
