// `coopdyn inverse`: the paper's task end to end (Section 5). The formation
// follows M's path from v(t), omega(t); inverse kinematics gives q, q_N_dot,
// q_N_ddot; the chosen model (--model, any registered one) gives the wheel
// torques, its energy and the forces it reports (Forces::names(): the
// paper's constraint forces of eq. 3.13; the pinned beam's pin, internal and
// ground forces and friction demand). One CSV row per sample at --rate.
//
// A model other than the paper's follows the same motion (the models'
// kinematics agree on the tandem and abreast tasks) and writes the paper
// model's torques beside its own. A plan (`coopdyn plan`'s CSV given to
// --trajectory with its --path) is sampled at its gridpoints. A model with
// an internal force picks it by --allocation or --internal_force; for a
// model whose forces report the friction demand, --mu refuses a task that
// demands more anywhere. Options a model does not have are refused
// (models/model_options.hpp).

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_options.hpp"
#include "commands.hpp"
#include "coopdyn/models/formation_configuration.hpp"
#include "coopdyn/models/model_options.hpp"
#include "coopdyn/models/registry.hpp"
#include "coopdyn/task/task.hpp"
#include "csv_writer.hpp"
#include "limit_options.hpp"
#include "motion_options.hpp"

namespace coopdyn::cli {

namespace {

struct InverseOptions {
  ParameterOptions params;
  TaskOptions task;
  ConfigFileOptions config;
  OptionList own;
  ModelParameterOptions modelParameters;
  OutputOptions output;
  double resistance_width = 0.0;  // rad/s; 0 = the model's exact sign
  std::string model = "paper";    // a registered model's name
  std::string allocation;         // empty: zero-internal, unless --internal_force is given
  double internal_force = 0.0;    // N, tension positive; used only when given
  double mu = std::numeric_limits<double>::infinity();  // available friction; checked only when given
  CLI::Option* allocationOption = nullptr;
  CLI::Option* internalForceOption = nullptr;
  CLI::Option* muOption = nullptr;
  MotionOptions motion;  // --path, --trajectory, --formation_angle, --beam_angle
  LimitOptions limits;   // --tau_max, --wheel_speed_max, --report-violations
};

/// The columns every model writes: the 22 of the paper's Section 5 outputs
/// (without the paper's constraint forces, which are its Forces), then the
/// extras: power of the torques, path heading, tandem steering angle, robot
/// velocities, the rigid-beam residual (formation_kinematics.hpp).
std::vector<std::string> commonColumns() {
  // clang-format off
  return {"t", "x_M", "y_M", "phi", "beta_1", "alpha_11", "alpha_21", "beta_2", "alpha_12", "alpha_22",
          "dalpha_11", "dalpha_21", "dalpha_12", "dalpha_22",
          "ddalpha_11", "ddalpha_21", "ddalpha_12", "ddalpha_22",
          "tau_11", "tau_21", "tau_12", "tau_22",
          "v", "omega", "E",
          "P", "theta", "delta", "v_1", "omega_1", "v_2", "omega_2",
          "rigid_lat_1", "rigid_lat_2", "rigid_long_1", "rigid_long_2", "rigid_stretch"};
  // clang-format on
}

/// Where a model's columns go: the common ones with its Forces after
/// entry.inverse_forces_after (or at the end), after the paper model's
/// torques tau_paper_ij where the entry asks for them.
struct ColumnLayout {
  std::vector<std::string> names;
  std::size_t forces_at = 0;  // index of the first force column (after the common column named in the entry)
};

template <typename Model>
ColumnLayout inverseColumns(const ModelEntry& entry) {
  using Forces = typename ModelTraits<Model>::Forces;
  ColumnLayout layout;
  const std::vector<std::string> common = commonColumns();
  std::vector<std::string> forces;
  for (const char* name : Forces::names()) forces.emplace_back(name);
  for (const std::string& name : common) {
    layout.names.push_back(name);
    if (entry.inverse_forces_after != nullptr && name == entry.inverse_forces_after) {
      layout.forces_at = layout.names.size();
      layout.names.insert(layout.names.end(), forces.begin(), forces.end());
    }
  }
  if (entry.inverse_paper_torques) {
    for (const char* w : kWheelNames) layout.names.push_back(std::string("tau_paper_") + w);
  }
  if (entry.inverse_forces_after == nullptr) {
    layout.forces_at = layout.names.size();
    layout.names.insert(layout.names.end(), forces.begin(), forces.end());
  }
  return layout;
}

/// The allocation of the internal force from --allocation and --internal_force.
template <typename Allocation>
Allocation resolveAllocation(InverseOptions& o) {
  const bool prescribed = o.internalForceOption->count() > 0;
  if (prescribed) {
    if (!std::isfinite(o.internal_force)) {
      throw ParameterError("internal_force",
                           "= " + formatDouble(o.internal_force) + " must be finite (N, tension positive)");
    }
    if (!o.allocation.empty()) {
      throw ParameterError("internal_force",
                           "prescribes the internal force; it cannot be combined with "
                           "--allocation " +
                               o.allocation);
    }
    return Allocation::prescribedInternalForce(o.internal_force);
  }
  if (o.allocation.empty()) o.allocation = kZeroInternal;
  return o.allocation == kMinTorque ? Allocation::minimumTorque() : Allocation::zeroInternalForce();
}

/// The entries of Forces::names() that are the friction demand mu_ij, in
/// wheel order (empty when the model reports none).
template <typename Forces>
std::vector<int> frictionDemandColumns() {
  std::vector<int> columns;
  for (const char* w : kWheelNames) {
    const std::string name = std::string("mu_") + w;
    for (int k = 0; k < Forces::kSize; ++k) {
      if (name == Forces::names()[static_cast<std::size_t>(k)]) columns.push_back(k);
    }
  }
  return columns;
}

template <typename Model>
void writeInverse(InverseOptions& o, const Parameters& p, const Task& task, double rate,
                  const ModelEntry& entry, const UserMotion* motion) {
  using Options = typename Model::Options;
  using Forces = typename ModelTraits<Model>::Forces;
  Options options{};
  options.resistance_width = o.resistance_width;
  if constexpr (HasAllocation<Options>::value) {
    options.allocation = resolveAllocation<std::decay_t<decltype(options.allocation)>>(o);
  }
  const std::vector<int> friction = frictionDemandColumns<Forces>();
  ColumnLayout layout = inverseColumns<Model>(entry);
  if (motion != nullptr) layout.names.insert(layout.names.end(), {"s", "s_dot", "s_ddot", "kappa"});
  const double start = motion != nullptr ? motion->start() : 0.0;
  // A plan is sampled at its gridpoints, where its limits hold; anything else at --rate.
  const std::vector<double>* times = motion != nullptr ? motion->sampleTimes() : nullptr;
  // The cheap checks before the path's quadrature: the sample count, the
  // output files (created, so a bad path fails now) and the free space.
  const long n = times != nullptr
                     ? static_cast<long>(times->size())
                     : sampleCount(motion != nullptr ? motion->end() - start : task.duration, rate);
  const std::unique_ptr<AtomicFile> savedConfig =
      stageSavedConfig(o.config, "inverse", o.params, o.task, o.own);
  CsvWriter csv(o.output.out, layout.names);
  csv.requireSpaceFor(n, o.output.force);
  std::optional<Trajectory> trajectory;
  if (motion == nullptr) trajectory.emplace(p, task, o.resistance_width);
  const Model model = Model::unchecked(p);
  LimitMonitor limits(o.limits, o.mu, o.muOption->count() > 0);

  // Both outputs are complete before either appears (temporary files, then rename).
  std::vector<double> row;
  row.reserve(layout.names.size());
  for (long k = 0; k < n; ++k) {
    const double t =
        times != nullptr ? (*times)[static_cast<std::size_t>(k)] : start + static_cast<double>(k) / rate;
    PathMotionState along;  // the path's own quantities, with --path or --trajectory
    const TrajectoryPoint pt =
        motion != nullptr ? motion->point(t, o.resistance_width, &along) : trajectory->evaluate(t);
    if (motion != nullptr) UserMotion::requireFollowable(o.model, along);
    const FormationState& s = pt.state;
    const auto state = model.at(formationConfiguration<Model>(p, s.q), s.qN_dot);
    const WheelVector tau = state.inverseDynamics(s.qN_ddot, options);
    const auto forces = state.forces(s.qN_ddot, options).values();
    // The friction demand, where the model's forces report it (mu_ij).
    WheelVector demand = WheelVector::Zero();
    for (std::size_t i = 0; i < friction.size(); ++i) demand(static_cast<int>(i)) = forces(friction[i]);
    limits.sample(t, tau, s.qN_dot, friction.size() == std::size_t{kNumWheels} ? &demand : nullptr);
    row.clear();
    row.push_back(t);
    for (int i = 0; i < kNumCoordinates; ++i) row.push_back(s.q(i));
    for (int i = 0; i < kNumWheels; ++i) row.push_back(s.qN_dot(i));
    for (int i = 0; i < kNumWheels; ++i) row.push_back(s.qN_ddot(i));
    for (int i = 0; i < kNumWheels; ++i) row.push_back(tau(i));
    row.push_back(s.path.v.value);
    row.push_back(s.path.omega.value);
    row.push_back(state.kineticEnergy());
    row.push_back(state.power(tau));
    row.push_back(s.path.theta);
    row.push_back(s.robots.steering.delta);
    for (int i = 0; i < 4; ++i) row.push_back(s.robots.nu(i));
    for (int i = 0; i < 5; ++i) row.push_back(pt.rigidBeam(i));
    if (entry.inverse_paper_torques) {
      for (int i = 0; i < kNumWheels; ++i) row.push_back(pt.tau(i));  // the paper model's, tau_paper_ij
    }
    // The forces go in at their place in the layout.
    row.insert(row.begin() + static_cast<std::ptrdiff_t>(layout.forces_at), forces.data(),
               forces.data() + forces.size());
    if (motion != nullptr) {
      for (const double x : {along.s, along.s_dot, along.s_ddot, along.geometry.path.kappa}) row.push_back(x);
    }
    for (const double value : row) csv.add(value);
    csv.endRow();
  }
  limits.finish();
  commitTogether({&csv.finish(), savedConfig.get()});
  std::printf("coopdyn inverse: %s, %ld samples -> %s\n", entry.description, n, o.output.out.c_str());
  if (motion != nullptr) std::printf("  motion: %s\n", motion->description().c_str());
  if (times != nullptr) std::printf("  samples: the plan's gridpoints (not --rate)\n");
  limits.print(stdout);
}

void runInverse(InverseOptions& o) {
  Parameters p = o.params.resolve();
  const Task task = o.task.resolve();
  const double rate = o.task.rate();
  if (!isAdmissibleResistanceWidth(o.resistance_width)) {
    throw ParameterError("resistance_width", resistanceWidthProblem(o.resistance_width));
  }
  // The model by name (UnknownModelError lists the registered ones); the
  // options it does not have are refused by name.
  visitModel(o.model, [](auto) {});
  for (const CLI::Option* option : {o.allocationOption, o.internalForceOption, o.muOption}) {
    if (option->count() > 0) requireModelOption(o.model, option->get_name().substr(2));
  }
  o.modelParameters.apply(o.model, p);
  const ModelEntry* entry = findModelEntry(o.model);
  const std::string description = modelDescription(o.model);
  ModelEntry used = entry != nullptr ? *entry : ModelEntry{"", "", {}, nullptr, true};
  used.description = description.c_str();
  if (o.muOption->count() > 0 && !isFinitePositive(o.mu)) {
    throw ParameterError("mu", mustBeFinitePositive(o.mu) + " (the friction coefficient available)");
  }
  o.limits.resolve(p);
  // The user's path or trajectory, if given (else the velocity-profile task).
  const std::unique_ptr<UserMotion> motion = o.motion.resolve(p, task, rate);
  visitModel(o.model, [&](auto tag) {
    writeInverse<typename decltype(tag)::Model>(o, p, task, rate, used, motion.get());
  });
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
  o->output.add(*sub, "inverse.csv");
  o->own = OptionList(*sub, "");
  o->own.add("resistance_width", o->resistance_width,
             "rolling-resistance law sign(w) ~ tanh(w / width) (rad/s); 0 = the model's exact sign. "
             "Give coopdyn simulate's width (default 0.01) to get torques it reproduces open loop");
  o->own
      .add("model", o->model,
           "the model, one of " + modelNameList() +
               ": paper (the paper's model, eq. 4.4), pinned (the beam on a pin above each robot's axle "
               "midpoint, the mechanism as built: its torques, the paper's beside them, pin, internal and "
               "ground forces, friction demand)")
      ->check(registeredModel());
  o->allocationOption =
      o->own.addDerived("allocation", o->allocation,
                        "models with an internal force (" + modelsWithOption("allocation") +
                            "): how the torques choose the internal force: zero-internal (F_1 . e(phi) = "
                            "F_2 . e(phi), the default) or min-torque (least |tau|)");
  o->allocationOption->check(CLI::IsMember({kZeroInternal, kMinTorque}));
  o->internalForceOption = o->own.addOptional(
      "internal_force", o->internal_force,
      "models with an internal force (" + modelsWithOption("internal_force") +
          "): a prescribed internal force s (N, tension positive) instead of --allocation");
  o->modelParameters.add(o->own);
  o->muOption = o->own.addOptional("mu", o->mu,
                                   "models that report the friction demand (" + modelsWithOption("mu") +
                                       "): the friction coefficient available; a task that demands more at "
                                       "any wheel and time is refused (no CSV)");
  o->motion.add(o->own);
  o->limits.add(o->own, *sub);
  sub->callback([o] { runInverse(*o); });
}

}  // namespace coopdyn::cli
