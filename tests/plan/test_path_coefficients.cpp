// The planner's inputs: the task's path by arc length (plan/task_path.hpp)
// against the time-domain formation kinematics of the same task
// (task/formation_kinematics.hpp), and the path coefficients a, b, c
// (plan/path_coefficients.hpp) against the model evaluated at other speeds
// and accelerations than the three they are taken from.

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "coopdyn/coopdyn.hpp"
#include "coopdyn/pinned.hpp"
#include "coopdyn/plan/plan.hpp"
#include "coopdyn/slot.hpp"
#include "support/tasks.hpp"
#include "support/tolerance.hpp"

using namespace coopdyn;
using coopdyn_test::relativeError;
using coopdyn_test::taskWith;

namespace {

// The evaluation of ModelQuantities at (s_dot, s_ddot) along the path.
template <typename Model>
typename plan::ModelQuantities<Model>::Vector quantitiesAt(
    const Model& model, const plan::WheelPathPoint& pt, double s_dot, double s_ddot,
    const typename plan::ModelQuantities<Model>::Options& o) {
  return plan::ModelQuantities<Model>::evaluate(model, pt.q, pt.wheelSpeeds(s_dot),
                                                pt.wheelAccelerations(s_dot, s_ddot), o);
}

template <typename Model>
void checkAffine(const Model& model, const plan::TaskPathGeometry& path,
                 const typename plan::ModelQuantities<Model>::Options& options) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> speed(0.01, 2.0), acceleration(-3.0, 3.0), where(0.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {
    const plan::WheelPathPoint pt = path.at(where(rng) * path.length());
    const auto coefficients = plan::pathCoefficients(model, pt, options);
    const double s_dot = speed(rng), s_ddot = acceleration(rng);
    const auto direct = quantitiesAt(model, pt, s_dot, s_ddot, options);
    const double scale = 1.0 + direct.norm();
    worst = std::max(worst, (coefficients.evaluate(s_dot, s_ddot) - direct).norm() / scale);
  }
  CHECK(worst < 1e-13);
}

}  // namespace

TEST_CASE("task path by arc length: q_N' and q_N'' give the time-domain wheel speeds and accelerations",
          "[plan][path]") {
  const Parameters p = Parameters::defaults();
  for (const Formation formation : {Formation::kTandem, Formation::kAbreast}) {
    const Task task = taskWith(formation);
    const plan::TaskPathGeometry path(p, task);
    const FormationKinematics reference(p, formation, Path(task.v, task.omega, 0.0, 0.0, 0.0, task.duration));
    CHECK(path.length() == Approx(task.v.integral(task.duration)).epsilon(1e-15));
    double worstSpeed = 0.0, worstAcceleration = 0.0, worstPose = 0.0;
    for (double t = 0.05; t < 19.96; t += 0.1) {
      const FormationState r = reference.evaluate(t);
      const double s = task.v.integral(t), v = r.path.v.value, v_dot = r.path.v.rate;
      // t(s) inverts s(t) to rounding in s (near a stop, where v -> 0, t itself is ill-conditioned).
      CHECK(std::abs(task.v.integral(path.timeAt(s)) - s) <= 1e-14 * (1.0 + path.length()));
      if (v > 0.05) CHECK(path.timeAt(s) == Approx(t).epsilon(1e-12));
      const plan::WheelPathPoint pt = path.at(s);
      // q_N_dot = q_N' v, q_N_ddot = q_N' v_dot + q_N'' v^2 (the chain rule in time).
      worstSpeed = std::max(worstSpeed, relativeError(pt.wheelSpeeds(v), r.qN_dot, 1e-3));
      worstAcceleration =
          std::max(worstAcceleration, relativeError(pt.wheelAccelerations(v, v_dot), r.qN_ddot, 1e-3));
      for (const int i : {kPhi, kBeta1, kBeta2}) worstPose = std::max(worstPose, std::abs(pt.q(i) - r.q(i)));
      const Eigen::Vector2d xy = path.position(s);
      worstPose = std::max({worstPose, std::abs(xy(0) - r.q(kXM)), std::abs(xy(1) - r.q(kYM))});
    }
    INFO(formationName(formation));
    CHECK(worstSpeed < 1e-11);
    CHECK(worstAcceleration < 1e-9);
    CHECK(worstPose < 1e-12);
  }
}

TEST_CASE("task path: q_N'' is the derivative of q_N' (central differences)", "[plan][path]") {
  const Parameters p = Parameters::defaults();
  const plan::TaskPathGeometry path(p, Task::defaultTask());
  const double h = 1e-5;
  double worst = 0.0;
  for (double s = 0.1; s < path.length() - 0.1; s += 0.037) {
    const WheelVector fd = (path.at(s + h).dqN_ds - path.at(s - h).dqN_ds) / (2.0 * h);
    worst = std::max(worst, (fd - path.at(s).d2qN_ds2).cwiseAbs().maxCoeff());
  }
  CHECK(worst < 1e-6);
}

TEST_CASE("task path: refuses paths without an arc-length form", "[plan][path]") {
  const Parameters p = Parameters::defaults();
  Task reverse = Task::defaultTask();
  reverse.v = VelocityProfile(0.0);
  reverse.v.add(3.0, 0.4).add(3.0, -0.2).add(3.0, 0.0);
  reverse.duration = 9.0;
  CHECK_THROWS_WITH(plan::TaskPathGeometry(p, reverse), Catch::Contains("v < 0"));
  Task spin = Task::defaultTask();
  spin.formation = Formation::kAbreast;
  spin.omega = VelocityProfile(0.3);  // turning at rest at t = 0
  CHECK_THROWS_WITH(plan::TaskPathGeometry(p, spin), Catch::Contains("curvature omega / v is unbounded"));
}

TEST_CASE("path coefficients reproduce each model's quantities at any speed and acceleration",
          "[plan][coefficients]") {
  const Parameters p = Parameters::defaults();
  for (const Formation formation : {Formation::kTandem, Formation::kAbreast}) {
    INFO(formationName(formation));
    const plan::TaskPathGeometry path(p, taskWith(formation));
    const PaperModel paper(p);
    checkAffine(paper, path, plan::NoModelOptions{});
    const pinned::PinnedModel pinnedModel(p);
    checkAffine(pinnedModel, path, pinned::Allocation::zeroInternalForce());
    checkAffine(pinnedModel, path, pinned::Allocation::minimumTorque());
    checkAffine(pinnedModel, path, pinned::Allocation::prescribedInternalForce(3.0));
    const slot::SlotModel slotModel(p);
    checkAffine(slotModel, path, plan::NoModelOptions{});
  }
}

TEST_CASE("path coefficients: a = M_N q_N', c = the rolling resistance on a straight run",
          "[plan][coefficients]") {
  // Independent of inverseDynamics(): the mass matrix and the resistance law.
  const Parameters p = Parameters::defaults();
  const plan::TaskPathGeometry path(p, Task::defaultTask());
  const PaperModel model(p);
  for (const double s : {0.1, 0.3, 0.55}) {  // straight: the first turn starts at s = 0.6 m (t = 3 s)
    const plan::WheelPathPoint pt = path.at(s);
    const auto k = plan::pathCoefficients(model, pt, plan::NoModelOptions{});
    const WheelVector a = model.at(pt.q, pt.dqN_ds).massMatrix() * pt.dqN_ds;
    CHECK(relativeError(k.a, a) < 1e-14);
    WheelVector resistance;
    for (int i = 0; i < kNumWheels; ++i) resistance(i) = p.N(i) * p.f(i) * (pt.dqN_ds(i) > 0 ? 1.0 : -1.0);
    CHECK(relativeError(k.c, resistance) < 1e-14);
  }
}
