#pragma once
/// @file cli_options.hpp
/// @brief Options shared by the `coopdyn` subcommands (inverse, simulate,
/// track): the physical parameters in the paper's symbols, the task (profiles,
/// formation, start pose, duration, sample rate), `--config FILE` /
/// `--save-config FILE`, and running an app with one-line errors.
///
/// Each option is declared once, in an OptionList: the declaration gives the
/// command-line option `--key`, the config-file key `key` (the same name) and
/// the variable it is bound to; --save-config writes every declared option
/// from its variable, in the order of declaration. Options that are not
/// configuration (`--out`, `--quiet`, `--save-config`) are added to the
/// CLI::App directly.
///
/// Pattern for a subcommand (see inverse_command.cpp):
///
///     struct MyOptions { ParameterOptions params; TaskOptions task; ConfigFileOptions config;
///                        OptionList own; double width = 0.0; ... };
///     void addMyCommand(CLI::App& app) {
///       CLI::App* sub = app.add_subcommand("my", "...");
///       auto o = std::make_shared<MyOptions>();   // outlives parsing: owned by the callback
///       o->params.add(*sub); o->task.add(*sub); o->config.add(*sub);
///       o->own = OptionList(*sub, "My");
///       o->own.add("width", o->width, "...");
///       sub->callback([o] { ...; o->params.resolve(); o->task.resolve(); ... });
///     }
///
/// Config files are read by CLI11 (TOML or INI, `key = value`, keys are the
/// long option names without "--"); an unknown key is an error. A config
/// written by ConfigWriter with every effective value in "%.17g" reads back
/// to the same doubles, so a run from it reproduces the same output bit for bit.

#include <CLI/CLI.hpp>
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "coopdyn/core/parameters.hpp"
#include "coopdyn/core/types.hpp"
#include "coopdyn/task/task.hpp"
#include "csv_writer.hpp"

namespace coopdyn::cli {

/// Collects `key = value` lines of a TOML config file, in insertion order.
class ConfigWriter {
 public:
  /// A "# text" line.
  void comment(const std::string& text);
  /// key = %.17g
  void set(const std::string& key, double value);
  /// key = [%.17g, ...]
  void set(const std::string& key, const std::vector<double>& values);
  /// key = "value" (no quotes or backslashes allowed inside)
  void set(const std::string& key, const std::string& value);
  /// The whole file.
  const std::string& str() const { return text_; }
  /// Writes the file atomically (temporary file, then rename); throws OutputError.
  void write(const std::string& path) const;
  /// Writes the file's temporary copy and returns it uncommitted, for
  /// commitTogether() with the run's other outputs; throws OutputError.
  std::unique_ptr<AtomicFile> stage(const std::string& path) const;

 private:
  std::string text_;
};

/// Options declared once: add() registers `--key` in the app (in the list's
/// group) bound to a variable, and save() writes `key = value` for every
/// declared option from its variable, in the order of declaration. A string
/// option that is empty is not written (empty means "not given").
class OptionList {
 public:
  OptionList() = default;
  /// Options of `app`, shown under `group` in --help (no group if empty).
  OptionList(CLI::App& app, std::string group);

  /// `--key` bound to `value`; --help shows its default.
  CLI::Option* add(const std::string& key, double& value, const std::string& help);
  CLI::Option* add(const std::string& key, long& value, const std::string& help);
  CLI::Option* add(const std::string& key, std::string& value, const std::string& help);
  /// `--key` bound to `value`, whose default follows from other options
  /// (the help text says how), so --help shows none.
  CLI::Option* addDerived(const std::string& key, double& value, const std::string& help);
  CLI::Option* addDerived(const std::string& key, std::string& value, const std::string& help);
  /// `--key` bound to `value`, which means something only when given (on
  /// the command line or in a config file): save() writes it only then.
  CLI::Option* addOptional(const std::string& key, double& value, const std::string& help);
  CLI::Option* addOptional(const std::string& key, long& value, const std::string& help);
  /// `--key` bound to comma-separated numbers.
  CLI::Option* addList(const std::string& key, std::vector<double>& values, const std::string& help);

  /// Writes every declared option's current value to the config.
  void save(ConfigWriter& config) const;

 private:
  CLI::Option* declare(CLI::Option* option, std::function<void(ConfigWriter&)> save);
  CLI::App* app_ = nullptr;
  std::string group_;
  std::vector<std::function<void(ConfigWriter&)>> savers_;
};

/// Options for every physical parameter, named with the paper's symbols:
/// --m0 --m1 --m11 --I0z --Iz1 --Iz11 --Ix11 --r --l --l1 --l2
/// --f_11 --f_21 --f_12 --f_22 --N_11 --N_21 --N_12 --N_22 (SI units).
/// Defaults: Parameters::defaults() (docs/model.md). The defaults that
/// docs/model.md defines by formulas follow the resolved values unless given:
/// I0z = m0 l^2/12, Iz11 = m11 r^2/2, Ix11 = m11 r^2/4 and N_ij the static
/// load g (m0/2 + m1 + 2 m11)/2, so that --m0 20 alone gives a consistent
/// 20 kg beam.
class ParameterOptions {
 public:
  ParameterOptions();
  /// Registers the options in `app` (group "Parameters").
  void add(CLI::App& app);
  /// The effective parameters after parsing; throws ParameterError naming the
  /// field. They become the options' values, so save() writes them.
  Parameters resolve();
  /// Writes every parameter option (all N_ij explicitly) to the config.
  void save(ConfigWriter& config) const { options_.save(config); }

 private:
  Parameters p_;
  OptionList options_;
  std::array<CLI::Option*, 4> nOptions_{};
  CLI::Option* I0zOption_ = nullptr;
  CLI::Option* Iz11Option_ = nullptr;
  CLI::Option* Ix11Option_ = nullptr;
};

/// The wheels' names in CSV columns and messages, in q_N's order
/// (alpha_11, alpha_21, alpha_12, alpha_22).
inline constexpr const char* kWheelNames[kNumWheels] = {"11", "21", "12", "22"};

/// --allocation's values: the internal force of a model with one (the
/// pinned beam's pin forces along the beam) set to zero, or chosen for the
/// least wheel torques.
inline constexpr const char* kZeroInternal = "zero-internal";
inline constexpr const char* kMinTorque = "min-torque";

/// The shortest time step a task segment (--v_segments, --omega_segments)
/// or a --torques file may have (s): a thousandth of a wheel drive's 1 ms
/// torque loop. Shorter is a step no drive follows, and, near t = 0, below
/// what CVODE can stop at (its stop-time test underflows).
inline constexpr double kShortestTimeStep = 1e-6;

/// Options for the task:
/// --formation tandem|abreast, --v_initial, --v_segments T1 v1 T2 v2 ...,
/// --omega_initial, --omega_segments T1 w1 ..., --x0 --y0 --theta0,
/// --duration (default: the end of the longer profile), --rate (Hz, default 1000).
/// A segment (T, target) moves the profile to `target` over T seconds with a
/// quintic smoothstep; a target equal to the current value is a hold; T is
/// at least kShortestTimeStep. Defaults: Task::defaultTask().
class TaskOptions {
 public:
  TaskOptions();
  /// Registers the options in `app` (group "Task").
  void add(CLI::App& app);
  /// The effective task after parsing; throws TrajectoryError naming the
  /// problem. Its values become the options' values, so save() writes them.
  Task resolve();
  /// The sample rate (Hz); throws TrajectoryError unless finite and > 0.
  double rate() const;
  /// Writes every task option and the rate to the config.
  void save(ConfigWriter& config) const { options_.save(config); }

 private:
  std::string formation_;
  double vInitial_ = 0.0, omegaInitial_ = 0.0;
  std::vector<double> vSegments_, omegaSegments_;
  double x0_ = 0.0, y0_ = 0.0, theta0_ = 0.0;
  double duration_ = 0.0;
  double rate_ = 1000.0;
  OptionList options_;
  CLI::Option* durationOption_ = nullptr;
};

/// --config FILE (read options from a TOML/INI file; unknown keys are an
/// error; command-line values win over the file's) and --save-config FILE
/// (write the complete effective configuration).
class ConfigFileOptions {
 public:
  void add(CLI::App& app);
  bool saveRequested() const { return !savePath_.empty(); }
  const std::string& savePath() const { return savePath_; }

 private:
  std::string savePath_;
};

/// --out FILE (the CSV) and --force (write it even if its estimated size
/// exceeds the free space). Not configuration: a config file cannot set them.
struct OutputOptions {
  std::string out;
  bool force = false;
  /// Registers --out (default `defaultName`) and --force in `app`.
  void add(CLI::App& app, const std::string& defaultName);
};

// ------------------------------------------------------------- run budget
/// --max_steps N: the total number of CVODE steps a run may take
/// (IntegratorOptions::max_total_steps), for the subcommands that integrate
/// (simulate, track). Not given, it is the budget stepBudget() derives from
/// the duration and the sample rate (forward_simulation.hpp), and
/// --save-config does not write it, so a run from the saved file derives
/// the same budget. A run that needs more stops with one error line naming
/// the budget, and leaves no file.
class StepBudgetOption {
 public:
  /// Registers --max_steps in the subcommand's own options.
  void add(OptionList& own);
  /// The budget: --max_steps if given (throws IntegratorOptionError unless
  /// >= 1), else stepBudget(duration, rate) + extra (steps the command knows
  /// its input costs, e.g. the kinks of a linearly interpolated torque file).
  long resolve(double duration, double rate, long extra = 0) const;

 private:
  long steps_ = 0;
  CLI::Option* option_ = nullptr;
};
// ------------------------------------------------------------ end run budget

/// --save-config: the complete effective configuration of `coopdyn <command>`
/// (parameters, task, the command's own options), written to a temporary
/// file and returned uncommitted, or nullptr without --save-config. Called
/// once the options are resolved and before the run's work, so that a bad
/// path fails first; committed with the CSV (commitTogether), so that a run
/// that fails leaves neither.
std::unique_ptr<AtomicFile> stageSavedConfig(const ConfigFileOptions& config, const std::string& command,
                                             const ParameterOptions& params, const TaskOptions& task,
                                             const OptionList& own);

/// The segments of a profile as flat pairs [T1, target1, T2, target2, ...].
std::vector<double> flattenSegments(const VelocityProfile& profile);

/// The parameters that only some models read (ParametersT's slot_stiffness
/// and slot_damping, the slot model's spring and damper), as options of a
/// command: given for a model that does not have them
/// (models/model_options.hpp), they are refused by name.
class ModelParameterOptions {
 public:
  /// Registers --slot_stiffness and --slot_damping in `own` (saved only when given).
  void add(OptionList& own);
  /// Throws ModelOptionError for one given for `model` without it; sets the
  /// given ones in p and validates it again (ParameterError naming the field).
  void apply(const std::string& model, Parameters& p) const;

 private:
  double slot_stiffness_ = 0.0, slot_damping_ = 0.0;
  CLI::Option* stiffness_ = nullptr;
  CLI::Option* damping_ = nullptr;
};

/// Checks that an option's value names a registered model
/// (models/registry.hpp): otherwise a usage error whose message lists the
/// registered ones (UnknownModelError's).
const CLI::Validator& registeredModel();

/// Parses argv with `app`, running the selected subcommand's callback.
/// Returns the exit code: 0 on success (and for --help), otherwise prints one
/// line "coopdyn: error: <problem>" to stderr and returns 2 for a usage or
/// config error, 1 for a model, task or output error. SIGINT, SIGTERM and
/// SIGHUP end the run at once with "coopdyn: interrupted", its temporary
/// files removed, and exit code 130, 143, 129 (interrupt.hpp).
int runApp(CLI::App& app, int argc, char** argv);

}  // namespace coopdyn::cli
