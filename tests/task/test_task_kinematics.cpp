// Profiles, the path of M and the formations' inverse kinematics, each
// checked against an independent computation: finite differences, a
// closed-form circular arc, a fine Simpson quadrature, the model's own
// q_dot = D(q) q_N_dot, and the geometry of the attachment points.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "coopdyn/coopdyn.hpp"
// After Eigen/Core (from coopdyn.hpp): the AutoDiff module needs it first.
#include <unsupported/Eigen/AutoDiff>

#include "support/random_model.hpp"
#include "support/tolerance.hpp"
#include "support/test_scalars.hpp"

using namespace coopdyn;
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

// Every member of the task templates compiles for float and an autodiff scalar.
template class coopdyn::VelocityProfileT<float>;
template class coopdyn::PathT<float>;
template class coopdyn::FormationKinematicsT<float>;
template class coopdyn::TrajectoryT<float>;
template struct coopdyn::TaskT<float>;
template class coopdyn::VelocityProfileT<AD>;
template class coopdyn::PathT<AD>;
template class coopdyn::FormationKinematicsT<AD>;
template class coopdyn::TrajectoryT<AD>;
template struct coopdyn::TaskT<AD>;

namespace {

// A random C2 profile: up to 12 segments of 0.2 s to 3 s, targets in [-1, 1].
template <typename Scalar>
VelocityProfileT<Scalar> randomProfile(std::mt19937& rng) {
  std::uniform_real_distribution<double> dur(0.2, 3.0), val(-1.0, 1.0);
  std::uniform_int_distribution<int> count(1, 12), hold(0, 3);
  VelocityProfileT<Scalar> profile(Scalar(val(rng)));
  const int n = count(rng);
  for (int k = 0; k < n; ++k) {
    if (hold(rng) == 0) {
      profile.hold(Scalar(dur(rng)));
    } else {
      // One draw per statement: the order in which a call's arguments are
      // evaluated is unspecified (GCC and Clang differ), and the samples
      // must not depend on the compiler.
      const double target = val(rng);
      const double duration = dur(rng);
      profile.add(Scalar(duration), Scalar(target));
    }
  }
  return profile;
}

template <typename Scalar>
double maxAbs(const std::vector<Scalar>& xs) {
  double m = 0;
  for (const Scalar& x : xs) m = std::max(m, std::abs(static_cast<double>(x)));
  return m;
}

Task circleTask(Formation f, double v, double w, double T) {
  Task task;
  task.v = VelocityProfile(v);
  task.v.hold(T / 3).hold(T / 3).hold(T / 3);  // breakpoints inside the run
  task.omega = VelocityProfile(w);
  task.omega.hold(T / 2);
  task.formation = f;
  task.x0 = 1.25;
  task.y0 = -0.5;
  task.theta0 = 0.3;
  task.duration = T;
  return task;
}

// A varied task for either formation: start, turn both ways with the speed
// changing during the turns, reverse (abreast: also turn on the spot).
Task variedTask(Formation f) {
  Task task;
  task.formation = f;
  task.v = VelocityProfile(0.0);
  task.omega = VelocityProfile(0.0);
  task.v.add(2.0, 0.5).add(3.0, 0.2).add(2.0, 0.6).add(3.0, 0.0);
  task.omega.hold(2.0).add(1.5, 0.6).add(2.0, -0.4).add(1.5, 0.0).hold(3.0);
  if (f == Formation::kAbreast) {
    task.v.hold(1.0).add(2.0, -0.3).add(2.0, 0.0);
    task.omega.add(1.0, 0.8).add(2.0, -0.5).add(2.0, 0.0);  // turning on the spot when v = 0
  } else {
    task.v.hold(1.0).add(2.0, -0.3).hold(1.0).add(1.0, 0.0);  // reverse, turning while v < 0
    task.omega.hold(1.5).add(1.0, 0.3).add(1.0, 0.0).hold(1.5);
  }
  task.theta0 = -0.4;
  task.duration = 15.5;
  return task;
}

}  // namespace

// ------------------------------------------------------------------ profiles

TEMPLATE_TEST_CASE("smoothstep has zero first and second derivatives at both ends and integral 1/2",
                   "[profile]", COOPDYN_TEST_FLOATS) {
  const ProfileSampleT<TestType> s0 = smoothstep(TestType(0)), s1 = smoothstep(TestType(1));
  CHECK(s0.value == TestType(0));
  CHECK(s1.value == TestType(1));
  CHECK(s0.rate == TestType(0));
  CHECK(s1.rate == TestType(0));
  CHECK(s0.accel == TestType(0));
  CHECK(s1.accel == TestType(0));
  CHECK(std::abs(double(smoothstepIntegral(TestType(1))) - 0.5) < 1e-7);
}

TEMPLATE_TEST_CASE("a profile is continuous with its first two derivatives at every junction", "[profile]",
                   COOPDYN_TEST_FLOATS) {
  std::mt19937 rng(coopdyn_test::kSeed);
  const double eps = std::is_same_v<TestType, double> ? 1e-7 : 1e-3;
  const double tol = std::is_same_v<TestType, double> ? 1e-5 : 5e-2;
  for (int trial = 0; trial < 200; ++trial) {
    const VelocityProfileT<TestType> p = randomProfile<TestType>(rng);
    for (int k = 0; k <= p.size(); ++k) {
      const double tk = k < p.size() ? double(p.segmentStart(k)) : double(p.duration());
      const ProfileSampleT<TestType> a = p.evaluate(TestType(tk - eps)), b = p.evaluate(TestType(tk + eps));
      // Jerk is bounded by 60 |delta| / T^3 <= 60 * 2 / 0.008, so a C2 profile moves accel by <= 2 eps 1.5e4.
      CHECK(std::abs(double(a.value - b.value)) < tol);
      CHECK(std::abs(double(a.rate - b.rate)) < tol);
      CHECK(std::abs(double(a.accel - b.accel)) < 2 * eps * 1.5e4 + tol);
      const ProfileSampleT<TestType> at = p.evaluate(TestType(tk));
      CHECK(double(at.rate) == 0.0);
      CHECK(double(at.accel) == 0.0);
    }
  }
}

TEMPLATE_TEST_CASE("profile derivatives match central differences", "[profile]", COOPDYN_TEST_FLOATS) {
  std::mt19937 rng(coopdyn_test::kSeed + 1);
  const double h = std::is_same_v<TestType, double> ? 1e-5 : 2e-3;
  const double tol = coopdyn_test::Tolerance<TestType>::derivative;
  for (int trial = 0; trial < 200; ++trial) {
    const VelocityProfileT<TestType> p = randomProfile<TestType>(rng);
    // Scale of the derivatives: the largest |change| / T and |change| / T^2 of a segment.
    double rateScale = 0, accelScale = 0;
    for (int k = 0; k < p.size(); ++k) {
      const double from = k == 0 ? double(p.initialValue()) : double(p.segment(k - 1).target);
      const double T = double(p.segment(k).duration), d = std::abs(double(p.segment(k).target) - from);
      rateScale = std::max(rateScale, d / T);
      accelScale = std::max(accelScale, d / (T * T));
    }
    // The profile is C2 and its third derivative jumps at the junctions
    // (t = 0 and each segment's end), where the central difference of the
    // rate is first-order accurate only: those stencils are skipped.
    std::vector<double> junctions{0.0};
    for (int k = 0; k < p.size(); ++k) junctions.push_back(junctions.back() + double(p.segment(k).duration));
    std::uniform_real_distribution<double> tt(-0.5, double(p.duration()) + 0.5);
    for (int i = 0; i < 20; ++i) {
      const double t = tt(rng);
      const bool straddles = std::any_of(junctions.begin(), junctions.end(),
                                         [&](double j) { return std::abs(t - j) <= 1.5 * h; });
      if (straddles) continue;
      const ProfileSampleT<TestType> s = p.evaluate(TestType(t));
      const ProfileSampleT<TestType> a = p.evaluate(TestType(t - h)), b = p.evaluate(TestType(t + h));
      const double fdRate = (double(b.value) - double(a.value)) / (2 * h);
      const double fdAccel = (double(b.rate) - double(a.rate)) / (2 * h);
      CHECK(std::abs(fdRate - double(s.rate)) < tol * (1e-3 + rateScale));
      CHECK(std::abs(fdAccel - double(s.accel)) < tol * (1e-3 + accelScale));
    }
  }
}

TEST_CASE("a profile's closed-form integral equals a fine Simpson quadrature of its value", "[profile]") {
  std::mt19937 rng(coopdyn_test::kSeed + 2);
  for (int trial = 0; trial < 50; ++trial) {
    const VelocityProfile p = randomProfile<double>(rng);
    const double T = p.duration() + 1.0;
    const int n = 20000;  // Simpson with h = T / n; the integrand is only C2 at junctions: error ~ h^3
    const double h = T / n;
    double sum = p.evaluate(0.0).value + p.evaluate(T).value;
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * p.evaluate(i * h).value;
    CHECK(std::abs(sum * h / 3 - p.integral(T)) < 1e-9);
    CHECK(std::abs(p.integral(-0.5) - (-0.5 * p.initialValue())) < 1e-15);
  }
}

TEST_CASE("a profile rejects non-positive durations, non-finite targets and too many segments", "[profile]") {
  VelocityProfile p(0.0);
  CHECK_THROWS_AS(p.add(0.0, 1.0), TrajectoryError);
  CHECK_THROWS_AS(p.add(-1.0, 1.0), TrajectoryError);
  CHECK_THROWS_AS(p.add(1.0, std::nan("")), TrajectoryError);
  CHECK_THROWS_AS(p.add(std::numeric_limits<double>::infinity(), 1.0), TrajectoryError);
  for (int k = 0; k < kMaxProfileSegments; ++k) p.hold(1.0);
  CHECK_THROWS_AS(p.hold(1.0), TrajectoryError);
  CHECK_THROWS_AS(VelocityProfile(std::nan("")).validate(), TrajectoryError);
}

// ---------------------------------------------------------------------- path

TEMPLATE_TEST_CASE("constant speed and turn rate give an exact circular arc", "[path]", COOPDYN_TEST_FLOATS) {
  const double v = 0.4, w = 0.3, x0 = 1.25, y0 = -0.5, th0 = 0.3;
  VelocityProfileT<TestType> vp{TestType(v)}, wp{TestType(w)};
  vp.hold(TestType(7)).hold(TestType(6));
  wp.hold(TestType(10));
  const PathT<TestType> path(vp, wp, TestType(x0), TestType(y0), TestType(th0));
  const double tol = std::is_same_v<TestType, double> ? 1e-12 : 2e-5;  // m, on a 1.3 m radius
  double worst = 0;
  for (int i = 0; i <= 400; ++i) {
    const double t = 0.05 * i;
    const Eigen::Matrix<TestType, 2, 1> xy = path.position(TestType(t));
    const double R = v / w;
    const double xe = x0 + R * (std::sin(th0 + w * t) - std::sin(th0));
    const double ye = y0 - R * (std::cos(th0 + w * t) - std::cos(th0));
    worst = std::max({worst, std::abs(double(xy(0)) - xe), std::abs(double(xy(1)) - ye)});
    CHECK(std::abs(double(path.heading(TestType(t))) - (th0 + w * t)) < tol);
  }
  CHECK(worst < tol);
}

TEST_CASE("a straight run's position is the closed-form integral of the speed", "[path]") {
  const Task task = Task::defaultTask();
  const double th0 = 0.7;
  const Path path(task.v, VelocityProfile(0.0), 0.0, 0.0, th0);
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.1 * i;
    const Eigen::Vector2d xy = path.position(t);
    CHECK(std::abs(xy(0) - std::cos(th0) * task.v.integral(t)) < 1e-13);
    CHECK(std::abs(xy(1) - std::sin(th0) * task.v.integral(t)) < 1e-13);
  }
}

TEST_CASE("two quadrature resolutions agree to 1e-10 m over the default task", "[path]") {
  const Task task = Task::defaultTask();
  const Path coarse(task.v, task.omega, 0.0, 0.0, 0.0, 20.0);       // knots at most 0.05 s apart
  const Path fine(task.v, task.omega, 0.0, 0.0, 0.0, 20.0, 0.002);  // knots at most 0.002 s apart
  double worst = 0;
  for (int i = 0; i <= 20000; i += 7) {
    const double t = 1e-3 * i;
    worst = std::max(worst, (coarse.position(t) - fine.position(t)).cwiseAbs().maxCoeff());
  }
  CHECK(worst < 1e-10);
  // The path's velocity is (v cos theta, v sin theta): central differences of the position.
  for (double t = 0.05; t < 20.0; t += 0.37) {
    const double h = 1e-4;
    const Eigen::Vector2d d = (coarse.position(t + h) - coarse.position(t - h)) / (2 * h);
    const double v = task.v.evaluate(t).value, th = coarse.heading(t);
    CHECK(std::abs(d(0) - v * std::cos(th)) < 1e-8);
    CHECK(std::abs(d(1) - v * std::sin(th)) < 1e-8);
  }
}

// ---------------------------------------------------------------- formations

TEST_CASE("the default task: 20 s from rest to 0.4 m/s, left then right by 90 degrees, back to rest",
          "[task]") {
  const Task task = Task::defaultTask();
  CHECK(task.duration == 20.0);
  CHECK(task.formation == Formation::kTandem);
  const Trajectory tr(Parameters::defaults(), task);
  const FormationState s0 = tr.kinematics(0.0), sEnd = tr.kinematics(20.0);
  CHECK(s0.qN_dot.norm() == 0.0);
  CHECK(sEnd.qN_dot.norm() == 0.0);
  CHECK(sEnd.qN_ddot.norm() == 0.0);
  CHECK(std::abs(tr.path().heading(9.5) - M_PI / 2) < 1e-14);
  CHECK(std::abs(tr.path().heading(20.0)) < 1e-14);
  double vmax = 0;
  for (double t = 0; t <= 20.0; t += 0.01) vmax = std::max(vmax, task.v.evaluate(t).value);
  CHECK(vmax == Approx(0.4).epsilon(1e-12));
}

TEST_CASE("the formations' nine coordinates obey q_dot = D(q) q_N_dot of the model", "[formation]") {
  const Parameters p = Parameters::defaults();
  for (const Formation f : {Formation::kTandem, Formation::kAbreast}) {
    for (const Task& task : {Task::defaultTask(), variedTask(f), circleTask(f, 0.4, 0.3, 12.0)}) {
      Task t2 = task;
      t2.formation = f;
      const Trajectory tr(p, t2);
      const double h = 1e-5;
      for (double t = 0.013; t < t2.duration; t += 0.097) {
        const FormationState s = tr.kinematics(t);
        const Configuration fd = (tr.kinematics(t + h).q - tr.kinematics(t - h).q) / (2 * h);
        const Configuration model = generalizedVelocity(p, s.q, s.qN_dot);
        INFO(formationName(f) << " t = " << t);
        CHECK((fd - model).cwiseAbs().maxCoeff() < 1e-7 * (1.0 + model.cwiseAbs().maxCoeff()));
        const WheelVector fdAcc = (tr.kinematics(t + h).qN_dot - tr.kinematics(t - h).qN_dot) / (2 * h);
        CHECK((fdAcc - s.qN_ddot).cwiseAbs().maxCoeff() < 1e-6 * (1.0 + s.qN_ddot.cwiseAbs().maxCoeff()));
        CHECK(constraintResidual(p, s.q, fd).cwiseAbs().maxCoeff() < 1e-7);
      }
    }
  }
}

TEST_CASE("the model's invariants hold along the formations' trajectories", "[formation]") {
  const Parameters p = Parameters::defaults();
  for (const Formation f : {Formation::kTandem, Formation::kAbreast}) {
    const Trajectory tr(p, variedTask(f));
    const Configuration q0 = tr.kinematics(0.0).q;
    const auto inv = [&](const Configuration& q) {
      return Eigen::Vector3d(q(kPhi) - (q(kBeta1) + q(kBeta2)) / 2,
                             q(kBeta1) - p.r * (q(kAlpha11) - q(kAlpha21)) / (2 * p.l1),
                             q(kBeta2) - p.r * (q(kAlpha12) - q(kAlpha22)) / (2 * p.l1));
    };
    for (double t = 0; t <= 15.5; t += 0.05) {
      CHECK((inv(tr.kinematics(t).q) - inv(q0)).cwiseAbs().maxCoeff() < 1e-12);
    }
  }
}

TEST_CASE("the rigid-beam residual vanishes for the tandem and abreast formations", "[formation]") {
  coopdyn_test::RandomModel rnd;
  for (int trial = 0; trial < 20; ++trial) {
    const Parameters p = trial == 0 ? Parameters::defaults() : rnd.parameters();
    for (const Formation f : {Formation::kTandem, Formation::kAbreast}) {
      const Trajectory tr(p, variedTask(f));
      double worst = 0;
      for (double t = 0; t <= 15.5; t += 0.01) {
        const TrajectoryPoint pt = tr.evaluate(t);
        worst = std::max(worst, pt.rigidBeam.cwiseAbs().maxCoeff());
        REQUIRE(pt.state.q.allFinite());
        REQUIRE(pt.tau.allFinite());
      }
      CHECK(worst < 1e-14);
    }
  }
}

TEST_CASE("the rigid-beam residual equals the slip and stretch of the attachment points", "[formation]") {
  // Independent: A_j(q) from the geometry, moved along q + s q_dot and differentiated numerically.
  coopdyn_test::RandomModel rnd;
  int nonzero = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Parameters p = rnd.parameters();
    const Configuration q = rnd.configuration();
    Configuration qd;
    for (int i = 0; i < 9; ++i) qd(i) = rnd.uniform(-2.0, 2.0);  // any q_dot, not only D q_N_dot
    const auto e = [](double a) { return Eigen::Vector2d(std::cos(a), std::sin(a)); };
    const auto n = [](double a) { return Eigen::Vector2d(-std::sin(a), std::cos(a)); };
    const auto A = [&](const Configuration& x, int j) {
      const Eigen::Vector2d M(x(kXM), x(kYM));
      return Eigen::Vector2d(M + (j == 1 ? 0.5 : -0.5) * p.l * e(x(kPhi)));
    };
    const double h = 1e-6;
    const double v1 = p.r * (qd(kAlpha11) + qd(kAlpha21)) / 2, v2 = p.r * (qd(kAlpha12) + qd(kAlpha22)) / 2;
    const Eigen::Vector2d A1d = (A(q + h * qd, 1) - A(q - h * qd, 1)) / (2 * h);
    const Eigen::Vector2d A2d = (A(q + h * qd, 2) - A(q - h * qd, 2)) / (2 * h);
    const auto gap = [&](double s) {
      return (A(q, 1) + s * v1 * e(q(kBeta1)) - A(q, 2) - s * v2 * e(q(kBeta2))).norm();
    };
    const Eigen::Matrix<double, 5, 1> ref =
        (Eigen::Matrix<double, 5, 1>() << n(q(kBeta1)).dot(A1d), n(q(kBeta2)).dot(A2d),
         e(q(kBeta1)).dot(A1d) - v1, e(q(kBeta2)).dot(A2d) - v2, (gap(h) - gap(-h)) / (2 * h))
            .finished();
    const Eigen::Matrix<double, 5, 1> res = rigidBeamResidual(p, q, qd);
    CHECK((res - ref).cwiseAbs().maxCoeff() < 1e-7);
    if (res.cwiseAbs().maxCoeff() > 1e-3) ++nonzero;
  }
  CHECK(nonzero > 190);  // random motions are far from rigid-beam kinematics
}

TEST_CASE("the tandem steering angle is atan(l omega / 2 v) and the robots' speed v / cos(delta)",
          "[formation]") {
  const Parameters p = Parameters::defaults();
  const Trajectory tr(p, Task::defaultTask());
  for (double t = 3.5; t < 16.0; t += 0.25) {
    const FormationState s = tr.kinematics(t);
    const double v = s.path.v.value, w = s.path.omega.value;
    const double delta = std::atan(p.l * w / (2 * v));
    CHECK(std::abs(s.q(kBeta1) - s.q(kPhi) - delta) < 1e-14);
    CHECK(std::abs(s.q(kPhi) - s.q(kBeta2) - delta) < 1e-14);
    const WheelVector nu = robotVelocities(p, s.qN_dot);
    CHECK(std::abs(nu(0) - v / std::cos(delta)) < 1e-14);
    CHECK(std::abs(nu(2) - v / std::cos(delta)) < 1e-14);
  }
}

TEST_CASE("a tandem formation cannot turn where v = 0: TrajectoryError, never NaN", "[formation]") {
  const Parameters p = Parameters::defaults();
  Task spin;
  spin.v = VelocityProfile(0.0);
  spin.v.hold(5.0);
  spin.omega = VelocityProfile(0.0);
  spin.omega.add(2.0, 0.5).add(3.0, 0.0);
  spin.duration = 5.0;
  spin.formation = Formation::kTandem;
  CHECK_THROWS_AS(Trajectory(p, spin), TrajectoryError);
  spin.formation = Formation::kAbreast;  // the abreast formation can
  const Trajectory ok(p, spin);
  CHECK(ok.evaluate(2.0).tau.allFinite());
  CHECK(ok.evaluate(2.0).rigidBeam.cwiseAbs().maxCoeff() < 1e-15);

  Task cross;  // v passes through zero while turning: the steering angle would reach 90 degrees
  cross.v = VelocityProfile(0.4);
  cross.v.add(4.0, -0.4);
  cross.omega = VelocityProfile(0.2);
  cross.omega.hold(4.0);
  cross.duration = 4.0;
  CHECK_THROWS_AS(Trajectory(p, cross), TrajectoryError);
  cross.duration = 1.5;  // only the part of the profiles the run reaches counts: v > 0 until 2 s
  CHECK_NOTHROW(Trajectory(p, cross));
  // Starting to turn at the instant the formation starts to move is also ruled out.
  Task start;
  start.v = VelocityProfile(0.0);
  start.v.add(2.0, 0.4);
  start.omega = VelocityProfile(0.0);
  start.omega.add(2.0, 0.4);
  start.duration = 2.0;
  CHECK_THROWS_AS(Trajectory(p, start), TrajectoryError);
}

TEST_CASE("bad task descriptions are rejected with TrajectoryError", "[task]") {
  const Parameters p = Parameters::defaults();
  Task t = Task::defaultTask();
  t.duration = 0.0;
  CHECK_THROWS_AS(Trajectory(p, t), TrajectoryError);
  t.duration = -1.0;
  CHECK_THROWS_AS(Trajectory(p, t), TrajectoryError);
  t = Task::defaultTask();
  t.x0 = std::nan("");
  CHECK_THROWS_AS(Trajectory(p, t), TrajectoryError);
  const Trajectory ok(p, Task::defaultTask());
  CHECK_THROWS_AS(ok.sampleCount(0.0), TrajectoryError);
  CHECK_THROWS_AS(ok.sampleCount(-10.0), TrajectoryError);
  CHECK(ok.sampleCount(1000.0) == 20001);
  CHECK(ok.sampleCount(3.0) == 61);
  CHECK_THROWS_AS(parseFormation("sideways"), TrajectoryError);
  Parameters bad = p;
  bad.l = -1.0;
  CHECK_THROWS_AS(Trajectory(bad, Task::defaultTask()), ParameterError);
}

TEST_CASE("autodiff in time of q(t) and q_N_dot(t) gives D(q) q_N_dot and q_N_ddot", "[formation]") {
  const Parameters p = Parameters::defaults();
  for (const Formation f : {Formation::kTandem, Formation::kAbreast}) {
    const TrajectoryT<AD> tr(p.cast<AD>(), variedTask(f).cast<AD>());
    for (double t = 0.0; t <= 15.5; t += 0.0625) {  // hits knots and breakpoints exactly
      const FormationStateT<AD> s = tr.kinematics(AD(t, Eigen::Matrix<double, 1, 1>(1.0)));
      Configuration q, dq;
      WheelVector qd, dqd, qdd;
      for (int i = 0; i < 9; ++i) {
        q(i) = s.q(i).value();
        dq(i) = s.q(i).derivatives()(0);
      }
      for (int i = 0; i < 4; ++i) {
        qd(i) = s.qN_dot(i).value();
        dqd(i) = s.qN_dot(i).derivatives()(0);
        qdd(i) = s.qN_ddot(i).value();
      }
      INFO(formationName(f) << " t = " << t);
      CHECK((dq - generalizedVelocity(p, q, qd)).cwiseAbs().maxCoeff() < 1e-12);
      CHECK((dqd - qdd).cwiseAbs().maxCoeff() < 1e-12 * (1.0 + qdd.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("wheel angles and M's position are the integrals of their rates (independent Simpson rule)",
          "[formation]") {
  const Parameters p = Parameters::defaults();
  for (const Formation f : {Formation::kTandem, Formation::kAbreast}) {
    Task task = variedTask(f);
    const Trajectory tr(p, task);
    // Simpson on 1 ms slices of the model's q_dot = D(q) q_N_dot, accumulated from q(0).
    Configuration integral = tr.kinematics(0.0).q;
    double worst = 0;
    const double h = 1e-3;
    const auto rate = [&](double t) {
      const FormationState s = tr.kinematics(t);
      return Configuration(generalizedVelocity(p, s.q, s.qN_dot));
    };
    Configuration fa = rate(0.0);
    for (int k = 0; k < 15500; ++k) {
      const double a = k * h;
      const Configuration fb = rate(a + h);
      integral += h / 6 * (fa + 4 * rate(a + h / 2) + fb);
      fa = fb;
      const Configuration q = tr.kinematics(a + h).q;
      // x_M, y_M, wheel angles: the quadratures; phi, beta: closed forms.
      worst = std::max(worst, (integral - q).cwiseAbs().maxCoeff());
    }
    INFO(formationName(f));
    CHECK(worst < 1e-10);
  }
}
