// `coopdyn track`: a tracking controller (computed torque, Slotine-Li or
// adaptive Slotine-Li; include/coopdyn/control/controllers.hpp) drives the simulated
// formation (CVODE) along the task's reference wheel motion, from an offset
// start and with a wrong model (include/coopdyn/simulation/tracking_simulation.hpp).
// Writes one CSV row per sample at --rate: the reference and actual wheel
// angles and M, the torques, the estimates theta_hat (or the fixed model's
// theta), the true theta and the Lyapunov function; prints the summary.
// No options: adaptive Slotine-Li on the default task, every parameter 20 %
// wrong, beam mass estimate 0 kg, each wheel 0.2 rad and 1 rad/s ahead.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cli_options.hpp"
#include "commands.hpp"
#include "coopdyn/control/regressor.hpp"
#include "coopdyn/models/model_options.hpp"
#include "coopdyn/models/registry.hpp"
#include "coopdyn/simulation/tracking_simulation.hpp"
#include "coopdyn/task/task.hpp"
#include "csv_writer.hpp"
#include "limit_options.hpp"
#include "motion_options.hpp"

namespace coopdyn::cli {

namespace {

/// The documented experiment (the command's defaults): every parameter 20 %
/// wrong, the adaptive controller's beam mass estimate at 0 kg, each wheel
/// 0.2 rad and 1 rad/s ahead of the reference at t = 0, with gains that meet
/// 1e-3 rad RMS on the default task.
TrackingOptions experiment() {
  TrackingOptions t;
  t.kp = 900.0;  // critically damped with kd at 30 rad/s
  t.kd = 60.0;
  t.lambda = 20.0;
  t.kD = 10.0;
  t.gamma = 10.0;
  t.parameter_error = 0.2;
  t.beam_mass_estimate = 0.0;
  t.angle_offset = 0.2;
  t.speed_offset = 1.0;
  return t;
}

struct TrackOptions {
  ParameterOptions params;
  TaskOptions task;
  ConfigFileOptions config;
  OptionList own;
  TrackingOptions tracking = experiment();
  std::string controller = trackingControllerName(TrackingController::kAdaptiveSlotineLi);
  // BDF: K_D over the wheel-spin inertia Iz11 makes the loop stiff (at 1e-10,
  // about 95 000 Adams steps against 3 500 BDF steps on the default run).
  std::string method = integrationMethodName(IntegrationMethod::kBdf);
  std::string plant = "paper";             // the plant, a registered model's name
  std::string controller_model = "paper";  // the controllers' model, a registered model's name
  double stabilization = kDefaultConstraintStabilization;  // used only when given
  CLI::Option* stabilizationOption = nullptr;
  ModelParameterOptions modelParameters;
  double controller_width = kDefaultResistanceWidth;
  CLI::Option* controllerWidthOption = nullptr;
  StepBudgetOption budget;
  OutputOptions output;
  bool quiet = false;
  MotionOptions motion;  // --path, --trajectory, --formation_angle, --beam_angle
  LimitOptions limits;   // --tau_max, --wheel_speed_max, --report-violations
};

// simulateTracking keeps every sample (about 340 bytes each): a run that
// needs more than this is refused before it starts.
constexpr double kMaxSampleBytes = 2e9;

std::vector<std::string> trackColumns(const std::vector<std::string>& thetaNames) {
  std::vector<std::string> c = {"t"};
  for (const char* w : kWheelNames) c.push_back(std::string("alpha_") + w + "_ref");
  for (const char* w : kWheelNames) c.push_back(std::string("alpha_") + w);
  for (const char* name : {"x_M_ref", "y_M_ref", "x_M", "y_M"}) c.push_back(name);
  for (const char* w : kWheelNames) c.push_back(std::string("tau_") + w);
  for (const std::string& name : thetaNames) c.push_back("theta_hat_" + name);
  // Extras after the tracking columns: the truth, the headings and V (s^T M_N s / 2 for the
  // fixed-model controllers, which have no theta_err term).
  for (const std::string& name : thetaNames) c.push_back("theta_" + name);
  for (const char* name : {"phi_ref", "beta_1_ref", "beta_2_ref", "phi", "beta_1", "beta_2", "V"})
    c.push_back(name);
  return c;
}

void runTrack(TrackOptions& o) {
  Parameters p = o.params.resolve();
  const Task task = o.task.resolve();
  TrackingOptions tracking = o.tracking;
  tracking.controller = parseTrackingController(o.controller);
  tracking.rate = o.task.rate();
  tracking.integrator.method = parseIntegrationMethod(o.method);
  // The models by name (UnknownModelError lists the registered ones), and
  // the plant's own options: refused by a model without them.
  visitModel(o.plant, [](auto) {});
  tracking.integrator.model = o.plant;
  tracking.controller_model = o.controller_model;
  // The theta columns are the controller model's (an unknown name fails here, before any output).
  const std::vector<std::string> thetaNames = visitModel(
      o.controller_model, [](auto tag) { return dynamicParameterNamesOf<typename decltype(tag)::Model>(); });
  if (o.stabilizationOption->count() > 0) {
    requireModelOption(o.plant, "constraint_stabilization");
    tracking.integrator.constraint_stabilization = o.stabilization;
  }
  o.modelParameters.apply(o.plant, p);
  // --controller_width defaults to the plant's --resistance_width: the
  // matched model under which the adaptive loop's V cannot increase.
  if (o.controllerWidthOption->count() == 0) o.controller_width = tracking.integrator.resistance_width;
  tracking.controller_resistance_width = o.controller_width;

  o.limits.resolve(p);
  // The user's path or trajectory, if given (else the velocity-profile task).
  const std::unique_ptr<UserMotion> motion = o.motion.resolve(p, task, tracking.rate);
  const double start = motion ? motion->start() : 0.0;
  const double duration = motion ? motion->end() - start : task.duration;
  // The cheap checks before the run: the sample count and the memory the
  // samples take (simulateTracking keeps them all), the output files
  // (created, so a bad path fails now) and the free space.
  const long n = sampleCount(duration, tracking.rate);
  tracking.integrator.max_total_steps =
      o.budget.resolve(duration, tracking.rate, motion ? motion->restartSteps() : 0);
  if (static_cast<double>(n) * sizeof(TrackingSample) > kMaxSampleBytes) {
    char what[300];
    std::snprintf(
        what, sizeof what,
        "track keeps every sample in memory: %ld samples (--duration %g s at --rate %g Hz) would take "
        "%.3g GB, more than %.3g GB; lower --rate or --duration",
        n, duration, tracking.rate, static_cast<double>(n) * sizeof(TrackingSample) / 1e9,
        kMaxSampleBytes / 1e9);
    throw TrajectoryError(what);
  }
  const std::unique_ptr<AtomicFile> savedConfig =
      stageSavedConfig(o.config, "track", o.params, o.task, o.own);
  CsvWriter csv(o.output.out, trackColumns(thetaNames));
  csv.requireSpaceFor(n, o.output.force);

  const auto begin = std::chrono::steady_clock::now();
  TrackingResult result;
  if (motion) {
    // The plant must be able to follow the reference (every sample).
    for (long k = 0; k < n; ++k) {
      PathMotionState state;
      motion->kinematics(start + static_cast<double>(k) / tracking.rate, &state);
      UserMotion::requireFollowable(tracking.integrator.model, state);
    }
    TrackingReference reference;
    reference.kinematics = [&motion](double t) { return motion->kinematics(t); };
    reference.start = start;
    reference.duration = duration;
    reference.breakpoints = motion->breakpoints();
    result = simulateTracking(p, reference, tracking);
  } else {
    result = simulateTracking(p, task, tracking);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  LimitMonitor limits(o.limits, std::numeric_limits<double>::infinity(), false);
  for (const TrackingSample& s : result.samples) limits.sample(s.t, s.tau, s.qN_dot, nullptr);
  limits.finish();

  for (const TrackingSample& s : result.samples) {
    csv.add(s.t);
    for (int c : {kAlpha11, kAlpha21, kAlpha12, kAlpha22}) csv.add(s.q_ref(c));
    for (int c : {kAlpha11, kAlpha21, kAlpha12, kAlpha22}) csv.add(s.q(c));
    csv.add(s.q_ref(kXM));
    csv.add(s.q_ref(kYM));
    csv.add(s.q(kXM));
    csv.add(s.q(kYM));
    for (int i = 0; i < kNumWheels; ++i) csv.add(s.tau(i));
    for (Eigen::Index k = 0; k < s.thetaHat.size(); ++k) csv.add(s.thetaHat(k));
    for (Eigen::Index k = 0; k < result.theta.size(); ++k) csv.add(result.theta(k));
    for (int c : {kPhi, kBeta1, kBeta2}) csv.add(s.q_ref(c));
    for (int c : {kPhi, kBeta1, kBeta2}) csv.add(s.q(c));
    csv.add(s.lyapunov);
    csv.endRow();
  }

  commitTogether({&csv.finish(), savedConfig.get()});

  if (!o.quiet) {
    const double half = start + 0.5 * duration;
    const TrackingSummary s = summarizeTracking(result.samples, half);
    std::printf("coopdyn track: %s on the %s, plant: %s, %zu samples over [%g, %g] s to %s\n",
                o.controller.c_str(), modelDescription(tracking.controller_model).c_str(),
                modelDescription(tracking.integrator.model).c_str(), result.samples.size(), start,
                start + duration, o.output.out.c_str());
    std::printf("  wheel-angle error over t >= %g s: RMS %.3g rad, max %.3g rad\n", half, s.rmsAngleError,
                s.maxAngleError);
    std::printf("  M ends %.4g m from the reference (non-holonomic: the transient's rolled distance stays)\n",
                s.finalPositionError);
    if (tracking.controller == TrackingController::kAdaptiveSlotineLi) {
      std::printf(
          "  V = s^T M_N s / 2 + theta_err^T Gamma^-1 theta_err / 2: %.6g J at the start, %.6g J at the end; "
          "largest increase between samples %.3g J\n",
          result.samples.front().lyapunov, result.samples.back().lyapunov, s.largestLyapunovIncrease);
    } else {
      std::printf("  s^T M_N s / 2: %.6g J at the start, %.6g J at the end\n",
                  result.samples.front().lyapunov, result.samples.back().lyapunov);
    }
    std::printf("  CVODE %s, rtol %g: %ld steps, %ld rhs calls, %.3f s\n", o.method.c_str(),
                tracking.integrator.relative_tolerance, result.statistics.steps,
                result.statistics.rhs_evaluations + result.statistics.rhs_evaluations_for_jacobian, seconds);
    if (motion) std::printf("  motion: %s\n", motion->description().c_str());
    limits.print(stdout);
  }
}

}  // namespace

void addTrackCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "track",
      "closed-loop tracking of the task's wheel motion by computed torque, Slotine-Li or adaptive "
      "Slotine-Li against the CVODE simulation, with a wrong model and an offset start; writes CSV. "
      "No options: adaptive Slotine-Li on the default task, every parameter 20 % wrong, beam mass "
      "estimate 0 kg, every wheel 0.2 rad and 1 rad/s off.");
  auto o = std::make_shared<TrackOptions>();
  o->params.add(*sub);
  o->task.add(*sub);
  o->config.add(*sub);
  o->output.add(*sub, "track.csv");
  OptionList& own = o->own = OptionList(*sub, "Tracking");
  TrackingOptions& t = o->tracking;
  own.add("controller", o->controller, "computed-torque, slotine-li or adaptive-slotine-li")
      ->check(CLI::IsMember(trackingControllerNames()));
  own.add("ct_kp", t.kp, "computed torque: K_p (1/s^2), every wheel");
  own.add("ct_kd", t.kd, "computed torque: K_d (1/s), every wheel");
  own.add("sl_lambda", t.lambda, "Slotine-Li (both): Lambda (1/s), s = e_dot + Lambda e");
  own.add("sl_kD", t.kD, "Slotine-Li (both): K_D (N m s/rad)");
  own.add("gamma", t.gamma, "adaptive: Gamma = gamma diag(theta_k^2), theta of the wrong model (1/(J s))");
  own.add("parameter_error", t.parameter_error,
          "every dynamic parameter of the controller's model off by this fraction, signs alternating "
          "(r and l1 stay right)");
  own.add("beam_mass_estimate", t.beam_mass_estimate, "adaptive: initial estimate of m0 (kg)");
  own.add("angle_offset", t.angle_offset, "initial wheel-angle error on every wheel (rad)");
  own.add("speed_offset", t.speed_offset, "initial wheel-speed error on every wheel (rad/s)");
  own.add("plant", o->plant,
          "the simulated plant, one of " + modelNameList() +
              ": paper (the paper's model), pinned (the pinned beam, the mechanism as built)")
      ->check(registeredModel());
  own.add("controller-model", o->controller_model,
          "the model the controllers are built on, one of " + modelNameList() + " (default paper)")
      ->check(registeredModel());
  o->stabilizationOption =
      own.addOptional("constraint_stabilization", o->stabilization,
                      "plants with speed residuals (" + modelsWithOption("constraint_stabilization") +
                          "): Baumgarte's k (1/s) that makes a speed residual decay as exp(-k t); default " +
                          formatDouble(kDefaultConstraintStabilization));
  o->modelParameters.add(own);
  own.add("method", o->method, "CVODE method: bdf (the loop is stiff) or adams")
      ->check(CLI::IsMember(integrationMethodNames()));
  own.add("rtol", t.integrator.relative_tolerance, "CVODE relative tolerance");
  own.add("atol", t.integrator.absolute_tolerance, "CVODE absolute tolerance");
  o->budget.add(own);
  own.add("resistance_width", t.integrator.resistance_width,
          "the plant's rolling-resistance regularisation tanh(w / width) (rad/s), 0 = exact sign");
  o->controllerWidthOption =
      own.addDerived("controller_width", o->controller_width,
                     "the controllers' resistance width (rad/s); default: --resistance_width (matched)");
  sub->add_flag("--quiet", o->quiet, "do not print the run summary")->configurable(false)->group("Tracking");
  o->motion.add(own);
  o->limits.add(own, *sub);
  sub->callback([o] { runTrack(*o); });
}

}  // namespace coopdyn::cli
