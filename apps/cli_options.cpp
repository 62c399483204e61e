#include "cli_options.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

#include "csv_writer.hpp"

namespace coopdyn::cli {

// ---------------------------------------------------------------- ConfigWriter

void ConfigWriter::comment(const std::string& text) { text_ += "# " + text + "\n"; }

void ConfigWriter::set(const std::string& key, double value) {
  text_ += key + " = ";
  appendDouble(text_, value);
  text_ += "\n";
}

void ConfigWriter::set(const std::string& key, const std::vector<double>& values) {
  text_ += key + " = [";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) text_ += ", ";
    appendDouble(text_, values[i]);
  }
  text_ += "]\n";
}

void ConfigWriter::set(const std::string& key, const std::string& value) {
  text_ += key + " = \"" + value + "\"\n";
}

void ConfigWriter::write(const std::string& path) const {
  AtomicFile file(path);
  file.write(text_);
  file.commit();
}

// ------------------------------------------------------------ ParameterOptions

namespace {
const char* const kFNames[4] = {"f_11", "f_21", "f_12", "f_22"};
const char* const kNNames[4] = {"N_11", "N_21", "N_12", "N_22"};
}  // namespace

ParameterOptions::ParameterOptions() : p_(Parameters::defaults()) {}

void ParameterOptions::add(CLI::App& app) {
  const std::string g = "Parameters";
  const auto opt = [&](const char* name, double& x, const char* help) {
    return app.add_option(std::string("--") + name, x, help)->capture_default_str()->group(g);
  };
  opt("m0", p_.m0, "beam mass (kg)");
  opt("m1", p_.m1, "robot frame mass (kg)");
  opt("m11", p_.m11, "drive-wheel mass (kg)");
  I0zOption_ = opt("I0z", p_.I0z, "beam inertia about the vertical through M (kg m^2); default m0 l^2/12");
  opt("Iz1", p_.Iz1, "frame inertia about its vertical mass-centre axis (kg m^2)");
  Iz11Option_ = opt("Iz11", p_.Iz11, "wheel inertia about its axle (kg m^2); default m11 r^2/2");
  Ix11Option_ = opt("Ix11", p_.Ix11, "wheel inertia about a vertical diameter (kg m^2); default m11 r^2/4");
  opt("r", p_.r, "wheel radius (m)");
  opt("l", p_.l, "distance A_1 A_2 between the beam's attachment points (m)");
  opt("l1", p_.l1, "half the track of a robot (m)");
  opt("l2", p_.l2, "frame mass centre behind the axle, either sign (m)");
  for (int i = 0; i < 4; ++i) {
    opt(kFNames[i], p_.f(i), "rolling-resistance lever arm of that wheel (m)");
  }
  for (int i = 0; i < 4; ++i) {
    nOptions_[i] = app.add_option(std::string("--") + kNNames[i], p_.N(i),
                                  "normal load on that wheel (N); default g (m0/2 + m1 + 2 m11)/2")
                       ->group(g);
  }
}

Parameters ParameterOptions::resolve() const {
  Parameters p = p_;
  const auto given = [](const CLI::Option* o) { return o != nullptr && o->count() > 0; };
  if (!given(I0zOption_)) p.I0z = p.m0 * p.l * p.l / 12.0;
  if (!given(Iz11Option_)) p.Iz11 = p.m11 * p.r * p.r / 2.0;
  if (!given(Ix11Option_)) p.Ix11 = p.m11 * p.r * p.r / 4.0;
  const double N = p.staticWheelLoad();
  for (int i = 0; i < 4; ++i) {
    if (nOptions_[i] == nullptr || nOptions_[i]->count() == 0) p.N(i) = N;
  }
  p.validate();
  return p;
}

void ParameterOptions::save(ConfigWriter& c, const Parameters& p) {
  c.set("m0", p.m0);
  c.set("m1", p.m1);
  c.set("m11", p.m11);
  c.set("I0z", p.I0z);
  c.set("Iz1", p.Iz1);
  c.set("Iz11", p.Iz11);
  c.set("Ix11", p.Ix11);
  c.set("r", p.r);
  c.set("l", p.l);
  c.set("l1", p.l1);
  c.set("l2", p.l2);
  for (int i = 0; i < 4; ++i) c.set(kFNames[i], p.f(i));
  for (int i = 0; i < 4; ++i) c.set(kNNames[i], p.N(i));
}

// ----------------------------------------------------------------- TaskOptions

std::vector<double> flattenSegments(const VelocityProfile& profile) {
  std::vector<double> out;
  for (int k = 0; k < profile.size(); ++k) {
    out.push_back(profile.segment(k).duration);
    out.push_back(profile.segment(k).target);
  }
  return out;
}

TaskOptions::TaskOptions() {
  const Task task = Task::defaultTask();
  formation_ = formationName(task.formation);
  vInitial_ = task.v.initialValue();
  omegaInitial_ = task.omega.initialValue();
  vSegments_ = flattenSegments(task.v);
  omegaSegments_ = flattenSegments(task.omega);
  x0_ = task.x0;
  y0_ = task.y0;
  theta0_ = task.theta0;
  duration_ = task.duration;
}

void TaskOptions::add(CLI::App& app) {
  const std::string g = "Task";
  app.add_option("--formation", formation_, "tandem (beam along the path) or abreast (beam across)")
      ->capture_default_str()
      ->group(g);
  app.add_option("--v_initial", vInitial_, "M's speed at t = 0 (m/s)")->capture_default_str()->group(g);
  app.add_option("--v_segments", vSegments_,
                 "speed profile: pairs T target (s, m/s); each moves smoothly to target over T")
      ->delimiter(',')
      ->group(g);
  app.add_option("--omega_initial", omegaInitial_, "M's path turn rate at t = 0 (rad/s)")
      ->capture_default_str()
      ->group(g);
  app.add_option("--omega_segments", omegaSegments_,
                 "turn-rate profile: pairs T target (s, rad/s); each moves smoothly to target over T")
      ->delimiter(',')
      ->group(g);
  app.add_option("--x0", x0_, "x_M at t = 0 (m)")->capture_default_str()->group(g);
  app.add_option("--y0", y0_, "y_M at t = 0 (m)")->capture_default_str()->group(g);
  app.add_option("--theta0", theta0_, "M's path heading at t = 0 (rad)")->capture_default_str()->group(g);
  durationOption_ =
      app.add_option("--duration", duration_, "length of the run (s); default: the end of the longer profile")
          ->group(g);
  app.add_option("--rate", rate_, "sample rate of the output (Hz)")->capture_default_str()->group(g);
}

namespace {
VelocityProfile buildProfile(const char* name, double initial, const std::vector<double>& flat) {
  if (flat.size() % 2 != 0) {
    throw TrajectoryError(std::string("task: ") + name + " needs pairs (duration, target), got " +
                          std::to_string(flat.size()) + " numbers");
  }
  if (flat.size() / 2 > static_cast<std::size_t>(kMaxProfileSegments)) {
    throw TrajectoryError(std::string("task: ") + name + " has more than " +
                          std::to_string(kMaxProfileSegments) + " segments");
  }
  if (!std::isfinite(initial)) {
    throw TrajectoryError(std::string("task: the initial value of ") + name + " must be finite");
  }
  VelocityProfile profile(initial);
  for (std::size_t k = 0; k < flat.size(); k += 2) {
    try {
      profile.add(flat[k], flat[k + 1]);
    } catch (const TrajectoryError& e) {
      throw TrajectoryError(std::string("task: ") + name + " segment " + std::to_string(k / 2 + 1) + ": " +
                            e.what());
    }
  }
  return profile;
}
}  // namespace

Task TaskOptions::resolve() const {
  Task task;
  task.formation = parseFormation(formation_);
  task.v = buildProfile("v_segments", vInitial_, vSegments_);
  task.omega = buildProfile("omega_segments", omegaInitial_, omegaSegments_);
  task.x0 = x0_;
  task.y0 = y0_;
  task.theta0 = theta0_;
  if (durationOption_ != nullptr && durationOption_->count() > 0) {
    task.duration = duration_;
  } else {
    task.duration = std::max(task.v.duration(), task.omega.duration());
    if (!(task.duration > 0.0)) {
      throw TrajectoryError("task: no --duration given and the profiles have no segments");
    }
  }
  task.validate();
  return task;
}

double TaskOptions::rate() const {
  if (!std::isfinite(rate_) || !(rate_ > 0.0)) {
    std::ostringstream os;
    os.precision(17);
    os << "task: rate = " << rate_ << " must be finite and > 0 Hz";
    throw TrajectoryError(os.str());
  }
  return rate_;
}

void TaskOptions::save(ConfigWriter& c, const Task& task, double rate) {
  c.set("formation", std::string(formationName(task.formation)));
  c.set("v_initial", task.v.initialValue());
  c.set("v_segments", flattenSegments(task.v));
  c.set("omega_initial", task.omega.initialValue());
  c.set("omega_segments", flattenSegments(task.omega));
  c.set("x0", task.x0);
  c.set("y0", task.y0);
  c.set("theta0", task.theta0);
  c.set("duration", task.duration);
  c.set("rate", rate);
}

// ----------------------------------------------------------- ConfigFileOptions

namespace {
// CLI11 (2.1) reads config files in the main app only, where a key without a
// section would name a main-app option. This formatter puts every key that
// has no section into the section of the selected subcommand, so a file for
// `coopdyn inverse --config FILE` is plain `key = value` lines (a section
// [inverse] works too).
class SubcommandConfig : public CLI::ConfigTOML {
 public:
  explicit SubcommandConfig(const CLI::App* root) : root_(root) {}
  std::vector<CLI::ConfigItem> from_config(std::istream& input) const override {
    std::vector<CLI::ConfigItem> items = CLI::ConfigTOML::from_config(input);
    const std::vector<CLI::App*> selected = root_->get_subcommands();
    if (selected.empty()) return items;
    for (CLI::ConfigItem& item : items) {
      if (item.parents.empty()) item.parents.push_back(selected.front()->get_name());
    }
    return items;
  }

 private:
  const CLI::App* root_;
};
}  // namespace

void ConfigFileOptions::add(CLI::App& app) {
  CLI::App* root = &app;
  while (root->get_parent() != nullptr) root = root->get_parent();
  if (root->get_config_ptr() == nullptr) {
    root->set_config("--config", "",
                     "read the subcommand's options from a TOML/INI file (key = value, keys as the "
                     "long options without --); unknown keys are an error, command-line values win");
    root->config_formatter(std::make_shared<SubcommandConfig>(root));
    root->allow_config_extras(CLI::config_extras_mode::error);
  }
  // `coopdyn <sub> --config FILE`: the subcommand hands --config to the main app.
  app.fallthrough();
  app.add_option("--save-config", savePath_,
                 "write the complete effective configuration to this TOML file; a run from it "
                 "(--config FILE, an option of the main app that also works after the subcommand) "
                 "reproduces the same output")
      ->configurable(false);
}

// ---------------------------------------------------------------------- runApp

namespace {
std::string oneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}
}  // namespace

int runApp(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return 0;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    const std::string extras = "INI was not able to parse ";
    if (what.rfind(extras, 0) == 0) what = "config file: unknown key '" + what.substr(extras.size()) + "'";
    std::cerr << "coopdyn: error: " << oneLine(what) << "\n";
    return 2;
  } catch (const coopdyn::Error& e) {
    std::cerr << "coopdyn: error: " << oneLine(e.what()) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "coopdyn: error: " << oneLine(e.what()) << "\n";
    return 1;
  }
}

}  // namespace coopdyn::cli
