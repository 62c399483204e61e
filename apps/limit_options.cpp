#include "limit_options.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "coopdyn/core/validation.hpp"
#include "csv_writer.hpp"

namespace coopdyn::cli {

namespace {
// A value within this fraction of its limit is on it, not beyond: a plan's
// active limits come back from the models to rounding (docs/planning.md).
constexpr double kOnTheLimit = 1e-12;

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}
}  // namespace

void LimitOptions::add(OptionList& own, CLI::App& app) {
  own.add(
      "tau_max", tauText_,
      "each wheel's torque limit (N m): one value, or four (wheels 11,21,12,22); a run beyond it is refused "
      "(no CSV) unless --report-violations");
  speedOption_ =
      own.addOptional("wheel_speed_max", speedValue_,
                      "the wheels' speed limit (rad/s); a run beyond it is refused (no CSV) unless "
                      "--report-violations");
  app.add_flag(
         "--report-violations", report_,
         "write the CSV even if a limit (--tau_max, --wheel_speed_max, --mu) is violated, and list every "
         "violation (each wheel's stretches of samples beyond it)")
      ->configurable(false);
}

void LimitOptions::resolve(const Parameters& p) {
  torqueGiven_ = !tauText_.empty();
  if (torqueGiven_) {
    std::vector<double> values;
    std::stringstream in(tauText_);
    for (std::string field; std::getline(in, field, ',');) {
      const char* begin = field.c_str();
      char* end = nullptr;
      const double x = std::strtod(begin, &end);
      if (field.empty() || end == begin || *end != '\0') {
        throw ParameterError("tau_max", "\"" + field + "\" is not a number (N m)");
      }
      if (!isFinitePositive(x)) throw ParameterError("tau_max", mustBeFinitePositive(x) + " (N m)");
      values.push_back(x);
    }
    if (values.size() != 1 && values.size() != 4) {
      throw ParameterError(
          "tau_max", "needs one value or four (wheels 11,21,12,22), got " + std::to_string(values.size()));
    }
    for (int i = 0; i < kNumWheels; ++i)
      tau_(i) = values.size() == 1 ? values[0] : values[static_cast<std::size_t>(i)];
    // Rolling resistance N f acts at every speed but rest: below it no motion meets the limit.
    for (int i = 0; i < kNumWheels; ++i) {
      const double resistance = p.N(i) * p.f(i);
      if (!(tau_(i) > resistance)) {
        throw ParameterError("tau_max", "of wheel " + std::string(kWheelNames[i]) + " = " + number(tau_(i)) +
                                            " N m is not above its rolling resistance N f = " +
                                            number(resistance) + " N m: no speed can meet it");
      }
    }
  }
  speedGiven_ = speedOption_ != nullptr && speedOption_->count() > 0;
  if (speedGiven_) {
    if (!isFinitePositive(speedValue_)) {
      throw ParameterError("wheel_speed_max", mustBeFinitePositive(speedValue_) + " (rad/s)");
    }
    speed_ = speedValue_;
  }
}

LimitMonitor::LimitMonitor(const LimitOptions& limits, double mu, bool muGiven)
    : report_(limits.reportViolations()) {
  limits_[0].name = "torque";
  limits_[0].unit = "N m";
  limits_[0].option = "--tau_max";
  limits_[0].bound = limits.torque();
  limits_[0].given = limits.torqueGiven();
  limits_[1].name = "wheel speed";
  limits_[1].unit = "rad/s";
  limits_[1].option = "--wheel_speed_max";
  limits_[1].bound = WheelVector::Constant(limits.wheelSpeed());
  limits_[1].given = limits.wheelSpeedGiven();
  limits_[2].name = "friction";
  limits_[2].unit = "";
  limits_[2].option = "--mu";
  limits_[2].bound = WheelVector::Constant(mu);
  limits_[2].given = muGiven;
}

void LimitMonitor::sample(double t, const WheelVector& tau, const WheelVector& qN_dot,
                          const WheelVector* frictionDemand) {
  check(limits_[0], t, tau);
  check(limits_[1], t, qN_dot);
  if (frictionDemand != nullptr) check(limits_[2], t, *frictionDemand);
}

void LimitMonitor::check(Limit& limit, double t, const WheelVector& values) {
  if (!limit.given) return;
  for (int i = 0; i < kNumWheels; ++i) {
    const double value = std::abs(values(i));
    const double margin =
        limit.bound(i) - value;  // NaN (an infinite demand less an infinite bound) is no margin
    if (margin < limit.margin || (std::isnan(margin) && limit.wheel < 0)) {
      limit.margin = margin;
      limit.at = t;
      limit.value = value;
      limit.wheel = i;
    }
    if (!(value > limit.bound(i) * (1.0 + kOnTheLimit))) {
      if (limit.start[i] >= 0.0) close(limit, i);
      continue;
    }
    if (!report_) {
      std::string what;
      if (&limit == &limits_[2]) {
        // The pinned beam's friction check keeps its wording.
        what = "impossible task: wheel " + std::string(kWheelNames[i]) + " needs friction " + number(value) +
               " at t = " + number(t) + " s, more than --mu " + number(limit.bound(i));
      } else {
        what = "limit violated: wheel " + std::string(kWheelNames[i]) + " needs " + limit.name + " " +
               number(value) + " " + limit.unit + " at t = " + number(t) + " s, more than " + limit.option +
               " " + number(limit.bound(i)) + " " + limit.unit;
      }
      throw LimitViolationError(what + " (--report-violations writes the CSV and lists every violation)");
    }
    if (limit.start[i] < 0.0) {
      limit.start[i] = t;
      limit.peak[i] = value;
      limit.peakAt[i] = t;
    }
    limit.last[i] = t;
    if (value > limit.peak[i]) {
      limit.peak[i] = value;
      limit.peakAt[i] = t;
    }
  }
}

void LimitMonitor::close(Limit& limit, int wheel) {
  const int i = wheel;
  std::string text =
      "  violation: wheel " + std::string(kWheelNames[i]) + " " + limit.name + " above " + limit.option +
      " " + number(limit.bound(i)) + (limit.unit.empty() ? "" : " " + limit.unit) + " over t = [" +
      number(limit.start[i]) + ", " + number(limit.last[i]) + "] s, peak " + number(limit.peak[i]) +
      (limit.unit.empty() ? "" : " " + limit.unit) + " at t = " + number(limit.peakAt[i]) + " s";
  stretches_.push_back({text});
  limit.start[i] = -1.0;
}

void LimitMonitor::finish() {
  for (Limit& limit : limits_) {
    for (int i = 0; i < kNumWheels; ++i) {
      if (limit.start[i] >= 0.0) close(limit, i);
    }
  }
}

void LimitMonitor::print(std::FILE* out) const {
  for (const Limit& limit : limits_) {
    if (!limit.given || limit.wheel < 0) continue;
    const double bound = limit.bound(limit.wheel);
    const std::string unit = limit.unit.empty() ? "" : " " + limit.unit;
    std::fprintf(
        out,
        "  limit %s %s%s: worst margin %s%s (%.3g %% of the limit) at wheel %s, t = %s s (|value| %s%s)\n",
        limit.option.c_str(), number(bound).c_str(), unit.c_str(), number(limit.margin).c_str(), unit.c_str(),
        100.0 * limit.margin / bound, kWheelNames[limit.wheel], number(limit.at).c_str(),
        number(limit.value).c_str(), unit.c_str());
  }
  if (!stretches_.empty()) {
    std::fprintf(out, "  %zu violation%s (--report-violations):\n", stretches_.size(),
                 stretches_.size() == 1 ? "" : "s");
    for (const Stretch& s : stretches_) std::fprintf(out, "%s\n", s.text.c_str());
  }
}

}  // namespace coopdyn::cli
