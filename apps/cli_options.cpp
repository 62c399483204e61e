#include "cli_options.hpp"

#include <cmath>
#include <iostream>
#include <sstream>
#include <utility>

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

// ------------------------------------------------------------------ OptionList

OptionList::OptionList(CLI::App& app, std::string group) : app_(&app), group_(std::move(group)) {}

CLI::Option* OptionList::declare(CLI::Option* option, std::function<void(ConfigWriter&)> save) {
  // CLI11 hides the options of an empty group: only a named group is set.
  if (!group_.empty()) option->group(group_);
  savers_.push_back(std::move(save));
  return option;
}

CLI::Option* OptionList::add(const std::string& key, double& value, const std::string& help) {
  return declare(app_->add_option("--" + key, value, help)->capture_default_str(),
                 [key, &value](ConfigWriter& c) { c.set(key, value); });
}

CLI::Option* OptionList::add(const std::string& key, long& value, const std::string& help) {
  return declare(app_->add_option("--" + key, value, help)->capture_default_str(),
                 [key, &value](ConfigWriter& c) { c.set(key, static_cast<double>(value)); });
}

CLI::Option* OptionList::add(const std::string& key, std::string& value, const std::string& help) {
  return declare(app_->add_option("--" + key, value, help)->capture_default_str(),
                 [key, &value](ConfigWriter& c) {
                   if (!value.empty()) c.set(key, value);
                 });
}

CLI::Option* OptionList::addDerived(const std::string& key, double& value, const std::string& help) {
  return declare(app_->add_option("--" + key, value, help), [key, &value](ConfigWriter& c) { c.set(key, value); });
}

CLI::Option* OptionList::addDerived(const std::string& key, std::string& value, const std::string& help) {
  return declare(app_->add_option("--" + key, value, help), [key, &value](ConfigWriter& c) {
    if (!value.empty()) c.set(key, value);
  });
}

CLI::Option* OptionList::addOptional(const std::string& key, double& value, const std::string& help) {
  CLI::Option* option = app_->add_option("--" + key, value, help);
  return declare(option, [key, &value, option](ConfigWriter& c) {
    if (option->count() > 0) c.set(key, value);
  });
}

CLI::Option* OptionList::addList(const std::string& key, std::vector<double>& values, const std::string& help) {
  return declare(app_->add_option("--" + key, values, help)->delimiter(','),
                 [key, &values](ConfigWriter& c) { c.set(key, values); });
}

void OptionList::save(ConfigWriter& config) const {
  for (const auto& save : savers_) save(config);
}

// ------------------------------------------------------------ ParameterOptions

namespace {
const char* const kFNames[4] = {"f_11", "f_21", "f_12", "f_22"};
const char* const kNNames[4] = {"N_11", "N_21", "N_12", "N_22"};
}  // namespace

ParameterOptions::ParameterOptions() : p_(Parameters::defaults()) {}

void ParameterOptions::add(CLI::App& app) {
  options_ = OptionList(app, "Parameters");
  OptionList& o = options_;
  o.add("m0", p_.m0, "beam mass (kg)");
  o.add("m1", p_.m1, "robot frame mass (kg)");
  o.add("m11", p_.m11, "drive-wheel mass (kg)");
  I0zOption_ = o.add("I0z", p_.I0z, "beam inertia about the vertical through M (kg m^2); default m0 l^2/12");
  o.add("Iz1", p_.Iz1, "frame inertia about its vertical mass-centre axis (kg m^2)");
  Iz11Option_ = o.add("Iz11", p_.Iz11, "wheel inertia about its axle (kg m^2); default m11 r^2/2");
  Ix11Option_ = o.add("Ix11", p_.Ix11, "wheel inertia about a vertical diameter (kg m^2); default m11 r^2/4");
  o.add("r", p_.r, "wheel radius (m)");
  o.add("l", p_.l, "distance A_1 A_2 between the beam's attachment points (m)");
  o.add("l1", p_.l1, "half the track of a robot (m)");
  o.add("l2", p_.l2, "frame mass centre behind the axle, either sign (m)");
  for (int i = 0; i < 4; ++i) o.add(kFNames[i], p_.f(i), "rolling-resistance lever arm of that wheel (m)");
  for (int i = 0; i < 4; ++i) {
    nOptions_[i] = o.addDerived(kNNames[i], p_.N(i), "normal load on that wheel (N); default g (m0/2 + m1 + 2 m11)/2");
  }
}

Parameters ParameterOptions::resolve() {
  Parameters p = p_;
  const auto given = [](const CLI::Option* o) { return o != nullptr && o->count() > 0; };
  if (!given(I0zOption_)) p.I0z = p.m0 * p.l * p.l / 12.0;
  if (!given(Iz11Option_)) p.Iz11 = p.m11 * p.r * p.r / 2.0;
  if (!given(Ix11Option_)) p.Ix11 = p.m11 * p.r * p.r / 4.0;
  const double N = p.staticWheelLoad();
  for (int i = 0; i < 4; ++i) {
    if (!given(nOptions_[i])) p.N(i) = N;
  }
  p.validate();
  p_ = p;
  return p;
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
  options_ = OptionList(app, "Task");
  OptionList& o = options_;
  o.add("formation", formation_, "tandem (beam along the path) or abreast (beam across)");
  o.add("v_initial", vInitial_, "M's speed at t = 0 (m/s)");
  o.addList("v_segments", vSegments_, "speed profile: pairs T target (s, m/s); each moves smoothly to target over T");
  o.add("omega_initial", omegaInitial_, "M's path turn rate at t = 0 (rad/s)");
  o.addList("omega_segments", omegaSegments_,
            "turn-rate profile: pairs T target (s, rad/s); each moves smoothly to target over T");
  o.add("x0", x0_, "x_M at t = 0 (m)");
  o.add("y0", y0_, "y_M at t = 0 (m)");
  o.add("theta0", theta0_, "M's path heading at t = 0 (rad)");
  durationOption_ = o.addDerived("duration", duration_, "length of the run (s); default: the end of the longer profile");
  o.add("rate", rate_, "sample rate of the output (Hz)");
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

Task TaskOptions::resolve() {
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
  formation_ = formationName(task.formation);
  vInitial_ = task.v.initialValue();
  vSegments_ = flattenSegments(task.v);
  omegaInitial_ = task.omega.initialValue();
  omegaSegments_ = flattenSegments(task.omega);
  duration_ = task.duration;
  return task;
}

double TaskOptions::rate() const {
  requireSampleRate(rate_);
  return rate_;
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
