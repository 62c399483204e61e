#pragma once
/// @file planner.hpp
/// @brief The time-optimal speed along a fixed path, from rest to rest, by
/// reachability analysis (TOPP-RA: H. Pham, Q.-C. Pham, "A new approach to
/// time-optimal path parameterization based on reachability analysis", IEEE
/// T-RO 34(3), 2018; docs/planning.md):
/// 1. the path coefficients a, b, c at each gridpoint from the model's own
///    evaluations (path_coefficients.hpp), and the constraint rows
///    (stage_constraints.hpp);
/// 2. the controllable sets K_i backwards (reachability.hpp);
/// 3. forwards from rest, the greatest u_i at x_i that keeps
///    x_{i+1} = x_i + 2 delta_i u_i in K_{i+1} (the greedy step of TOPP-RA,
///    time-optimal for the discretised problem);
/// 4. the times t_{i+1} = t_i + 2 delta_i / (s_dot_i + s_dot_{i+1}) (constant
///    s_ddot between gridpoints) and the limit active at each gridpoint.
///
///     const coopdyn::PaperModel model(p);
///     coopdyn::plan::PathPlanner<coopdyn::PaperModel> planner(model, limits);
///     const coopdyn::plan::Plan& result = planner.plan(path, 1000);  // path: length(), at(s)
///
/// The planner written once for every model: only ModelQuantities<Model>
/// knows the model. Its storage is allocated by the first plan() of a grid
/// size and reused; plan() allocates nothing more. It throws TrajectoryError
/// when no motion from rest to rest meets the limits.

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "coopdyn/core/errors.hpp"
#include "coopdyn/plan/limits.hpp"
#include "coopdyn/plan/model_quantities.hpp"
#include "coopdyn/plan/path_coefficients.hpp"
#include "coopdyn/plan/reachability.hpp"
#include "coopdyn/plan/stage_constraints.hpp"

namespace coopdyn {
namespace plan {

/// A planned motion along the path, per gridpoint i = 0 .. n-1.
struct Plan {
  std::vector<double> s;               ///< arc length s_i (m)
  std::vector<double> s_dot;           ///< path speed s_dot_i (m/s); 0 at both ends
  std::vector<double> s_ddot;          ///< s_ddot on [s_i, s_{i+1}] (m/s^2); 0 at the last gridpoint
  std::vector<double> t;               ///< time t_i (s); t_{n-1} is the duration
  std::vector<ActiveLimit> limit;      ///< what sets u_i at gridpoint i (kEnd at the last)
  std::vector<Interval> controllable;  ///< K_i in s_dot^2 ((m/s)^2)
  Discretization discretization = Discretization::kCollocation;

  /// The number of gridpoints.
  int size() const noexcept { return static_cast<int>(s.size()); }
  /// The duration t_{n-1} (s).
  double duration() const noexcept { return t.empty() ? 0.0 : t.back(); }
};

/// Relative slack below which a row counts as active (rows are divided by their limits).
constexpr double kActiveSlack = 1e-9;

/// The planner for one model and one set of limits.
template <typename Model>
class PathPlanner {
 public:
  using Quantities = ModelQuantities<Model>;
  using Coefficients = PathCoefficientsT<Quantities::kSize>;
  using ModelOptions = typename Quantities::Options;

  /// Validates the limits (PlanLimits::validate() throws ParameterError). The
  /// model must outlive the planner.
  PathPlanner(const Model& model, const PlanLimits& limits, const ModelOptions& options = ModelOptions{})
      : model_(&model), limits_(validated(limits)), options_(options), friction_(limits_) {}

  /// Plans the fastest rest-to-rest motion along `path` (length() (m), at(s)
  /// -> WheelPathPointT) on `gridpoints` equally spaced gridpoints (>= 2). Throws
  /// TrajectoryError if no motion meets the limits (naming the arc length and
  /// the limit) and std::invalid_argument for fewer than two gridpoints.
  template <typename Geometry>
  const Plan& plan(const Geometry& path, int gridpoints,
                   Discretization discretization = Discretization::kCollocation) {
    computeCoefficients(path, gridpoints);
    buildStages(discretization);
    solve();
    return plan_;
  }

  /// Step 1 alone: the coefficients of every gridpoint (coefficients()).
  template <typename Geometry>
  void computeCoefficients(const Geometry& path, int gridpoints) {
    if (gridpoints < 2) throw std::invalid_argument("plan: at least 2 gridpoints are needed");
    const double length = path.length();
    coefficients_.resize(gridpoints);
    grid_.s.resize(gridpoints);
    for (int i = 0; i < gridpoints; ++i) {
      const double s = i + 1 == gridpoints ? length : length * i / (gridpoints - 1);
      grid_.s[i] = s;
      coefficients_[i] = pathCoefficients(*model_, path.at(s), options_);
    }
  }

  /// Step 1's rows under a discretisation (after computeCoefficients()).
  void buildStages(Discretization discretization) {
    const int n = static_cast<int>(coefficients_.size());
    grid_.resize(n, rowsPerStage(limits_, Quantities::kHasGroundForces, discretization));  // keeps s
    plan_.discretization = discretization;
    for (int i = 0; i < n; ++i) {
      const double rate = coefficients_[i].wheel_rate;
      if (std::isfinite(limits_.wheel_speed_max) && rate > 0.0) {
        const double speed = limits_.wheel_speed_max / rate;
        if (speed * speed < kMaxSquaredSpeed) {
          grid_.xMax[i] = speed * speed;
          grid_.xMaxLimit[i] = ActiveLimit{LimitKind::kWheelSpeed, coefficients_[i].fastest_wheel};
        }
      }
      // Every pass asks for x in [0, xMax] only: the facets that bound u nowhere there are left out.
      grid_.rowCount[i] = writeStageRows(i, discretization, grid_.xMax[i], grid_.stageRows(i));
      grid_.finishStage(i);
    }
  }

  /// Steps 2 to 4 on the stages built.
  void solve() {
    const int n = grid_.size();
    plan_.s = grid_.s;
    plan_.controllable.resize(n);
    plan_.s_dot.resize(n);
    plan_.s_ddot.resize(n);
    plan_.t.resize(n);
    plan_.limit.resize(n);
    const int empty = controllableSets(grid_, plan_.controllable.data());
    if (empty >= 0) failInfeasible(empty);
    if (plan_.controllable[0].lo > 0.0) failInfeasible(0);
    forwardPass();
  }

  /// The coefficients of every gridpoint (after computeCoefficients()).
  const std::vector<Coefficients>& coefficients() const noexcept { return coefficients_; }
  /// The stages (after buildStages()).
  const StageGrid& stages() const noexcept { return grid_; }
  /// The last plan.
  const Plan& result() const noexcept { return plan_; }
  /// The limits this planner plans within.
  const PlanLimits& limits() const noexcept { return limits_; }
  /// The model this planner holds a reference to.
  const Model& model() const noexcept { return *model_; }

 private:
  // The rows of gridpoint i for x in [0, xHi] (xHi infinite: every row) into `rows`; their number.
  int writeStageRows(int i, Discretization discretization, double xHi, ConstraintRow* rows) const noexcept {
    const WheelVector loads = model_->parameters().N;
    const double xLo = std::isfinite(xHi) ? 0.0 : -xHi;
    int count =
        appendConstraintRows<Quantities>(coefficients_[i], limits_, friction_, loads, 0.0, rows, xLo, xHi);
    if (discretization == Discretization::kInterpolation && i + 1 < grid_.size()) {
      count += appendConstraintRows<Quantities>(coefficients_[i + 1], limits_, friction_, loads,
                                                2.0 * grid_.delta(i), rows + count, xLo, xHi);
    }
    return count;
  }

  // The greedy forward pass (TOPP-RA, Algorithm 1, steps 8-11) with the
  // active limit of each step, and the times.
  void forwardPass() {
    const int n = grid_.size();
    double x = 0.0;
    plan_.t[0] = 0.0;
    for (int i = 0; i + 1 < n; ++i) {
      const double twoDelta = 2.0 * grid_.delta(i);
      const Interval& next = plan_.controllable[i + 1];
      const Interval physical = zRange(grid_.polygon(i), x);
      const double byNext = (next.hi - x) / twoDelta;
      double u = std::min(physical.hi, byNext);
      // Rounding may leave the range a hair empty; staying controllable comes first.
      u = std::max(u, (next.lo - x) / twoDelta);
      plan_.s_dot[i] = std::sqrt(x);
      plan_.s_ddot[i] = u;
      plan_.limit[i] = activeLimit(i, u, x, byNext < physical.hi);
      const double xNext = std::min(next.hi, std::max(next.lo, x + twoDelta * u));
      const double speedSum = std::sqrt(x) + std::sqrt(std::max(0.0, xNext));
      if (!(speedSum > 0.0)) failStopped(i);
      plan_.t[i + 1] = plan_.t[i] + twoDelta / speedSum;
      x = std::max(0.0, xNext);
    }
    plan_.s_dot[n - 1] = std::sqrt(x);
    plan_.s_ddot[n - 1] = 0.0;
    plan_.limit[n - 1] = ActiveLimit{LimitKind::kEnd, -1};
  }

  // The row (or the bound on x) with the least relative slack at (u, x), if
  // it is below kActiveSlack; otherwise kSwitch where K_{i+1} set u, else none.
  ActiveLimit activeLimit(int i, double u, double x, bool setByNext) const noexcept {
    double least = std::numeric_limits<double>::infinity();
    ActiveLimit best;
    const ConstraintRow* rows = grid_.stageRows(i);
    for (int k = 0; k < grid_.rowCount[i]; ++k) {
      const double slack = rows[k].r - rows[k].p * u - rows[k].q * x;
      if (slack < least) {
        least = slack;
        best = rows[k].limit;
      }
    }
    if (grid_.xMaxLimit[i].kind != LimitKind::kNone) {
      const double slack = 1.0 - x / grid_.xMax[i];
      if (slack < least) {
        least = slack;
        best = grid_.xMaxLimit[i];
      }
    }
    if (least <= kActiveSlack) return best;
    return ActiveLimit{setByNext ? LimitKind::kSwitch : LimitKind::kNone, -1};
  }

  // K_i empty: the first gridpoint whose rest state (u = 0, x = 0) breaks a
  // limit names the reason (e.g. the rolling resistance alone above
  // tau_max); if there is none, the limits leave no speed that can be
  // brought to rest from gridpoint i.
  [[noreturn]] void failInfeasible(int empty) const {
    int at = empty;
    double worst = 0.0;
    ActiveLimit limit;
    // Every row, the left-out facets too (the rest state's worst row may be one of them).
    std::vector<ConstraintRow> rows(static_cast<std::size_t>(grid_.rowsPerStage));
    for (int i = 0; i < grid_.size() && limit.kind == LimitKind::kNone; ++i) {
      const int count =
          writeStageRows(i, plan_.discretization, std::numeric_limits<double>::infinity(), rows.data());
      for (int k = 0; k < count; ++k) {
        if (rows[k].r < worst - kActiveSlack) {
          worst = rows[k].r;
          limit = rows[k].limit;
          at = i;
        }
      }
    }
    std::ostringstream os;
    os.precision(6);
    os << "plan: no motion from rest to rest meets the limits: at s = " << grid_.s[at] << " m (gridpoint "
       << at << ") ";
    if (limit.kind != LimitKind::kNone) {
      os << activeLimitName(limit) << " is exceeded at rest by " << 100.0 * (-worst)
         << " % of its limit (the rolling resistance, or a prescribed internal force, alone needs more)";
    } else {
      os << "the limits leave no speed that can still be brought to rest";
    }
    throw TrajectoryError(os.str());
  }

  [[noreturn]] void failStopped(int i) const {
    std::ostringstream os;
    os.precision(6);
    os << "plan: the limits allow no motion past s = " << grid_.s[i] << " m (gridpoint " << i
       << "): the speed must be 0 on both sides of it";
    throw TrajectoryError(os.str());
  }

  static const PlanLimits& validated(const PlanLimits& limits) {
    limits.validate();
    return limits;
  }

  const Model* model_;
  PlanLimits limits_;
  ModelOptions options_;
  FrictionPolygon friction_;
  std::vector<Coefficients> coefficients_;
  StageGrid grid_;
  Plan plan_;
};

}  // namespace plan
}  // namespace coopdyn
