// `coopdyn inverse`: the paper's task end to end (Section 5). The formation
// follows M's path from v(t), omega(t); inverse kinematics gives q, q_N_dot,
// q_N_ddot; eq. 4.4 the wheel torques; eq. 3.13 the constraint forces. One
// CSV row per sample at --rate.

#include <cmath>
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "cli_options.hpp"
#include "commands.hpp"
#include "coopdyn/task/task.hpp"
#include "csv_writer.hpp"

namespace coopdyn::cli {

namespace {

struct InverseOptions {
  ParameterOptions params;
  TaskOptions task;
  ConfigFileOptions config;
  OptionList own;
  std::string out = "inverse.csv";
  double resistance_width = 0.0;  // rad/s; 0 = the model's exact sign
};

/// The CSV columns: the 22 of issue 3 in their order, then the extras.
std::vector<std::string> inverseColumns() {
  // clang-format off
  return {"t", "x_M", "y_M", "phi", "beta_1", "alpha_11", "alpha_21", "beta_2", "alpha_12", "alpha_22",
          "dalpha_11", "dalpha_21", "dalpha_12", "dalpha_22",
          "ddalpha_11", "ddalpha_21", "ddalpha_12", "ddalpha_22",
          "tau_11", "tau_21", "tau_12", "tau_22",
          "v", "omega", "lambda_1", "lambda_2", "lambda_3", "lambda_4", "lambda_5", "E",
          // extras: power of the torques, path heading, tandem steering angle, robot velocities,
          // the rigid-beam residual (formation_kinematics.hpp)
          "P", "theta", "delta", "v_1", "omega_1", "v_2", "omega_2",
          "rigid_lat_1", "rigid_lat_2", "rigid_long_1", "rigid_long_2", "rigid_stretch"};
  // clang-format on
}

void runInverse(InverseOptions& o) {
  const Parameters p = o.params.resolve();
  const Task task = o.task.resolve();
  const double rate = o.task.rate();
  if (!isFiniteNonNegative(o.resistance_width)) {
    throw ParameterError("resistance_width", mustBeFiniteNonNegative(o.resistance_width, "(rad/s)"));
  }
  const Trajectory trajectory(p, task, o.resistance_width);
  const long n = trajectory.sampleCount(rate);

  // Both outputs are complete before either appears (temporary files, then rename).
  CsvWriter csv(o.out, inverseColumns());
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / rate;
    const TrajectoryPoint pt = trajectory.evaluate(t);
    const FormationState& s = pt.state;
    csv.add(t);
    for (int i = 0; i < kNumCoordinates; ++i) csv.add(s.q(i));
    for (int i = 0; i < kNumWheels; ++i) csv.add(s.qN_dot(i));
    for (int i = 0; i < kNumWheels; ++i) csv.add(s.qN_ddot(i));
    for (int i = 0; i < kNumWheels; ++i) csv.add(pt.tau(i));
    csv.add(s.path.v.value);
    csv.add(s.path.omega.value);
    for (int i = 0; i < kNumConstraints; ++i) csv.add(pt.lambda(i));
    csv.add(pt.energy);
    csv.add(pt.power);
    csv.add(s.path.theta);
    csv.add(s.robots.steering.delta);
    for (int i = 0; i < 4; ++i) csv.add(s.robots.nu(i));
    for (int i = 0; i < 5; ++i) csv.add(pt.rigidBeam(i));
    csv.endRow();
  }
  if (o.config.saveRequested()) {
    ConfigWriter config;
    config.comment("coopdyn inverse: the complete effective configuration (SI units).");
    config.comment("Run again with: coopdyn inverse --config <this file> --out <file.csv>");
    o.params.save(config);
    o.task.save(config);
    o.own.save(config);
    config.write(o.config.savePath());
  }
  csv.commit();
}

}  // namespace

void addInverseCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "inverse",
      "the paper's task: inverse kinematics of the formation along M's path from v(t), omega(t), "
      "wheel torques (eq. 4.4), constraint forces, energy; writes CSV. No options: the default task.");
  auto o = std::make_shared<InverseOptions>();
  o->params.add(*sub);
  o->task.add(*sub);
  o->config.add(*sub);
  sub->add_option("--out", o->out, "CSV output file")->capture_default_str()->configurable(false);
  o->own = OptionList(*sub, "");
  o->own.add("resistance_width", o->resistance_width,
             "rolling-resistance law sign(w) ~ tanh(w / width) (rad/s); 0 = the model's exact sign. "
             "Give coopdyn simulate's width (default 0.01) to get torques it reproduces open loop");
  sub->callback([o] { runInverse(*o); });
}

}  // namespace coopdyn::cli
