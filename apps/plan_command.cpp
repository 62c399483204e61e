// `coopdyn plan`: the fastest rest-to-rest motion along M's path (TOPP-RA,
// coopdyn/plan/plan.hpp, docs/planning.md). The path and the formation are
// the task's (the velocity-profile options give the path; the planner keeps
// it and chooses the speed); the limits are the wheels' torque and speed
// and, for the pinned beam and the pin and slot, the friction available.
// Writes one CSV row per gridpoint: t, s, s_dot, s_ddot, x, y, phi and the
// limit active there, and prints the duration, which limit binds where and
// (along --path) the inverse command that follows it. With --coefficients FILE
// it also writes the path coefficients a(s), b(s), c(s) of every limited
// quantity (what tests/python/test_plan_toppra.py gives toppra).

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cli_options.hpp"
#include "commands.hpp"
#include "coopdyn/models/model_options.hpp"
#include "coopdyn/pinned.hpp"
#include "coopdyn/plan/plan.hpp"
#include "coopdyn/plan/slot_quantities.hpp"
#include "coopdyn/simulation/forward_simulation.hpp"
#include "csv_writer.hpp"
#include "motion_options.hpp"

namespace coopdyn::cli {

namespace {

// The registered models with the planner's quantities (plan::ModelQuantities):
// every one (the pin and slot's d is the beam's length on a path, plan/slot_quantities.hpp).
const std::vector<std::string> kPlanModels = {"paper", "pinned", "slot"};

struct PlanOptions {
  ParameterOptions params;
  TaskOptions task;
  ConfigFileOptions config;
  OptionList own;
  MotionOptions motion;
  OutputOptions output;
  std::string model = "paper";  // a registered model the planner has quantities for (kPlanModels)
  std::vector<double> tau_max;
  double wheel_speed_max = 0.0;
  double mu = 0.0;
  long friction_facets = 32;
  long grid = 1000;
  std::string discretization = "collocation";
  std::string allocation;
  std::string coefficients;
  CLI::Option* muOption = nullptr;
  CLI::Option* facetsOption = nullptr;
  CLI::Option* allocationOption = nullptr;
  CLI::Option* trajectoryOption = nullptr;
  std::string followArguments;  // the path, beam and model options that follow the plan (with --path)
};

/// The number a CSV holds for each limit kind (active_limit): 0 none, 1
/// torque, 2 wheel speed, 3 friction, 4 switch, 5 end.
double limitCode(plan::LimitKind kind) { return static_cast<double>(static_cast<int>(kind)); }

/// The wheel as a number (11, 21, 12, 22), 0 for none.
double wheelCode(int wheel) { return wheel < 0 ? 0.0 : std::stod(kWheelNames[wheel]); }

plan::PlanLimits resolveLimits(const PlanOptions& o, bool groundForces) {
  plan::PlanLimits limits;
  if (o.tau_max.size() != 1 && o.tau_max.size() != kNumWheels) {
    throw ParameterError("tau_max", "takes one value (every wheel) or four (wheels 11, 21, 12, 22), not " +
                                        std::to_string(o.tau_max.size()));
  }
  for (int i = 0; i < kNumWheels; ++i) {
    const double tau = o.tau_max[o.tau_max.size() == 1 ? 0 : i];
    if (!isFinitePositive(tau)) {
      throw ParameterError(std::string("tau_max (wheel ") + kWheelNames[i] + ")",
                           mustBeFinitePositive(tau, "(N m)"));
    }
    limits.tau_max(i) = tau;
  }
  if (!isFinitePositive(o.wheel_speed_max)) {
    throw ParameterError("wheel_speed_max", mustBeFinitePositive(o.wheel_speed_max, "(rad/s)"));
  }
  limits.wheel_speed_max = o.wheel_speed_max;
  if (o.muOption->count() > 0) {
    if (!groundForces) {
      throw ParameterError("mu",
                           "limits the ground forces, which the paper's model does not resolve: give --model "
                           "pinned or slot");
    }
    if (!isFinitePositive(o.mu))
      throw ParameterError("mu", mustBeFinitePositive(o.mu, "(the friction coefficient)"));
    limits.mu = o.mu;
  }
  if (o.friction_facets < 3 || o.friction_facets > plan::kMaxFrictionFacets) {
    throw ParameterError("friction_facets", "= " + std::to_string(o.friction_facets) + " must be in [3, " +
                                                std::to_string(plan::kMaxFrictionFacets) + "]");
  }
  limits.friction_facets = static_cast<int>(o.friction_facets);
  return limits;
}

/// "s = [a, b] m  t = [a, b] s  name" for each run of steps with the same
/// limit and wheel; a switch step (the speed ahead sets its acceleration)
/// belongs to the run after it.
void printBindingLimits(const plan::Plan& result) {
  const int n = result.size();
  std::vector<plan::ActiveLimit> label(result.limit.begin(), result.limit.end());
  for (int i = n - 2; i >= 0; --i) {
    if (label[i].kind == plan::LimitKind::kSwitch) label[i] = label[i + 1];
  }
  int start = 0;
  for (int i = 1; i < n; ++i) {
    if (i + 1 < n && label[i].kind == label[start].kind && label[i].wheel == label[start].wheel) continue;
    // Steps start .. i - 1, from s_start to s_i.
    std::printf("  s = [%.4f, %.4f] m  t = [%.4f, %.4f] s  %s\n", result.s[start], result.s[i],
                result.t[start], result.t[i], plan::activeLimitName(label[start]).c_str());
    start = i;
  }
}

template <typename Model>
void writeCoefficients(const std::string& path, const plan::PathPlanner<Model>& planner) {
  using Quantities = plan::ModelQuantities<Model>;
  std::vector<std::string> names;
  for (const char* w : kWheelNames) names.push_back(std::string("tau_") + w);
  if constexpr (Quantities::kHasGroundForces) {
    for (const char* w : kWheelNames) names.push_back(std::string("Fx_") + w);
    for (const char* w : kWheelNames) names.push_back(std::string("Fy_") + w);
  }
  std::vector<std::string> columns = {"s", "wheel_rate"};
  for (const char* k : {"a_", "b_", "c_"})
    for (const std::string& n : names) columns.push_back(k + n);
  CsvWriter csv(path, columns);
  const plan::StageGrid& grid = planner.stages();
  for (int i = 0; i < grid.size(); ++i) {
    const auto& c = planner.coefficients()[i];
    csv.add(grid.s[i]);
    csv.add(c.wheel_rate);
    for (const auto* v : {&c.a, &c.b, &c.c})
      for (int k = 0; k < Quantities::kSize; ++k) csv.add((*v)(k));
    csv.endRow();
  }
  csv.commit();
}

template <typename Model, typename Geometry>
void runPlanner(PlanOptions& o, const Model& model, const Geometry& path, const std::string& what,
                const plan::PlanLimits& limits,
                const typename plan::ModelQuantities<Model>::Options& modelOptions,
                std::unique_ptr<AtomicFile> savedConfig) {
  const plan::Discretization d = o.discretization == "interpolation" ? plan::Discretization::kInterpolation
                                                                     : plan::Discretization::kCollocation;
  CsvWriter csv(o.output.out, {"t", "s", "s_dot", "s_ddot", "x", "y", "phi", "active_limit", "active_wheel"});
  csv.requireSpaceFor(o.grid, o.output.force);
  plan::PathPlanner<Model> planner(model, limits, modelOptions);
  const plan::Plan& result = planner.plan(path, static_cast<int>(o.grid), d);
  for (int i = 0; i < result.size(); ++i) {
    const plan::WheelPathPoint pt = path.at(result.s[i]);
    const Eigen::Vector2d xy = path.position(result.s[i]);
    csv.row({result.t[i], result.s[i], result.s_dot[i], result.s_ddot[i], xy(0), xy(1), pt.q(kPhi),
             limitCode(result.limit[i].kind), wheelCode(result.limit[i].wheel)});
  }
  if (!o.coefficients.empty()) writeCoefficients(o.coefficients, planner);
  commitTogether({&csv.finish(), savedConfig.get()});
  std::printf("coopdyn plan: %s, %s, path %.4f m, %ld gridpoints (%s): duration %.6f s -> %s\n",
              modelDescription(o.model).c_str(), what.c_str(), path.length(), o.grid,
              plan::discretizationName(d), result.duration(), o.output.out.c_str());
  std::printf("binding limits:\n");
  printBindingLimits(result);
  if (!o.followArguments.empty()) {
    // What rebuilds the plan's path and beam: inverse, simulate and track refuse any other.
    std::printf("follow it exactly: coopdyn inverse --trajectory %s %s\n", o.output.out.c_str(),
                o.followArguments.c_str());
  }
}

void runPlan(PlanOptions& o) {
  const Parameters p = o.params.resolve();
  const Task task = o.task.resolve();
  const bool pinnedModel = o.model == "pinned";
  const plan::PlanLimits limits = resolveLimits(o, o.model != "paper");
  // The stage storage grows with the rows: 20000 gridpoints of the pinned beam's
  // 272 interpolation rows take about 260 MB; 2000 already converge to 1e-4.
  if (o.grid < 2 || o.grid > 20000) {
    throw ParameterError("grid", "= " + std::to_string(o.grid) + " must be in [2, 20000] gridpoints");
  }
  if (!pinnedModel && o.allocationOption->count() > 0) {
    throw ParameterError("allocation", "is an option of the pinned beam: give --model pinned");
  }
  std::unique_ptr<AtomicFile> savedConfig = stageSavedConfig(o.config, "plan", o.params, o.task, o.own);
  const pinned::Allocation allocation = o.allocation == kMinTorque ? pinned::Allocation::minimumTorque()
                                                                   : pinned::Allocation::zeroInternalForce();
  // The planner of the model named by --model along `path`.
  const auto planAlong = [&](const auto& path, const std::string& what) {
    if (pinnedModel) {
      runPlanner(o, pinned::PinnedModel(p), path, what, limits, allocation, std::move(savedConfig));
    } else if (o.model == "slot") {
      runPlanner(o, slot::SlotModel(p), path, what, limits, plan::NoModelOptions{}, std::move(savedConfig));
    } else {
      runPlanner(o, PaperModel(p), path, what, limits, plan::NoModelOptions{}, std::move(savedConfig));
    }
  };
  if (o.motion.given()) {
    // The planner keeps the user's path and chooses the speed: the path's own
    // timing (--v_segments for --path, the samples' times for --trajectory) is not used.
    Task untimed = task;
    untimed.v = VelocityProfile(0.0);
    const std::unique_ptr<UserMotion> motion =
        o.motion.resolve(p, o.trajectoryOption->count() > 0 ? task : untimed, 1.0);
    const plan::PathMotionGeometry path(motion->motion());
    // The motion's description less its timing, which the plan replaces.
    const std::string description = motion->description();
    if (o.model == "paper") path.requirePaperModel();
    if (!o.motion.pathArguments().empty()) {
      o.followArguments = o.motion.pathArguments() +
                          (task.formation == Formation::kAbreast ? " --formation abreast" : "") +
                          " --model " + o.model;
    }
    planAlong(path, description.substr(0, description.find(" timed by")));
    return;
  }
  planAlong(plan::TaskPathGeometry(p, task),
            std::string("the task's path, ") + formationName(task.formation) + " formation");
}

}  // namespace

void addPlanCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "plan",
      "the fastest rest-to-rest motion along M's path (TOPP-RA) within the wheels' torque and speed limits "
      "and, for the pinned beam and the pin and slot, the friction available; writes the trajectory CSV "
      "(t, s, s_dot, s_ddot, x, y, phi, active_limit, active_wheel) and prints the duration and the binding "
      "limits. The path: --path "
      "(waypoints) or the path of --trajectory, with --formation_angle / --beam_angle; otherwise the task's "
      "(--v_segments, --omega_segments, --formation).");
  auto o = std::make_shared<PlanOptions>();
  o->params.add(*sub);
  o->task.add(*sub);
  o->config.add(*sub);
  o->output.add(*sub, "plan.csv");
  o->own = OptionList(*sub, "");
  o->motion.add(o->own);
  o->trajectoryOption = sub->get_option("--trajectory");
  o->own
      .add("model", o->model,
           "paper (the paper's model, eq. 4.4), pinned (the beam on a pin above each robot) or slot (robot "
           "2's pin in a slot along the beam; on a path d stays the beam's length)")
      ->check(CLI::IsMember(kPlanModels));
  o->own
      .addList("tau_max", o->tau_max,
               "torque limit |tau_ij| (N m): one value, or four for wheels 11, 21, 12, 22")
      ->required();
  o->own
      .addDerived("wheel_speed_max", o->wheel_speed_max,
                  "wheel-speed limit |alpha_ij_dot| (rad/s), every wheel")
      ->required();
  o->muOption = o->own.addOptional(
      "mu", o->mu,
      "pinned, slot: the friction coefficient available at every wheel, |(Fx_ij, Fy_ij)| <= mu N_ij");
  o->own.add("friction_facets", o->friction_facets,
             "pinned, slot with --mu: facets of the polygon inscribed in each wheel's friction circle (3 to "
             "64); it gives "
             "away at most a fraction 1 - cos(pi / n) of mu");
  o->own.add("grid", o->grid, "gridpoints along the path, equally spaced in arc length (2 to 20000)");
  o->own
      .add("discretization", o->discretization,
           "collocation (each gridpoint's limits) or interpolation (and the next gridpoint's, reached with "
           "constant s_ddot)")
      ->check(CLI::IsMember({"collocation", "interpolation"}));
  o->allocationOption = o->own.addDerived("allocation", o->allocation,
                                          "pinned: the internal force the torques carry: zero-internal (the "
                                          "default) or min-torque (least |tau|)");
  o->allocationOption->check(CLI::IsMember({kZeroInternal, kMinTorque}));
  sub->add_option(
      "--coefficients", o->coefficients,
      "also write the path coefficients a, b, c of every limited quantity (w = a s_ddot + b s_dot^2 + c) "
      "per gridpoint to this CSV");
  sub->callback([o] { runPlan(*o); });
}

}  // namespace coopdyn::cli
