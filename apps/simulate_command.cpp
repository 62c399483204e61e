// `coopdyn simulate`: forward dynamics of the configured task with SUNDIALS
// CVODE (coopdyn::ForwardSimulator). From the task's initial state, the
// formation is driven open loop by wheel torques that are either
//   - the task's analytic inverse dynamics (eq. 4.4), evaluated at every
//     right-hand-side call: no sampling error (the default), or
//   - read from a CSV written by `coopdyn inverse` (--torques FILE) and
//     interpolated between its samples (--interpolation hermite|linear).
// Writes one CSV row per sample at --rate: the state columns of `coopdyn
// inverse` (t .. ddalpha_22), then the torques applied and E; prints the run
// statistics and the deviation from the task's own trajectory.
//
// --plant (or --model) M: the plant is the registered model M (the paper's
// by default); the analytic torques are then M's (zero internal force where
// it has one), and for a model with internal forces (the pinned beam) the CSV
// adds the forward dynamics' internal forces and the speed residuals.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli_options.hpp"
#include "commands.hpp"
#include "coopdyn/models/formation_configuration.hpp"
#include "coopdyn/models/model_options.hpp"
#include "coopdyn/models/registry.hpp"
#include "coopdyn/simulation/forward_simulation.hpp"
#include "coopdyn/task/task.hpp"
#include "csv_writer.hpp"
#include "limit_options.hpp"
#include "motion_options.hpp"

namespace coopdyn::cli {

namespace {

/// A torque file cannot be read or does not fit the task. The message names
/// the file, the line and the problem.
class TorqueFileError : public coopdyn::Error {
 public:
  using coopdyn::Error::Error;
};

const char* const kTorqueColumns[kNumWheels] = {"tau_11", "tau_21", "tau_12", "tau_22"};

/// Wheel torques sampled at increasing times, interpolated between samples.
///
/// hermite (the default): piecewise cubic Hermite, C1, with the slope at each
/// sample the derivative of the parabola through it and its two neighbours
/// (one-sided parabola at the two ends), so quadratics are reproduced exactly
/// and the error is O(h^3) for a smooth schedule of step h; no slope limiting
/// (torques are not required to be monotone). At a sample that is one of the
/// task's knots, where the torque's slope jumps, each side gets its own
/// one-sided slope, so the kink is kept instead of smeared over two
/// intervals (an O(h^2) error). linear: piecewise linear, C0, error O(h^2),
/// and a kink at every sample that CVODE pays for in steps. Outside the
/// samples the end values are held (the simulator's stop time keeps it from
/// asking).
class TorqueSchedule {
 public:
  enum class Scheme { kLinear, kHermite };

  TorqueSchedule(std::vector<double> t, std::vector<WheelVector> tau, Scheme scheme,
                 const std::vector<double>& knots)
      : t_(std::move(t)),
        tau_(std::move(tau)),
        left_(tau_.size(), WheelVector::Zero()),
        right_(tau_.size(), WheelVector::Zero()),
        scheme_(scheme) {
    const std::size_t n = t_.size();
    if (scheme_ != Scheme::kHermite || n < 2) return;
    if (n == 2) {
      left_[0] = right_[0] = left_[1] = right_[1] = secant(0);
      return;
    }
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double h0 = t_[i] - t_[i - 1], h1 = t_[i + 1] - t_[i];
      left_[i] = right_[i] = (h1 * secant(i - 1) + h0 * secant(i)) / (h0 + h1);
    }
    left_[0] = right_[0] = forwardSlope(0);
    left_[n - 1] = right_[n - 1] = backwardSlope(n - 1);
    for (const double knot : knots) {
      const auto it = std::lower_bound(t_.begin(), t_.end(), knot - 1e-9 * std::max(1.0, std::abs(knot)));
      if (it == t_.end() || std::abs(*it - knot) > 1e-9 * std::max(1.0, std::abs(knot))) continue;
      const std::size_t i = static_cast<std::size_t>(it - t_.begin());
      if (i >= 2) left_[i] = backwardSlope(i);
      if (i + 2 < n) right_[i] = forwardSlope(i);
    }
  }

  WheelVector operator()(double t) const {
    if (t <= t_.front()) return tau_.front();
    if (t >= t_.back()) return tau_.back();
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
    const double h = t_[i + 1] - t_[i];
    const double s = (t - t_[i]) / h;
    if (scheme_ == Scheme::kLinear) return (1 - s) * tau_[i] + s * tau_[i + 1];
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * tau_[i] + (s3 - 2 * s2 + s) * h * right_[i] +
           (3 * s2 - 2 * s3) * tau_[i + 1] + (s3 - s2) * h * left_[i + 1];
  }

  double front() const { return t_.front(); }
  double back() const { return t_.back(); }
  std::size_t size() const { return t_.size(); }

 private:
  WheelVector secant(std::size_t i) const { return (tau_[i + 1] - tau_[i]) / (t_[i + 1] - t_[i]); }
  // Slope at t_i of the parabola through samples i, i+1, i+2.
  WheelVector forwardSlope(std::size_t i) const {
    const double a0 = t_[i + 1] - t_[i], a1 = t_[i + 2] - t_[i + 1];
    return ((2 * a0 + a1) * secant(i) - a0 * secant(i + 1)) / (a0 + a1);
  }
  // Slope at t_i of the parabola through samples i-2, i-1, i.
  WheelVector backwardSlope(std::size_t i) const {
    const double b0 = t_[i] - t_[i - 1], b1 = t_[i - 1] - t_[i - 2];
    return ((2 * b0 + b1) * secant(i - 1) - b0 * secant(i - 2)) / (b0 + b1);
  }

  std::vector<double> t_;
  std::vector<WheelVector> tau_;
  std::vector<WheelVector> left_, right_;  // slopes used on the interval ending / starting at each sample
  Scheme scheme_;
};

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

/// Reads the columns t and tau_11 .. tau_22 (by name, any order, other
/// columns ignored) of a CSV such as `coopdyn inverse` writes.
TorqueSchedule readTorqueFile(const std::string& path, TorqueSchedule::Scheme scheme,
                              const std::vector<double>& knots) {
  if (const std::string kind = irregularInputFile(path); !kind.empty()) {
    throw TorqueFileError("torque file " + path + ": it is " + kind + ", not a CSV file");
  }
  std::ifstream in(path);
  if (!in) throw TorqueFileError("torque file " + path + ": cannot be opened");
  const auto fail = [&](long line, const std::string& problem) -> TorqueFileError {
    return TorqueFileError("torque file " + path + ", line " + std::to_string(line) + ": " + problem);
  };
  std::string line;
  if (!std::getline(in, line)) throw fail(1, "empty, expected a header row");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = splitCsvLine(line);
  const auto column = [&](const std::string& name) -> std::size_t {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw fail(1, "no column \"" + name + "\" in the header");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t it = column("t");
  std::size_t itau[kNumWheels];
  for (int i = 0; i < kNumWheels; ++i) itau[i] = column(kTorqueColumns[i]);

  std::vector<double> times;
  std::vector<WheelVector> torques;
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = splitCsvLine(line);
    if (fields.size() != header.size()) {
      throw fail(number,
                 std::to_string(fields.size()) + " fields, the header has " + std::to_string(header.size()));
    }
    const auto value = [&](std::size_t k) {
      const char* begin = fields[k].c_str();
      char* end = nullptr;
      const double x = std::strtod(begin, &end);
      if (end == begin || *end != '\0' || !std::isfinite(x)) {
        throw fail(number, "column \"" + header[k] + "\": \"" + fields[k] + "\" is not a finite number");
      }
      return x;
    };
    const double t = value(it);
    if (!times.empty() && !(t > times.back())) {
      throw fail(number, "t = " + formatDouble(t) + " does not increase (previous " +
                             formatDouble(times.back()) + ")");
    }
    if (!times.empty() && t - times.back() < kShortestTimeStep) {
      throw fail(number, "t = " + formatDouble(t) + " is less than " + formatShortest(kShortestTimeStep) +
                             " s after the previous sample (" + formatDouble(times.back()) +
                             "): a step no wheel drive follows");
    }
    WheelVector tau;
    for (int i = 0; i < kNumWheels; ++i) tau(i) = value(itau[i]);
    times.push_back(t);
    torques.push_back(tau);
  }
  if (times.size() < 2) throw fail(number, "fewer than two samples");
  return TorqueSchedule(std::move(times), std::move(torques), scheme, knots);
}

struct SimulateOptions {
  ParameterOptions params;
  TaskOptions task;
  ConfigFileOptions config;
  OptionList own;
  OutputOptions output;
  std::string torques;  // empty: the task's analytic inverse dynamics
  std::string interpolation = "hermite";
  std::string method = integrationMethodName(IntegrationMethod::kAdams);
  std::string model = "paper";  // the plant, a registered model's name
  ModelParameterOptions modelParameters;
  std::string plant;  // the same as --model; empty: not given
  CLI::Option* modelOption = nullptr;
  CLI::Option* plantOption = nullptr;
  double stabilization = kDefaultConstraintStabilization;  // used only when given
  CLI::Option* stabilizationOption = nullptr;
  IntegratorOptions integrator;
  StepBudgetOption budget;
  bool quiet = false;
  MotionOptions motion;  // --path, --trajectory, --formation_angle, --beam_angle
  LimitOptions limits;   // --tau_max, --wheel_speed_max, --mu, --report-violations
  double mu = std::numeric_limits<double>::infinity();
  CLI::Option* muOption = nullptr;
};

/// M's distance (m) from the nearest point of the reference's path over
/// [start, start + duration], sampled at 1 kHz.
template <typename Kinematics>
double distanceFromPath(const Kinematics& kinematics, double start, double duration, double x, double y) {
  const long n = sampleCount(duration, 1000.0);
  double best = std::numeric_limits<double>::infinity();
  for (long k = 0; k < n; ++k) {
    const Configuration q = kinematics(start + static_cast<double>(k) / 1000.0).q;
    best = std::min(best, std::hypot(q(kXM) - x, q(kYM) - y));
  }
  return best;
}

/// The state columns of `coopdyn inverse` (t .. ddalpha_22, with the
/// model's coordinates), then the torques and E, then for a model with
/// internal forces those of the forward dynamics and the speed residuals
/// (internal_force, speed_residual for one; numbered from 1 for more).
template <typename Model>
std::vector<std::string> simulateColumns() {
  std::vector<std::string> c = {"t"};
  for (const char* name : coordinateNames<Model>()) c.emplace_back(name);
  for (const char* name : {"dalpha_11", "dalpha_21", "dalpha_12", "dalpha_22", "ddalpha_11", "ddalpha_21",
                           "ddalpha_12", "ddalpha_22", "tau_11", "tau_21", "tau_12", "tau_22", "E"}) {
    c.emplace_back(name);
  }
  constexpr int m = Model::kNumInternalForces;
  for (const char* name : {"internal_force", "speed_residual"}) {
    for (int k = 0; k < m; ++k)
      c.push_back(m == 1 ? std::string(name) : name + ("_" + std::to_string(k + 1)));
  }
  return c;
}

/// What the run needs of its plant's model: the analytic torques, the
/// start, the largest constraint residual |J q_dot| of a sample and, for a
/// model whose forces report it (mu_ij), the friction demand of a sample.
struct PlantTools {
  TorqueFunction analytic;
  std::string source;
  PlantConfiguration q0;
  std::function<double(const SimulationSample&)> constraintResidual;
  std::function<WheelVector(const SimulationSample&)> frictionDemand;  // empty: the model reports none
};

/// The tools of the plant Model on the reference `kinematics` (the task's or
/// the user's motion, `what` names it), which starts at `start` (s).
/// `kinematics` must outlive the tools.
template <typename Model>
PlantTools plantTools(const Parameters& p, const std::function<FormationState(double)>& kinematics,
                      double start, const char* what, const IntegratorOptions& integrator) {
  using Forces = typename ModelTraits<Model>::Forces;
  const Model model = Model::unchecked(p);
  typename Model::Options options{};
  options.resistance_width = integrator.resistance_width;  // the default allocation: zero internal force
  PlantTools tools;
  tools.analytic = [&kinematics, &p, model, options](double t, const PlantConfiguration&,
                                                     const WheelVector&) {
    const FormationState s = kinematics(t);
    return model.at(formationConfiguration<Model>(p, s.q), s.qN_dot).inverseDynamics(s.qN_ddot, options);
  };
  tools.source = std::string("the ") + what + "'s analytic inverse dynamics of the " +
                 modelDescription(ModelTraits<Model>::kName) +
                 (Model::kNumInternalForces > 0 ? " (zero internal force)" : "");
  tools.q0 = formationConfiguration<Model>(p, kinematics(start).q);
  tools.constraintResidual = [model](const SimulationSample& s) {
    const typename Model::Configuration q = s.q;
    const auto state = model.at(q, s.qN_dot);
    return state.constraintResidual(state.generalizedVelocity()).cwiseAbs().maxCoeff();
  };
  // The friction demand's entries of Forces::names(), in wheel order.
  std::array<int, kNumWheels> columns{};
  int found = 0;
  for (int i = 0; i < kNumWheels; ++i) {
    const std::string name = std::string("mu_") + kWheelNames[i];
    for (int k = 0; k < Forces::kSize; ++k) {
      if (name == Forces::names()[static_cast<std::size_t>(k)]) {
        columns[static_cast<std::size_t>(i)] = k;
        ++found;
      }
    }
  }
  if (found == kNumWheels) {
    tools.frictionDemand = [model, options, columns](const SimulationSample& s) {
      const typename Model::Configuration q = s.q;
      const auto state = model.at(q, s.qN_dot);
      // The forces at the run's own internal force, where the model has one.
      const auto forces = [&] {
        if constexpr (Model::kNumInternalForces == 0) {
          return state.forces(s.qN_ddot, options).values();
        } else {
          static_assert(Model::kNumInternalForces == 1, "the forces take one internal force");
          static_cast<void>(options);  // captured for the other branch
          return state.forces(s.qN_ddot, s.internal_forces(0)).values();
        }
      }();
      WheelVector mu;
      for (int i = 0; i < kNumWheels; ++i) mu(i) = forces(columns[static_cast<std::size_t>(i)]);
      return mu;
    };
  }
  return tools;
}

void runSimulate(SimulateOptions& o) {
  Parameters p = o.params.resolve();
  const Task task = o.task.resolve();
  const double rate = o.task.rate();
  IntegratorOptions options = o.integrator;
  options.method = parseIntegrationMethod(o.method);
  if (o.plantOption->count() > 0) {
    if (o.modelOption->count() > 0 && o.model != o.plant) {
      throw ParameterError("plant", "'" + o.plant + "' and --model '" + o.model + "' name the plant twice");
    }
    o.model = o.plant;
  }
  options.model = o.model;
  // The model by name (UnknownModelError lists the registered ones), and its
  // own options: refused by a model without them.
  visitModel(options.model, [](auto) {});
  if (o.stabilizationOption->count() > 0) {
    requireModelOption(options.model, "constraint_stabilization");
    options.constraint_stabilization = o.stabilization;
  }
  o.modelParameters.apply(options.model, p);
  const int internalForces =
      visitModel(options.model, [](auto tag) { return decltype(tag)::Model::kNumInternalForces; });
  o.limits.resolve(p);
  if (o.muOption->count() > 0) {
    requireModelOption(options.model, "mu");
    if (!isFinitePositive(o.mu)) {
      throw ParameterError("mu", mustBeFinitePositive(o.mu) + " (the friction coefficient available)");
    }
  }
  // The user's path or trajectory, if given (else the velocity-profile task).
  const std::unique_ptr<UserMotion> motion = o.motion.resolve(p, task, rate);
  const double start = motion ? motion->start() : 0.0;
  // The analytic torques use the integrator's resistance law, so that they
  // reproduce the task exactly (up to the integration error).
  const double duration = motion ? motion->end() - start : task.duration;
  // The cheap checks before the path's quadrature: the sample count, the
  // output files (created, so a bad path fails now) and the free space.
  const long n = sampleCount(duration, rate);
  options.max_total_steps = o.budget.resolve(duration, rate, motion ? motion->restartSteps() : 0);
  const std::vector<std::string> columns =
      visitModel(options.model, [](auto tag) { return simulateColumns<typename decltype(tag)::Model>(); });
  const std::unique_ptr<AtomicFile> savedConfig =
      stageSavedConfig(o.config, "simulate", o.params, o.task, o.own);
  CsvWriter csv(o.output.out, columns);
  csv.requireSpaceFor(n, o.output.force);
  std::optional<Trajectory> trajectoryStore;
  if (!motion) trajectoryStore.emplace(p, task, options.resistance_width);
  // The reference motion's kinematics at t: the task's or the user's.
  const std::function<FormationState(double)> kinematics = [&](double t) {
    return motion ? motion->kinematics(t) : trajectoryStore->kinematics(t);
  };
  if (motion) {
    // The model must be able to follow the motion (every sample).
    for (long k = 0; k < n; ++k) {
      PathMotionState state;
      motion->kinematics(start + static_cast<double>(k) / rate, &state);
      UserMotion::requireFollowable(options.model, state);
    }
  }

  // CVODE restarts at the profiles' knots, where the torques' slope jumps.
  std::vector<double> breakpoints;
  if (motion) {
    breakpoints = motion->breakpoints();
  } else {
    const Breakpoints& knots = trajectoryStore->path().breakpoints();
    breakpoints.assign(knots.t.begin(), knots.t.begin() + knots.count);
  }

  const PlantTools tools = visitModel(options.model, [&](auto tag) {
    return plantTools<typename decltype(tag)::Model>(p, kinematics, start, motion ? "motion" : "task",
                                                     options);
  });
  TorqueFunction torque;
  std::string source;
  if (o.torques.empty()) {
    torque = tools.analytic;
    source = tools.source;
  } else {
    const auto scheme =
        o.interpolation == "linear" ? TorqueSchedule::Scheme::kLinear : TorqueSchedule::Scheme::kHermite;
    auto schedule = std::make_shared<const TorqueSchedule>(readTorqueFile(o.torques, scheme, breakpoints));
    const double slack = 1e-9 * std::max(1.0, duration);
    if (schedule->front() > start + slack || schedule->back() < start + duration - slack) {
      throw TorqueFileError("torque file " + o.torques + " covers [" + formatDouble(schedule->front()) +
                            ", " + formatDouble(schedule->back()) + "] s, the task runs [" +
                            formatDouble(start) + ", " + formatDouble(start + duration) + "] s");
    }
    // Linear interpolation puts a kink at every sample, and each costs CVODE
    // about 4 steps (84 381 steps for the default task's 20 001 samples).
    if (scheme == TorqueSchedule::Scheme::kLinear) {
      options.max_total_steps = o.budget.resolve(
          duration, rate, 5 * static_cast<long>(schedule->size()) + (motion ? motion->restartSteps() : 0));
    }
    torque = [schedule](double t, const PlantConfiguration&, const WheelVector&) { return (*schedule)(t); };
    source = o.torques + " (" + std::to_string(schedule->size()) + " samples, " + o.interpolation + ")";
  }

  // Sample k at k / rate, computed as it is reached (no table of n times).
  const auto sampleTime = [rate, start](long k) { return start + static_cast<double>(k) / rate; };
  const double lastTime = sampleTime(n - 1);

  const FormationState initial = kinematics(start);
  ForwardSimulator simulator(p, torque, options);
  simulator.setBreakpoints(breakpoints);
  simulator.reset(start, tools.q0, initial.qN_dot);
  simulator.setStopTime(lastTime);
  LimitMonitor limits(o.limits, o.mu, o.muOption->count() > 0);

  double position = 0.0, angle = 0.0, speed = 0.0, residual = 0.0, constraint = 0.0;
  // M's distance from the task's M and the beam's angle error at 4, 6, 8 s
  // and the end (the times of the MuJoCo comparison runs of the pinned beam).
  struct Checkpoint {
    double t, distance, path, beam;
  };
  std::vector<Checkpoint> checkpoints;
  for (const double c : {4.0, 6.0, 8.0}) {
    if (c < duration) checkpoints.push_back({start + c, -1.0, -1.0, 0.0});
  }
  checkpoints.push_back({lastTime, -1.0, -1.0, 0.0});
  const auto begin = std::chrono::steady_clock::now();
  for (long k = 0; k < n; ++k) {
    const double t = sampleTime(k);
    const SimulationSample s = simulator.advance(t);
    csv.add(t);
    for (int i = 0; i < s.q.size(); ++i) csv.add(s.q(i));
    for (int i = 0; i < kNumWheels; ++i) csv.add(s.qN_dot(i));
    for (int i = 0; i < kNumWheels; ++i) csv.add(s.qN_ddot(i));
    for (int i = 0; i < kNumWheels; ++i) csv.add(s.tau(i));
    csv.add(s.energy);
    for (int i = 0; i < s.internal_forces.size(); ++i) csv.add(s.internal_forces(i));
    for (int i = 0; i < s.speed_residual.size(); ++i) {
      csv.add(s.speed_residual(i));
      residual = std::max(residual, std::abs(s.speed_residual(i)));
    }
    if (internalForces > 0) constraint = std::max(constraint, tools.constraintResidual(s));
    csv.endRow();
    const bool checkFriction = o.muOption->count() > 0 && tools.frictionDemand;
    const WheelVector demand = checkFriction ? tools.frictionDemand(s) : WheelVector::Zero();
    limits.sample(t, s.tau, s.qN_dot, checkFriction ? &demand : nullptr);
    const FormationState ref = kinematics(t);
    const Configuration e = s.q.head<kNumCoordinates>() - ref.q;
    for (Checkpoint& c : checkpoints) {
      if (c.distance < 0.0 && t >= c.t - 0.5 / rate) {
        c.t = t;
        c.distance = std::hypot(e(kXM), e(kYM));
        c.path = distanceFromPath(kinematics, start, duration, s.q(kXM), s.q(kYM));
        c.beam = e(kPhi);
      }
    }
    position = std::max({position, std::abs(e(kXM)), std::abs(e(kYM))});
    angle = std::max(angle, e.tail<7>().cwiseAbs().maxCoeff());
    speed = std::max(speed, (s.qN_dot - ref.qN_dot).cwiseAbs().maxCoeff());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  const IntegratorStatistics st = simulator.statistics();

  limits.finish();
  commitTogether({&csv.finish(), savedConfig.get()});

  if (!o.quiet) {
    std::printf("coopdyn simulate: %s, %ld samples over [0, %g] s to %s; torques: %s\n",
                modelDescription(options.model).c_str(), n, duration, o.output.out.c_str(), source.c_str());
    std::printf(
        "  CVODE %s, rtol %g, atol %g, resistance width %g rad/s: %ld steps, %ld rhs calls, "
        "%ld error-test failures, %.3f s\n",
        o.method.c_str(), options.relative_tolerance, options.absolute_tolerance, options.resistance_width,
        st.steps, st.rhs_evaluations + st.rhs_evaluations_for_jacobian, st.error_test_failures, seconds);
    std::printf(
        "  deviation from the task's trajectory: %.3g m (x_M, y_M), %.3g rad (angles), %.3g rad/s "
        "(wheel speeds)\n",
        position, angle, speed);
    for (const Checkpoint& c : checkpoints) {
      std::printf(
          "  at t = %g s: M %.3g m from the task's M (%.3g m from its path), beam angle error %.3g rad\n",
          c.t, c.distance, c.path, c.beam);
    }
    if (internalForces > 0) {
      std::printf(
          "  rolling constraints (by construction + Baumgarte, k = %g 1/s): max |speed residual| %.3g m/s, "
          "max |J q_dot| %.3g\n",
          options.constraint_stabilization.value_or(kDefaultConstraintStabilization), residual, constraint);
    }
    if (motion) std::printf("  motion: %s\n", motion->description().c_str());
    limits.print(stdout);
  }
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "simulate",
      "forward dynamics (SUNDIALS CVODE) from the task's initial state, driven open loop by the task's "
      "analytic inverse-dynamics torques or by a torque CSV from `coopdyn inverse`; writes CSV. "
      "No options: the default task, which it reproduces (the round trip).");
  auto o = std::make_shared<SimulateOptions>();
  o->params.add(*sub);
  o->task.add(*sub);
  o->config.add(*sub);
  o->output.add(*sub, "simulate.csv");
  OptionList& own = o->own = OptionList(*sub, "Simulation");
  IntegratorOptions& i = o->integrator;
  own.addDerived("torques", o->torques,
                 "torque CSV (columns t, tau_11, tau_21, tau_12, tau_22, e.g. from `coopdyn inverse`); "
                 "default: the task's analytic inverse dynamics, evaluated at every step");
  own.add("interpolation", o->interpolation,
          "between the torque file's samples: hermite (C1 cubic, slopes from the parabola through "
          "three samples, O(h^3)) or linear (O(h^2))")
      ->check(CLI::IsMember({"hermite", "linear"}));
  o->modelOption =
      own.add("model", o->model,
              "the plant, one of " + modelNameList() +
                  ": paper (the paper's model), pinned (the beam on a pin above each robot's axle midpoint); "
                  "the analytic torques are the chosen model's")
          ->check(registeredModel());
  o->plantOption =
      own.addDerived("plant", o->plant, "the plant, as --model (give one of them)")->check(registeredModel());
  o->stabilizationOption =
      own.addOptional("constraint_stabilization", o->stabilization,
                      "models with speed residuals (" + modelsWithOption("constraint_stabilization") +
                          "): Baumgarte's k (1/s) that makes a speed residual decay as exp(-k t); default " +
                          formatDouble(kDefaultConstraintStabilization));
  o->modelParameters.add(own);
  own.add("method", o->method, "adams (non-stiff, fixed-point iteration) or bdf (dense Newton)")
      ->check(CLI::IsMember(integrationMethodNames()));
  own.add("rtol", i.relative_tolerance, "CVODE relative tolerance");
  own.add("atol", i.absolute_tolerance, "CVODE absolute tolerance");
  o->budget.add(own);
  own.add("max_step", i.max_step, "largest step size (s), 0 = no limit");
  own.add("initial_step", i.initial_step, "first step size (s), 0 = CVODE's estimate");
  own.add("resistance_width", i.resistance_width,
          "rolling-resistance regularisation sign(w) ~ tanh(w / width) (rad/s), 0 = exact sign; "
          "the analytic torques use the same law. `coopdyn inverse` uses the exact sign unless given "
          "the same --resistance_width: the exact sign cannot be followed from rest (stiction), near "
          "rest the two laws differ by up to N f, and an open-loop run amplifies that");
  sub->add_flag("--quiet", o->quiet, "do not print the run summary")
      ->configurable(false)
      ->group("Simulation");
  o->motion.add(own);
  o->limits.add(own, *sub);
  o->muOption =
      own.addOptional("mu", o->mu,
                      "plants that report the friction demand (" + modelsWithOption("mu") +
                          "): the friction coefficient available; a run whose friction demand exceeds it "
                          "anywhere is refused (no CSV) unless --report-violations");
  sub->callback([o] { runSimulate(*o); });
}

}  // namespace coopdyn::cli
