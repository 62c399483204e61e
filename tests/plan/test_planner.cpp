// The planner (plan/planner.hpp): its motion run back through each model's
// own inverse dynamics meets every limit, with a limit active at every
// step; the durations converge as the grid is refined; a straight run
// matches the bang-bang solution in closed form; the plan lies within the
// controllable and reachable sets; bad limits are refused with a reason.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>

#include "coopdyn/coopdyn.hpp"
#include "coopdyn/pinned.hpp"
#include "coopdyn/plan/plan.hpp"
#include "support/tasks.hpp"

using namespace coopdyn;
using coopdyn_test::taskWith;

namespace {

plan::PlanLimits defaultLimits(bool friction) {
  plan::PlanLimits limits;
  limits.tau_max.setConstant(0.5);
  limits.wheel_speed_max = 8.0;
  if (friction) limits.mu = 0.05;
  return limits;
}

// The worst use of each limit over the plan (fraction of the limit), and the
// steps where no limit is active, evaluated at each gridpoint's (s, s_dot,
// s_ddot) by the model itself: q_N_dot and q_N_ddot from the path, then
// inverseDynamics() / torqueFamily() and forces() with their friction demand
// (the circle, not the planner's polygon).
struct Audit {
  double torque = 0.0, speed = 0.0, friction = 0.0;
  int inactive = 0, switches = 0, steps = 0;
};

struct Use {
  double torque = 0.0, speed = 0.0, friction = 0.0;
};

Use useAt(const PaperModel& model, const plan::WheelPathPoint& pt, double s_dot, double s_ddot,
          const plan::PlanLimits& limits) {
  const WheelVector qN_dot = pt.wheelSpeeds(s_dot);
  const WheelVector tau = model.at(pt.q, qN_dot).inverseDynamics(pt.wheelAccelerations(s_dot, s_ddot));
  return Use{tau.cwiseAbs().cwiseQuotient(limits.tau_max).maxCoeff(),
             qN_dot.cwiseAbs().maxCoeff() / limits.wheel_speed_max, 0.0};
}

Use useAt(const pinned::PinnedModel& model, const plan::WheelPathPoint& pt, double s_dot, double s_ddot,
          const plan::PlanLimits& limits) {
  const WheelVector qN_dot = pt.wheelSpeeds(s_dot), qN_ddot = pt.wheelAccelerations(s_dot, s_ddot);
  const pinned::PinnedState state = model.at(pt.q, qN_dot);
  const pinned::TorqueFamily family = state.torqueFamily(qN_ddot);
  const WheelVector tau = family.torques(0.0);
  const pinned::Forces f = state.forces(qN_ddot, 0.0);
  return Use{tau.cwiseAbs().cwiseQuotient(limits.tau_max).maxCoeff(),
             qN_dot.cwiseAbs().maxCoeff() / limits.wheel_speed_max, f.mu.maxCoeff() / limits.mu};
}

// Under collocation the limits hold at (s_i, s_dot_i, u_i); under
// interpolation also at (s_{i+1}, s_dot_{i+1}, u_i). At rest (s_dot = 0) the
// plan budgets the rolling resistance of the motion that starts, so the
// model is evaluated just after the start (s_dot = 1e-12 m/s).
template <typename Model, typename Geometry>
Audit audit(const Model& model, const Geometry& path, const plan::Plan& result,
            const plan::PlanLimits& limits, double speedScale = 1.0) {
  Audit a;
  // Friction counts as active on the polygon: demand >= mu cos(pi / n).
  const double polygon = std::cos(EIGEN_PI / limits.friction_facets);
  const double tol = 1e-9;
  const bool interpolation = result.discretization == plan::Discretization::kInterpolation;
  for (int i = 0; i + 1 < result.size(); ++i) {
    Use use[2];
    const int points = interpolation ? 2 : 1;
    for (int k = 0; k < points; ++k) {
      const plan::WheelPathPoint pt = path.at(result.s[i + k]);
      const double s_dot = std::max(speedScale * result.s_dot[i + k], 1e-12);
      use[k] = useAt(model, pt, s_dot, result.s_ddot[i], limits);
      a.torque = std::max(a.torque, use[k].torque);
      a.speed = std::max(a.speed, use[k].speed);
      a.friction = std::max(a.friction, use[k].friction);
    }
    bool torque = false, speed = false, friction = false;
    for (int k = 0; k < points; ++k) {
      torque = torque || use[k].torque >= 1.0 - tol;
      speed = speed || use[k].speed >= 1.0 - tol;
      friction = friction || use[k].friction >= polygon * (1.0 - tol);
    }
    ++a.steps;
    if (result.limit[i].kind == plan::LimitKind::kSwitch) {
      ++a.switches;
    } else if (!(torque || speed || friction)) {
      ++a.inactive;
    }
    // The planner's own label agrees with the model's evaluation.
    INFO("gridpoint " << i << ": " << plan::activeLimitName(result.limit[i]));
    switch (result.limit[i].kind) {
      case plan::LimitKind::kTorque:
        CHECK(torque);
        break;
      case plan::LimitKind::kWheelSpeed:
        CHECK(speed);
        break;
      case plan::LimitKind::kFriction:
        CHECK(friction);
        break;
      default:
        break;
    }
  }
  return a;
}

template <typename Model>
void checkPlanMeetsLimits(const Model& model, bool friction) {
  const plan::PlanLimits limits = defaultLimits(friction);
  for (const Formation formation : {Formation::kTandem, Formation::kAbreast}) {
    const plan::TaskPathGeometry path(model.parameters(), taskWith(formation));
    plan::PathPlanner<Model> planner(model, limits);
    for (const plan::Discretization d :
         {plan::Discretization::kCollocation, plan::Discretization::kInterpolation}) {
      const plan::Plan& result = planner.plan(path, 500, d);
      INFO(formationName(formation) << ", " << plan::discretizationName(d));
      const Audit a = audit(model, path, result, limits);
      CHECK(a.torque <= 1.0 + 1e-9);
      CHECK(a.speed <= 1.0 + 1e-9);
      CHECK(a.friction <= 1.0 + 1e-9);
      // Each limit that the plan uses is used fully somewhere.
      CHECK(std::max({a.torque, a.speed}) >= 1.0 - 1e-9);
      CHECK(a.inactive == 0);
      // A switch is one step where the speed ahead sets the acceleration.
      CHECK(a.switches <= a.steps / 50);
      for (int i = 0; i + 1 < result.size(); ++i) {
        if (result.limit[i].kind == plan::LimitKind::kSwitch) {
          CHECK(result.limit[i + 1].kind != plan::LimitKind::kSwitch);
        }
      }
      CHECK(result.s_dot.front() == 0.0);
      CHECK(result.s_dot.back() == 0.0);
      CHECK(result.limit.back().kind == plan::LimitKind::kEnd);
      // Negative control: 0.1 % faster breaks a limit.
      const Audit faster = audit(model, path, result, limits, 1.001);
      CHECK(std::max({faster.torque, faster.speed, faster.friction}) > 1.0 + 1e-6);
    }
  }
}

}  // namespace

TEST_CASE(
    "plan: the paper model's inverse dynamics along the plan meets every limit, one active at each step",
    "[plan][limits]") {
  checkPlanMeetsLimits(PaperModel(Parameters::defaults()), false);
}

TEST_CASE("plan: the pinned beam's torques and friction demand along the plan meet every limit",
          "[plan][limits]") {
  const pinned::PinnedModel model(Parameters::defaults());
  checkPlanMeetsLimits(model, true);
  // The friction limit binds somewhere on the default path at mu = 0.05.
  const plan::PlanLimits limits = defaultLimits(true);
  const plan::TaskPathGeometry path(model.parameters(), Task::defaultTask());
  plan::PathPlanner<pinned::PinnedModel> planner(model, limits);
  const plan::Plan& result = planner.plan(path, 500);
  int friction = 0;
  for (const plan::ActiveLimit& l : result.limit) friction += l.kind == plan::LimitKind::kFriction;
  CHECK(friction > 10);
}

TEST_CASE("plan: durations converge as the grid is refined", "[plan][convergence]") {
  const Parameters p = Parameters::defaults();
  const plan::TaskPathGeometry path(p, Task::defaultTask());
  const PaperModel paper(p);
  const pinned::PinnedModel pinnedModel(p);
  plan::PathPlanner<PaperModel> paperPlanner(paper, defaultLimits(false));
  plan::PathPlanner<pinned::PinnedModel> pinnedPlanner(pinnedModel, defaultLimits(true));
  for (const plan::Discretization d :
       {plan::Discretization::kCollocation, plan::Discretization::kInterpolation}) {
    double paperT[4], pinnedT[4];
    const int grids[4] = {250, 500, 1000, 2000};
    for (int k = 0; k < 4; ++k) {
      paperT[k] = paperPlanner.plan(path, grids[k], d).duration();
      pinnedT[k] = pinnedPlanner.plan(path, grids[k], d).duration();
      std::printf("plan convergence (%s): %4d gridpoints: paper %.6f s, pinned %.6f s\n",
                  plan::discretizationName(d), grids[k], paperT[k], pinnedT[k]);
    }
    for (const double* T : {paperT, pinnedT}) {
      // Each doubling at least halves the change (first order or better), and 2000 points are within 0.1 %.
      CHECK(std::abs(T[3] - T[2]) < 0.6 * std::abs(T[2] - T[1]));
      CHECK(std::abs(T[2] - T[1]) < 0.6 * std::abs(T[1] - T[0]));
      CHECK(std::abs(T[3] - T[2]) / T[3] < 1e-3);
    }
  }
}

TEST_CASE("plan: a straight run is the bang-bang motion in closed form", "[plan][analytic]") {
  // Straight, so b = 0 and a, c are constant: accelerate at u_a = min_ij (tau_max - c)/a until the
  // fastest wheel reaches its limit, cruise, brake at u_b = min_ij (tau_max + c)/a.
  const Parameters p = Parameters::defaults();
  Task task = Task::defaultTask();
  task.omega = VelocityProfile(0.0);
  const plan::TaskPathGeometry path(p, task);
  const PaperModel model(p);
  const plan::PlanLimits limits = defaultLimits(false);
  const plan::WheelPathPoint pt = path.at(1.0);
  const WheelVector a = model.at(pt.q, pt.dqN_ds).massMatrix() * pt.dqN_ds;  // M_N q_N'
  const WheelVector c = p.N.cwiseProduct(p.f);
  const double ua = ((limits.tau_max - c).cwiseQuotient(a)).minCoeff();
  const double ub = ((limits.tau_max + c).cwiseQuotient(a)).minCoeff();
  const double vmax = limits.wheel_speed_max / pt.dqN_ds.cwiseAbs().maxCoeff();
  const double L = path.length();
  const double sa = vmax * vmax / (2 * ua), sb = vmax * vmax / (2 * ub);
  REQUIRE(sa + sb < L);
  const double exact = vmax / ua + vmax / ub + (L - sa - sb) / vmax;
  plan::PathPlanner<PaperModel> planner(model, limits);
  double previous = std::numeric_limits<double>::infinity();
  for (const int n : {250, 1000, 4000}) {
    const double T = planner.plan(path, n).duration();
    const double error = std::abs(T - exact) / exact;
    INFO(n << " gridpoints: " << T << " s, exact " << exact << " s");
    CHECK(error < 2.0 / n);
    CHECK(error < previous);
    previous = error;
  }
}

TEST_CASE("plan: every speed lies in its controllable and reachable sets, and on the upper bound of both",
          "[plan][reachability]") {
  const pinned::PinnedModel model(Parameters::defaults());
  const plan::TaskPathGeometry path(model.parameters(), Task::defaultTask());
  plan::PathPlanner<pinned::PinnedModel> planner(model, defaultLimits(true));
  const plan::Plan& result = planner.plan(path, 400);
  const plan::StageGrid& grid = planner.stages();
  std::vector<plan::Interval> X(grid.size()), L(grid.size());
  std::vector<plan::LinearRow> rows(grid.rowsPerStage + 2);
  std::vector<plan::Line> lines(grid.rowsPerStage + 2);
  plan::feasibleSets(grid, X.data());
  REQUIRE(plan::reachableSets(grid, X.data(), L.data(), rows.data(), lines.data()) == -1);
  int onTop = 0;
  for (int i = 0; i < result.size(); ++i) {
    const double x = result.s_dot[i] * result.s_dot[i];
    const double tol = 1e-9 * (1.0 + x);
    CHECK(x <= result.controllable[i].hi + tol);
    CHECK(x >= result.controllable[i].lo - tol);
    CHECK(x <= L[i].hi + tol);
    CHECK(x >= L[i].lo - tol);
    CHECK(result.controllable[i].hi <= X[i].hi + tol);
    // The time-optimal profile is the upper boundary of K_i within L_i.
    onTop += std::abs(x - std::min(result.controllable[i].hi, L[i].hi)) <= 1e-9 * (1.0 + x);
  }
  CHECK(onTop == result.size());
}

TEST_CASE("plan: refuses limits that no motion meets, and bad limits", "[plan][errors]") {
  const Parameters p = Parameters::defaults();
  const plan::TaskPathGeometry path(p, Task::defaultTask());
  const PaperModel model(p);
  plan::PlanLimits limits = defaultLimits(false);
  // The rolling resistance N f = 0.0735 N m alone is above 0.05 N m.
  limits.tau_max.setConstant(0.05);
  plan::PathPlanner<PaperModel> planner(model, limits);
  CHECK_THROWS_WITH(planner.plan(path, 100), Catch::Contains("s = 0 m") && Catch::Contains("torque_11") &&
                                                 Catch::Contains("rolling resistance"));
  CHECK_THROWS_AS(planner.plan(path, 1), std::invalid_argument);
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    plan::PlanLimits l = defaultLimits(true);
    l.tau_max(2) = bad;
    CHECK_THROWS_WITH((plan::PathPlanner<PaperModel>(model, l)), Catch::Contains("tau_max (wheel 12)"));
    l = defaultLimits(true);
    l.wheel_speed_max = bad;
    CHECK_THROWS_WITH((plan::PathPlanner<PaperModel>(model, l)), Catch::Contains("wheel_speed_max"));
    l = defaultLimits(true);
    l.mu = bad;
    CHECK_THROWS_WITH((plan::PathPlanner<PaperModel>(model, l)), Catch::Contains("mu"));
  }
  plan::PlanLimits facets = defaultLimits(true);
  facets.friction_facets = 2;
  CHECK_THROWS_WITH((plan::PathPlanner<PaperModel>(model, facets)), Catch::Contains("friction_facets"));
}

TEST_CASE(
    "plan: a spline through the task path's points plans as the task path does; the pinned beam at 30 deg",
    "[plan][path]") {
  const Parameters p = Parameters::defaults();
  const plan::TaskPathGeometry task(p, Task::defaultTask());
  // Waypoints every 0.05 m along the task's path.
  const int n = 137;
  Eigen::Matrix2Xd waypoints(2, n);
  for (int k = 0; k < n; ++k) waypoints.col(k) = task.position(task.length() * k / (n - 1));
  const PathMotion tandem(p, SplinePath(waypoints));
  const plan::PathMotionGeometry spline(tandem);
  CHECK(spline.length() == Approx(task.length()).epsilon(1e-6));
  const PaperModel paper(p);
  plan::PathPlanner<PaperModel> planner(paper, defaultLimits(false));
  const double byTask = planner.plan(task, 1000).duration();
  const double bySpline = planner.plan(spline, 1000).duration();
  INFO("task path " << byTask << " s, spline " << bySpline << " s");
  CHECK(std::abs(bySpline - byTask) / byTask < 1e-3);
  const Audit a = audit(paper, spline, planner.result(), defaultLimits(false));
  CHECK(a.torque <= 1.0 + 1e-9);
  CHECK(a.speed <= 1.0 + 1e-9);
  CHECK(a.inactive == 0);
  // The pinned beam with the beam at 30 deg to the path: every limit met, one active at each step.
  const PathMotion angled(p, SplinePath(waypoints), BeamAngleProfile::constant(EIGEN_PI / 6));
  const plan::PathMotionGeometry angledPath(angled);
  CHECK_THROWS_WITH(angledPath.requirePaperModel(), Catch::Contains("give --model pinned"));
  const pinned::PinnedModel pinnedModel(p);
  plan::PathPlanner<pinned::PinnedModel> pinnedPlanner(pinnedModel, defaultLimits(true));
  const plan::Plan& result = pinnedPlanner.plan(angledPath, 500);
  const Audit b = audit(pinnedModel, angledPath, result, defaultLimits(true));
  CHECK(b.torque <= 1.0 + 1e-9);
  CHECK(b.speed <= 1.0 + 1e-9);
  CHECK(b.friction <= 1.0 + 1e-9);
  CHECK(b.inactive == 0);
  CHECK(b.switches <= b.steps / 50);
}
