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
#include <memory>
#include <string>
#include <vector>

#include "cli_options.hpp"
#include "commands.hpp"
#include "coopdyn/control/regressor.hpp"
#include "coopdyn/task/task.hpp"
#include "coopdyn/simulation/tracking_simulation.hpp"
#include "csv_writer.hpp"

namespace coopdyn::cli {

namespace {

struct TrackOptions {
  ParameterOptions params;
  TaskOptions task;
  ConfigFileOptions config;
  TrackingOptions tracking;
  std::string controller = "adaptive-slotine-li";
  std::string method = "bdf";
  double controllerWidth = kDefaultResistanceWidth;
  CLI::Option* controllerWidthOption = nullptr;
  std::string out = "track.csv";
  bool quiet = false;
};

const char* const kWheelNames[kNumWheels] = {"11", "21", "12", "22"};

std::vector<std::string> trackColumns() {
  std::vector<std::string> c = {"t"};
  for (const char* w : kWheelNames) c.push_back(std::string("alpha_") + w + "_ref");
  for (const char* w : kWheelNames) c.push_back(std::string("alpha_") + w);
  for (const char* name : {"x_M_ref", "y_M_ref", "x_M", "y_M"}) c.push_back(name);
  for (const char* w : kWheelNames) c.push_back(std::string("tau_") + w);
  for (const char* name : dynamicParameterNames()) c.push_back(std::string("theta_hat_") + name);
  // Extras after the columns: the truth, the headings and V (s^T M_N s / 2 for the
  // fixed-model controllers, which have no theta_err term).
  for (const char* name : dynamicParameterNames()) c.push_back(std::string("theta_") + name);
  for (const char* name : {"phi_ref", "beta_1_ref", "beta_2_ref", "phi", "beta_1", "beta_2", "V"})
    c.push_back(name);
  return c;
}

void runTrack(TrackOptions& o) {
  const Parameters p = o.params.resolve();
  const Task task = o.task.resolve();
  TrackingOptions tracking = o.tracking;
  tracking.controller = parseTrackingController(o.controller);
  tracking.rate = o.task.rate();
  tracking.integrator.method = o.method == "adams" ? IntegrationMethod::kAdams : IntegrationMethod::kBdf;
  // --controller_width defaults to the plant's --resistance_width: the
  // matched model under which the adaptive loop's V cannot increase.
  tracking.controllerResistanceWidth =
      o.controllerWidthOption->count() > 0 ? o.controllerWidth : tracking.integrator.resistance_width;

  const auto begin = std::chrono::steady_clock::now();
  const TrackingResult result = simulateTracking(p, task, tracking);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();

  CsvWriter csv(o.out, trackColumns());
  for (const TrackingSample& s : result.samples) {
    csv.add(s.t);
    for (int c : {kAlpha11, kAlpha21, kAlpha12, kAlpha22}) csv.add(s.qRef(c));
    for (int c : {kAlpha11, kAlpha21, kAlpha12, kAlpha22}) csv.add(s.q(c));
    csv.add(s.qRef(kXM));
    csv.add(s.qRef(kYM));
    csv.add(s.q(kXM));
    csv.add(s.q(kYM));
    for (int i = 0; i < kNumWheels; ++i) csv.add(s.tau(i));
    for (int k = 0; k < kNumDynamicParameters; ++k) csv.add(s.thetaHat(k));
    for (int k = 0; k < kNumDynamicParameters; ++k) csv.add(result.theta(k));
    for (int c : {kPhi, kBeta1, kBeta2}) csv.add(s.qRef(c));
    for (int c : {kPhi, kBeta1, kBeta2}) csv.add(s.q(c));
    csv.add(s.lyapunov);
    csv.endRow();
  }

  if (o.config.saveRequested()) {
    ConfigWriter config;
    config.comment("coopdyn track: the complete effective configuration (SI units).");
    config.comment("Run again with: coopdyn track --config <this file> --out <file.csv>");
    ParameterOptions::save(config, p);
    TaskOptions::save(config, task, tracking.rate);
    config.set("controller", o.controller);
    config.set("ct_kp", tracking.kp);
    config.set("ct_kd", tracking.kd);
    config.set("sl_lambda", tracking.lambda);
    config.set("sl_kD", tracking.kD);
    config.set("gamma", tracking.gamma);
    config.set("parameter_error", tracking.parameterError);
    config.set("beam_mass_estimate", tracking.beamMassEstimate);
    config.set("angle_offset", tracking.angleOffset);
    config.set("speed_offset", tracking.speedOffset);
    config.set("method", o.method);
    config.set("rtol", tracking.integrator.relative_tolerance);
    config.set("atol", tracking.integrator.absolute_tolerance);
    config.set("resistance_width", tracking.integrator.resistance_width);
    config.set("controller_width", tracking.controllerResistanceWidth);
    config.write(o.config.savePath());
  }
  csv.commit();

  if (!o.quiet) {
    const double half = 0.5 * task.duration;
    const TrackingSummary s = summarizeTracking(result.samples, half);
    std::printf("coopdyn track: %s, %zu samples over [0, %g] s to %s\n", o.controller.c_str(),
                result.samples.size(), task.duration, o.out.c_str());
    std::printf("  wheel-angle error over t >= %g s: RMS %.3g rad, max %.3g rad\n", half, s.rmsAngleError,
                s.maxAngleError);
    std::printf("  M ends %.4g m from the reference (non-holonomic: the transient's rolled distance stays)\n",
                s.finalPositionError);
    if (tracking.controller == TrackingController::kAdaptiveSlotineLi) {
      std::printf(
          "  V = s^T M_N s / 2 + theta_err^T Gamma^-1 theta_err / 2: %.6g J at t = 0, %.6g J at the end; "
          "largest increase between samples %.3g J\n",
          result.samples.front().lyapunov, result.samples.back().lyapunov, s.largestLyapunovIncrease);
    } else {
      std::printf("  s^T M_N s / 2: %.6g J at t = 0, %.6g J at the end\n", result.samples.front().lyapunov,
                  result.samples.back().lyapunov);
    }
    std::printf("  CVODE %s, rtol %g: %ld steps, %ld rhs calls, %.3f s\n", o.method.c_str(),
                tracking.integrator.relative_tolerance, result.statistics.steps,
                result.statistics.rhs_evaluations + result.statistics.rhs_evaluations_for_jacobian, seconds);
  }
}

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
  sub->add_option("--out", o->out, "CSV output file")->capture_default_str()->configurable(false);
  const char* g = "Tracking";
  TrackingOptions& t = o->tracking;
  sub->add_option("--controller", o->controller, "computed-torque, slotine-li or adaptive-slotine-li")
      ->check(CLI::IsMember({"computed-torque", "slotine-li", "adaptive-slotine-li"}))
      ->capture_default_str()
      ->group(g);
  sub->add_option("--ct_kp", t.kp, "computed torque: K_p (1/s^2), every wheel")
      ->capture_default_str()
      ->group(g);
  sub->add_option("--ct_kd", t.kd, "computed torque: K_d (1/s), every wheel")
      ->capture_default_str()
      ->group(g);
  sub->add_option("--sl_lambda", t.lambda, "Slotine-Li (both): Lambda (1/s), s = e_dot + Lambda e")
      ->capture_default_str()
      ->group(g);
  sub->add_option("--sl_kD", t.kD, "Slotine-Li (both): K_D (N m s/rad)")->capture_default_str()->group(g);
  sub->add_option("--gamma", t.gamma,
                  "adaptive: Gamma = gamma diag(theta_k^2), theta of the wrong model (1/(J s))")
      ->capture_default_str()
      ->group(g);
  sub->add_option("--parameter_error", t.parameterError,
                  "every dynamic parameter of the controller's model off by this fraction, signs alternating "
                  "(r and l1 stay right)")
      ->capture_default_str()
      ->group(g);
  sub->add_option("--beam_mass_estimate", t.beamMassEstimate, "adaptive: initial estimate of m0 (kg)")
      ->capture_default_str()
      ->group(g);
  sub->add_option("--angle_offset", t.angleOffset, "initial wheel-angle error on every wheel (rad)")
      ->capture_default_str()
      ->group(g);
  sub->add_option("--speed_offset", t.speedOffset, "initial wheel-speed error on every wheel (rad/s)")
      ->capture_default_str()
      ->group(g);
  sub->add_option("--method", o->method, "CVODE method: bdf (the loop is stiff) or adams")
      ->check(CLI::IsMember({"adams", "bdf"}))
      ->capture_default_str()
      ->group(g);
  sub->add_option("--rtol", t.integrator.relative_tolerance, "CVODE relative tolerance")
      ->capture_default_str()
      ->group(g);
  sub->add_option("--atol", t.integrator.absolute_tolerance, "CVODE absolute tolerance")
      ->capture_default_str()
      ->group(g);
  sub->add_option("--resistance_width", t.integrator.resistance_width,
                  "the plant's rolling-resistance regularisation tanh(w / width) (rad/s), 0 = exact sign")
      ->capture_default_str()
      ->group(g);
  o->controllerWidthOption =
      sub->add_option("--controller_width", o->controllerWidth,
                      "the controllers' resistance width (rad/s); default: --resistance_width (matched)")
          ->group(g);
  sub->add_flag("--quiet", o->quiet, "do not print the run summary")->configurable(false)->group(g);
  sub->callback([o] { runTrack(*o); });
}

const bool kRegistered = registerCommand("track", &addTrackCommand);

}  // namespace

}  // namespace coopdyn::cli
