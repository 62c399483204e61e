#pragma once
/// @file tracking_simulation.hpp
/// @brief Closed-loop runs: a tracking controller (controllers.hpp) drives the
/// simulated formation (forward_simulation.hpp, CVODE) along a task's
/// reference wheel motion q_N(t) (task.hpp), from an offset start and with a
/// wrong model in the controller.
///
/// Needs the compiled part: link coopdyn::integrator. Like
/// forward_simulation.hpp it is not in the umbrella coopdyn.hpp.
///
/// Non-holonomy. The controllers track the wheel angles. Once they match the
/// reference, so do beta_j and phi (beta_j - r (alpha_1j - alpha_2j)/(2 l1)
/// and phi - (beta_1 + beta_2)/2 are constants of every motion, the same for
/// the reference and the run when they start with the same headings), but
/// x_M and y_M are integrals of the path: whatever distance the transient
/// rolled too much or too little stays as an offset of M from the reference
/// path. With the default 0.2 rad on every wheel that is 0.2 r = 1.65 cm
/// along the start heading, removed by nothing the wheel-space controller
/// can see.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "coopdyn/control/controllers.hpp"
#include "coopdyn/core/errors.hpp"
#include "coopdyn/simulation/forward_simulation.hpp"
#include "coopdyn/core/parameters.hpp"
#include "coopdyn/control/regressor.hpp"
#include "coopdyn/task/task.hpp"
#include "coopdyn/core/types.hpp"

namespace coopdyn {

/// The three tracking controllers.
enum class TrackingController { kComputedTorque, kSlotineLi, kAdaptiveSlotineLi };

/// "computed-torque", "slotine-li" or "adaptive-slotine-li".
inline const char* trackingControllerName(TrackingController c) {
  switch (c) {
    case TrackingController::kComputedTorque:
      return "computed-torque";
    case TrackingController::kSlotineLi:
      return "slotine-li";
    case TrackingController::kAdaptiveSlotineLi:
      return "adaptive-slotine-li";
  }
  return "?";
}

/// The controller of a name of trackingControllerName(); throws Error otherwise.
inline TrackingController parseTrackingController(const std::string& name) {
  for (TrackingController c : {TrackingController::kComputedTorque, TrackingController::kSlotineLi,
                               TrackingController::kAdaptiveSlotineLi}) {
    if (name == trackingControllerName(c)) return c;
  }
  throw Error("controller: unknown controller '" + name +
              "' (expected computed-torque, slotine-li or adaptive-slotine-li)");
}

/// Everything a closed-loop run needs besides the plant and the task.
/// Defaults: the documented experiment (every parameter 20 % wrong, the
/// adaptive controller's beam mass estimate at 0 kg, each wheel 0.2 rad and
/// 1 rad/s ahead of the reference at t = 0) with gains that meet 1e-3 rad
/// RMS on the default task.
struct TrackingOptions {
  TrackingController controller = TrackingController::kAdaptiveSlotineLi;
  double kp = 900.0;     ///< computed torque K_p (1/s^2), every wheel
  double kd = 60.0;      ///< computed torque K_d (1/s): critically damped at 30 rad/s
  double lambda = 20.0;  ///< Slotine-Li Lambda (1/s)
  double kD = 10.0;      ///< Slotine-Li K_D (N m s/rad)
  /// Adaptation gain: Gamma = gamma diag(theta_scale_k^2), theta_scale_k =
  /// |theta_k| of the controller's wrong model before the beam-mass override
  /// (1 in theta's unit where that is 0). gamma in 1/(J s).
  double gamma = 10.0;
  /// Every dynamic parameter of the controller's model off by this fraction
  /// (mistunedParameters(): r and l1 stay right).
  double parameterError = 0.2;
  /// The adaptive controller's initial beam mass estimate m0 (kg); NaN keeps
  /// the mistuned m0. Ignored by the fixed-model controllers.
  double beamMassEstimate = 0.0;
  double angleOffset = 0.2;  ///< q_N(0) - q_N_ref(0) on every wheel (rad)
  double speedOffset = 1.0;  ///< q_N_dot(0) - q_N_dot_ref(0) on every wheel (rad/s)
  double rate = 100.0;       ///< output samples per second (Hz)
  /// The controllers' rolling-resistance width (rad/s); NaN, the default,
  /// takes the plant's integrator.resistance_width. Another value breaks the
  /// exact cancellation of the resistance in the adaptive loop (controllers.hpp).
  double controllerResistanceWidth = std::numeric_limits<double>::quiet_NaN();
  /// CVODE settings. BDF: K_D over the smallest wheel-space inertia (the
  /// wheel-spin mode, Iz11) makes the loop stiff for Adams (default run at
  /// 1e-10: about 95 000 Adams steps against 3 500 BDF steps). The
  /// controllers' rolling-resistance width is the plant's,
  /// integrator.resistance_width, unless controllerResistanceWidth says
  /// otherwise, so the adaptive loop's V is exactly non-increasing
  /// (controllers.hpp).
  IntegratorOptions integrator = [] {
    IntegratorOptions o;
    o.method = IntegrationMethod::kBdf;
    o.relative_tolerance = 1e-10;
    o.absolute_tolerance = 1e-10;
    return o;
  }();

  /// Throws Error naming the first option out of range.
  void validate() const {
    const auto positive = [](const char* name, double v) {
      if (!std::isfinite(v) || !(v > 0.0)) {
        throw Error(std::string("tracking option ") + name + " = " + std::to_string(v) +
                    " must be finite and > 0");
      }
    };
    positive("kp", kp);
    positive("kd", kd);
    positive("lambda", lambda);
    positive("kD", kD);
    positive("gamma", gamma);
    positive("rate", rate);
    if (!std::isfinite(parameterError) || parameterError < 0.0 || parameterError >= 1.0) {
      throw Error("tracking option parameter_error = " + std::to_string(parameterError) +
                  " must be in [0, 1)");
    }
    if (!std::isnan(beamMassEstimate) && !(std::isfinite(beamMassEstimate) && beamMassEstimate >= 0.0)) {
      throw Error("tracking option beam_mass_estimate = " + std::to_string(beamMassEstimate) +
                  " must be >= 0 (or NaN to keep the mistuned m0)");
    }
    if (!std::isnan(controllerResistanceWidth) &&
        !(std::isfinite(controllerResistanceWidth) && controllerResistanceWidth >= 0.0)) {
      throw Error("tracking option controller_width = " + std::to_string(controllerResistanceWidth) +
                  " must be >= 0 (or NaN for the plant's)");
    }
    if (!std::isfinite(angleOffset)) throw Error("tracking option angle_offset must be finite");
    if (!std::isfinite(speedOffset)) throw Error("tracking option speed_offset must be finite");
  }
};

/// One output sample of a closed-loop run.
struct TrackingSample {
  double t = 0.0;              ///< time (s)
  Configuration qRef;          ///< reference q (9)
  WheelVector qNDotRef;        ///< reference wheel speeds (4, rad/s)
  Configuration q;             ///< the run's q (9)
  WheelVector qNDot;           ///< the run's wheel speeds (4, rad/s)
  WheelVector tau;             ///< the controller's torques (4, N m)
  DynamicParameters thetaHat;  ///< the adaptive estimate, or theta of a fixed model (10)
  /// V = s^T M_N s / 2 + theta_err^T Gamma^-1 theta_err / 2 (J) for the
  /// adaptive controller; s^T M_N s / 2 for the others.
  double lyapunov = 0.0;
};

/// A closed-loop run with what a test or a report needs.
struct TrackingResult {
  std::vector<TrackingSample> samples;
  DynamicParameters theta;          ///< the plant's true theta
  DynamicParameters gammaDiagonal;  ///< Gamma's diagonal (adaptive; else zeros)
  IntegratorStatistics statistics;
};

/// The controller's model of p under `o` (mistunedParameters), and for the
/// adaptive controller with m0 = beamMassEstimate.
inline Parameters trackingModel(const Parameters& p, const TrackingOptions& o, bool adaptive) {
  Parameters m = mistunedParameters(p, o.parameterError);
  if (adaptive && !std::isnan(o.beamMassEstimate)) m.m0 = o.beamMassEstimate;
  return m;
}

/// Runs the controller of `o` against the simulated formation with
/// parameters p along `task` from t = 0 to task.duration, sampled at o.rate.
/// The reference is the task's wheel motion (TrajectoryT::kinematics); the
/// start is the reference's q with o.angleOffset added to each wheel angle
/// and its wheel speeds plus o.speedOffset. CVODE restarts at the task's
/// profile breakpoints (where the reference jerk, so the torque's slope, jumps).
/// @throws ParameterError, TrajectoryError, Error (options), IntegratorError
inline TrackingResult simulateTracking(const Parameters& p, const Task& task, const TrackingOptions& o) {
  o.validate();
  p.validate();
  const double width =
      std::isnan(o.controllerResistanceWidth) ? o.integrator.resistance_width : o.controllerResistanceWidth;
  const Trajectory trajectory(p, task, o.integrator.resistance_width);
  const auto reference = [&trajectory](double t) {
    const FormationState s = trajectory.kinematics(t);
    WheelReference r;
    r.qN = wheelAngles(s.q);
    r.qN_dot = s.qN_dot;
    r.qN_ddot = s.qN_ddot;
    return r;
  };
  const bool adaptive = o.controller == TrackingController::kAdaptiveSlotineLi;
  const Parameters model = trackingModel(p, o, adaptive);
  const WheelVector lambda = WheelVector::Constant(o.lambda), kD = WheelVector::Constant(o.kD);

  TrackingResult result;
  result.theta = dynamicParameters(p);
  result.gammaDiagonal.setZero();
  const DynamicParameters scale = dynamicParameters(mistunedParameters(p, o.parameterError)).cwiseAbs();
  for (int k = 0; k < kNumDynamicParameters; ++k) {
    result.gammaDiagonal(k) = o.gamma * (scale(k) > 0.0 ? scale(k) * scale(k) : 1.0);
  }
  const AdaptiveSlotineLi adaptiveController(p, lambda, kD, result.gammaDiagonal, width);

  ForwardSimulator sim = [&]() -> ForwardSimulator {
    switch (o.controller) {
      case TrackingController::kComputedTorque: {
        const ComputedTorque ct(model, WheelVector::Constant(o.kp), WheelVector::Constant(o.kd), width);
        return ForwardSimulator(
            p,
            [ct, reference](double t, const Configuration& q, const WheelVector& u) {
              return ct.torque(q, u, reference(t));
            },
            o.integrator);
      }
      case TrackingController::kSlotineLi: {
        const SlotineLi sl(model, lambda, kD, width);
        return ForwardSimulator(
            p,
            [sl, reference](double t, const Configuration& q, const WheelVector& u) {
              return sl.torque(q, u, reference(t));
            },
            o.integrator);
      }
      case TrackingController::kAdaptiveSlotineLi:
      default:
        return ForwardSimulator(
            p,
            [adaptiveController, reference](double t, const Configuration& q, const WheelVector& u,
                                            const ControllerState& z, ControllerState& z_dot) {
              const AdaptiveSlotineLi::Output out =
                  adaptiveController.evaluate(q, u, reference(t), DynamicParameters(z));
              z_dot = out.thetaHatDot;
              return out.tau;
            },
            kNumDynamicParameters, o.integrator);
    }
  }();

  const BreakpointsT<double>& breaks = trajectory.path().breakpoints();
  std::vector<double> breakpoints(breaks.t.begin(), breaks.t.begin() + breaks.count);
  sim.setBreakpoints(breakpoints);

  const FormationState start = trajectory.kinematics(0.0);
  Configuration q0 = start.q;
  for (int c : {kAlpha11, kAlpha21, kAlpha12, kAlpha22}) q0(c) += o.angleOffset;
  const WheelVector u0 = start.qN_dot + WheelVector::Constant(o.speedOffset);
  const DynamicParameters thetaModel = dynamicParameters(model);
  if (adaptive) {
    sim.reset(0.0, q0, u0, ControllerState(thetaModel));
  } else {
    sim.reset(0.0, q0, u0);
  }
  const double duration = task.duration;
  sim.setStopTime(duration);

  const long n = trajectory.sampleCount(o.rate);
  result.samples.reserve(static_cast<std::size_t>(n));
  for (long k = 0; k < n; ++k) {
    const double t = std::min(static_cast<double>(k) / o.rate, duration);
    const SimulationSample s = sim.advance(t);
    const FormationState ref = trajectory.kinematics(t);
    TrackingSample out;
    out.t = t;
    out.qRef = ref.q;
    out.qNDotRef = ref.qN_dot;
    out.q = s.q;
    out.qNDot = s.qN_dot;
    out.tau = s.tau;
    out.thetaHat = adaptive ? DynamicParameters(s.z) : thetaModel;
    WheelReference r;
    r.qN = wheelAngles(ref.q);
    r.qN_dot = ref.qN_dot;
    r.qN_ddot = ref.qN_ddot;
    if (adaptive) {
      out.lyapunov = adaptiveController.lyapunov(p, s.q, s.qN_dot, r, out.thetaHat);
    } else {
      const WheelVector sv = slidingTerms(s.q, s.qN_dot, r, lambda).s;
      out.lyapunov = 0.5 * sv.dot(projectedMassMatrix(p, s.q) * sv);
    }
    result.samples.push_back(out);
  }
  result.statistics = sim.statistics();
  return result;
}

/// Summary figures of a run: the RMS and largest wheel-angle error over
/// t >= from (rad, over all four wheels), and M's final distance from the
/// reference (m).
struct TrackingSummary {
  double rmsAngleError = 0.0;
  double maxAngleError = 0.0;
  double finalPositionError = 0.0;
  /// max_k V(t_k+1) - V(t_k) (J): <= 0 when V never increases between samples.
  double largestLyapunovIncrease = -std::numeric_limits<double>::infinity();
};

/// Summarises samples over t >= from (s).
inline TrackingSummary summarizeTracking(const std::vector<TrackingSample>& samples, double from) {
  TrackingSummary out;
  double sum = 0.0;
  long count = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const TrackingSample& s = samples[k];
    if (k > 0)
      out.largestLyapunovIncrease =
          std::max(out.largestLyapunovIncrease, s.lyapunov - samples[k - 1].lyapunov);
    if (s.t < from) continue;
    const WheelVector e = wheelAngles(s.q) - wheelAngles(s.qRef);
    sum += e.squaredNorm();
    count += kNumWheels;
    out.maxAngleError = std::max(out.maxAngleError, e.cwiseAbs().maxCoeff());
  }
  out.rmsAngleError = count > 0 ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
  if (!samples.empty()) {
    const TrackingSample& last = samples.back();
    out.finalPositionError = std::hypot(last.q(kXM) - last.qRef(kXM), last.q(kYM) - last.qRef(kYM));
  }
  return out;
}

}  // namespace coopdyn
