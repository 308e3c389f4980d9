#include "agtrack/sim/robustness.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/option_bindings.hpp"
#include "report_table.hpp"

namespace agtrack {

namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t kMaxStudyBytes = 1 << 20;

std::string readStudyText(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw ConfigError(path + ": not a regular file (a robustness study file was expected)");
  }
  if (fs::file_size(path, ec) > kMaxStudyBytes) {
    throw ConfigError(path + ": larger than " + std::to_string(kMaxStudyBytes) +
                      " bytes; a study file is a short text file");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (!in) throw ConfigError(path + ": cannot read");
  return ss.str();
}

// "section.key=value" -> section (lower case), or "" when malformed.
std::string sectionOf(const std::string& assignment) {
  const auto dot = assignment.find('.'), eq = assignment.find('=');
  if (dot == std::string::npos || eq == std::string::npos || dot > eq) return "";
  return toLower(trimBlanks(assignment.substr(0, dot)));
}

struct Parser {
  RobustnessStudy study;
  std::string where;  // "file:line"
  enum class Section { kNone, kStudy, kCase, kController } section = Section::kNone;

  [[noreturn]] void fail(const std::string& message) const {
    throw ConfigError(where + ": " + message);
  }

  enum class Kind { kCommon, kTruth, kBelief };

  void checkOverride(const std::string& value, Kind kind) const {
    const std::string sec = sectionOf(value);
    if (sec.empty()) fail("'" + value + "' is not section.key=value");
    if (kind == Kind::kCommon && isBeliefSection(sec)) {
      fail("'" + value + "': [" + sec +
           "] is a controller belief; set it per [controller] so the table states it");
    }
    const bool truth = kind == Kind::kTruth;
    if (truth && !isTruthSection(sec)) {
      fail("'" + value + "': [" + sec +
           "] is what the controller believes, not plant truth (use belief = in a [controller])");
    }
    if (kind == Kind::kBelief && !isBeliefSection(sec)) {
      fail("'" + value + "': [" + sec +
           "] is the simulated world's truth, not a controller belief (use truth = in a [case])");
    }
    Config scratch = Config::embeddedDefault();
    try {
      scratch.set(value);
    } catch (const ConfigError& e) {
      fail(e.what());
    }
  }

  void header(const std::string& t) {
    const std::string inner = trimBlanks(t.substr(1, t.size() - 2));
    const auto space = inner.find_first_of(" \t");
    const std::string kind = toLower(inner.substr(0, space));
    const std::string name = space == std::string::npos ? "" : trimBlanks(inner.substr(space));
    if (kind == "study" && name.empty()) {
      section = Section::kStudy;
      return;
    }
    if ((kind != "case" && kind != "controller") || name.empty()) {
      fail("unknown section '" + t + "' (expected [study], [case NAME] or [controller NAME])");
    }
    const bool is_case = kind == "case";
    const auto same = [&](const auto& v) { return v.name == name; };
    if (is_case ? std::any_of(study.cases.begin(), study.cases.end(), same)
                : std::any_of(study.controllers.begin(), study.controllers.end(), same)) {
      fail("duplicate " + kind + " '" + name + "'");
    }
    if (is_case) {
      study.cases.push_back({name, {}});
    } else {
      study.controllers.push_back({name, {}});
    }
    section = is_case ? Section::kCase : Section::kController;
  }

  void entry(const std::string& key, const std::string& value) {
    switch (section) {
      case Section::kNone:
        fail("'" + key + "' appears before any [section]");
      case Section::kStudy:
        studyEntry(key, value);
        return;
      case Section::kCase:
        if (key != "truth") fail("unknown key '" + key + "' in a [case] (truth)");
        checkOverride(value, Kind::kTruth);
        study.cases.back().truth.push_back(value);
        return;
      case Section::kController:
        if (key == "tell") return tell(value);
        if (key != "belief") fail("unknown key '" + key + "' in a [controller] (belief, tell)");
        checkOverride(value, Kind::kBelief);
        study.controllers.back().belief.push_back(value);
        return;
    }
  }

  void tell(const std::string& value) {
    for (std::string item : splitCommaList(value, where)) {
      item = toLower(item);
      if (item == "actuator") {
        study.controllers.back().tell_actuator = true;
      } else if (item == "pose_noise") {
        study.controllers.back().tell_pose_noise = true;
      } else {
        fail("tell = '" + item + "': expected actuator and/or pose_noise");
      }
    }
  }

  void studyEntry(const std::string& key, const std::string& value) {
    if (key == "base") {
      study.base_path = value;
    } else if (key == "title") {
      study.title = value;
    } else if (key == "reference") {
      study.reference = value;
    } else if (key == "set") {
      checkOverride(value, Kind::kCommon);
      study.common.push_back(value);
    } else {
      fail("unknown key '" + key + "' in [study] (base, title, reference, set)");
    }
  }

  void line(std::string text) {
    const auto comment = text.find(" //");
    if (comment != std::string::npos) text = text.substr(0, comment);
    const std::string t = trimBlanks(text);
    if (t.empty() || t.rfind("//", 0) == 0 || t.front() == '#') return;
    if (t.find('\0') != std::string::npos) fail("NUL byte");
    if (t.front() == '[') {
      if (t.back() != ']') fail("'" + t + "' has no closing ']'");
      return header(t);
    }
    const auto eq = t.find('=');
    if (eq == std::string::npos || eq == 0) fail("'" + t + "' is not key = value");
    const std::string key = toLower(trimBlanks(t.substr(0, eq)));
    const std::string value = trimBlanks(t.substr(eq + 1));
    if (value.empty()) fail("'" + key + "' has no value");
    entry(key, value);
  }
};

std::string joined(const std::vector<std::string>& items, const std::string& none) {
  if (items.empty()) return none;
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : "; ") + i;
  return s;
}

double ssError(const Metrics& m) { return metricOrNan(m, "rms_position_error_m_ss"); }

size_t referenceIndex(const RobustnessStudy& s) {
  for (size_t i = 0; i < s.controllers.size(); ++i) {
    if (s.controllers[i].name == s.reference) return i;
  }
  return 0;
}

void requireOutcomes(const RobustnessStudy& s, const std::vector<Metrics>& outcomes) {
  if (outcomes.size() != s.cases.size() * s.controllers.size()) {
    throw std::invalid_argument("robustness table: " + std::to_string(outcomes.size()) +
                                " outcomes for " + std::to_string(s.cases.size()) + " cases x " +
                                std::to_string(s.controllers.size()) + " controllers");
  }
}

std::string mm(double metres) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(metres < 1e-3 ? 4 : 3);
  o << metres * 1000.0;
  return std::isfinite(metres) ? o.str() : "n/a";
}

std::string gain(double reference, double value) {
  if (!std::isfinite(reference) || !std::isfinite(value) || !(value > 0.0)) return "n/a";
  std::ostringstream o;
  o.setf(std::ios::fixed);
  const double g = reference / value;
  o.precision(g < 10.0 ? 2 : (g < 100.0 ? 1 : 0));
  o << g << "x";
  return o.str();
}

}  // namespace

bool isTruthSection(const std::string& s) {
  return s == "simulation" || s == "robot" || s == "reference" || s == "uav" || s == "disturbance";
}

bool isBeliefSection(const std::string& s) {
  return s == "controller" || s == "mpc" || s == "kanayama" || s == "observer" || s == "estimator";
}

RobustnessStudy loadRobustnessStudy(const std::string& path) {
  Parser p;
  p.study.source = path;
  std::istringstream in(readStudyText(path));
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    p.where = path + ":" + std::to_string(n);
    p.line(text);
  }
  RobustnessStudy& s = p.study;
  p.where = path;
  if (s.base_path.empty()) p.fail("[study] base = CONFIG is missing");
  if (s.cases.empty() || s.controllers.empty()) {
    p.fail("needs at least one [case NAME] and one [controller NAME]");
  }
  if (s.reference.empty()) s.reference = s.controllers.front().name;
  if (std::none_of(s.controllers.begin(), s.controllers.end(),
                   [&](const StudyController& c) { return c.name == s.reference; })) {
    p.fail("[study] reference = " + s.reference + " names no [controller]");
  }
  if (s.title.empty()) s.title = "Robustness study";
  const fs::path base(s.base_path);
  if (base.is_relative()) {
    s.base_path = (fs::path(path).parent_path() / base).lexically_normal().string();
  }
  return s;
}

namespace {

// The world of a case (base, common overrides, truth): what a controller can be told about.
Config caseWorld(const Config& base, const RobustnessStudy& study, const StudyCase& c) {
  Config cfg = base;
  for (const auto& list : {study.common, c.truth}) {
    for (const auto& o : list) cfg.set(o);
  }
  return cfg;
}

std::string number(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

std::vector<std::string> toldBelief(const Config& world, const StudyController& k) {
  std::vector<std::string> told = k.belief;
  if (k.tell_actuator) {
    PlantOptions robot;
    robotBindings().read(world, robot);
    told.push_back("controller.assumed_lag_tau_s=" + number(robot.lag_tau_s));
    told.push_back("controller.assumed_delay_s=" + number(robot.delay_s));
  }
  if (k.tell_pose_noise) {
    DisturbanceOptions truth;
    disturbanceBindings().read(world, truth);
    const double xy = truth.pose_noise_xy_m;
    const double th = truth.pose_noise_theta_rad;
    if (xy > 0.0 && th > 0.0) {
      told.push_back("estimator.type=kalman");
      told.push_back("estimator.position_std_m=" + number(xy));
      told.push_back("estimator.heading_std_rad=" + number(th));
    } else {
      told.push_back("estimator.type=none");
    }
  }
  return told;
}

}  // namespace

std::vector<std::string> resolvedBelief(const RobustnessStudy& study, size_t case_index,
                                        size_t controller_index) {
  const Config world =
      caseWorld(Config::fromFile(study.base_path), study, study.cases.at(case_index));
  return toldBelief(world, study.controllers.at(controller_index));
}

std::vector<Config> studyConfigs(const RobustnessStudy& study) {
  const Config base = Config::fromFile(study.base_path);
  std::vector<Config> out;
  for (const auto& c : study.cases) {
    const Config world = caseWorld(base, study, c);
    for (const auto& k : study.controllers) {
      Config cfg = world;
      for (const auto& o : toldBelief(world, k)) cfg.set(o);
      try {
        buildScenario(cfg);
      } catch (const ConfigError& e) {
        throw ConfigError(study.source + ": case '" + c.name + "', controller '" + k.name +
                          "': " + e.what());
      }
      out.push_back(std::move(cfg));
    }
  }
  return out;
}

std::vector<std::string> studyLabels(const RobustnessStudy& study) {
  std::vector<std::string> labels;
  for (const auto& c : study.cases) {
    for (const auto& k : study.controllers) labels.push_back(c.name + " / " + k.name);
  }
  return labels;
}

std::string robustnessMarkdown(const RobustnessStudy& s, const std::vector<Metrics>& outcomes) {
  requireOutcomes(s, outcomes);
  const size_t nk = s.controllers.size(), ref = referenceIndex(s);
  std::ostringstream o;
  o << "# " << s.title << "\n\n"
    << "Study `" << fs::path(s.source).filename().string() << "` on `"
    << fs::path(s.base_path).filename().string() << "`" << (s.common.empty() ? "" : " with ")
    << joined(s.common, "") << ". Steady-state RMS position error in mm (from "
    << "metrics.steady_state_start_s) and, in brackets, the gain over " << s.reference
    << " in the same world.\n\n";
  std::vector<std::string> head = {"case", "plant truth"};
  for (const auto& k : s.controllers) head.push_back(k.name);
  o << markdownRow(head) << markdownSeparator(head.size());
  for (size_t c = 0; c < s.cases.size(); ++c) {
    std::vector<std::string> row = {s.cases[c].name, joined(s.cases[c].truth, "nominal")};
    const double r = ssError(outcomes[c * nk + ref]);
    for (size_t k = 0; k < nk; ++k) {
      const double e = ssError(outcomes[c * nk + k]);
      row.push_back(mm(e) + (k == ref ? "" : " (" + gain(r, e) + ")"));
    }
    o << markdownRow(row);
  }
  o << "\nEvery run, with the plant's truth and the controller's belief:\n\n";
  const std::vector<std::string> long_head = {
      "case",        "plant truth", "controller",     "controller belief",        "ss RMS [mm]",
      "ss max [mm]", "gain",        "std v ss [m/s]", "evaluations median / p99", "solve p99 [ms]",
      "fallbacks"};
  o << markdownRow(long_head) << markdownSeparator(long_head.size());
  for (size_t c = 0; c < s.cases.size(); ++c) {
    const double r = ssError(outcomes[c * nk + ref]);
    for (size_t k = 0; k < nk; ++k) {
      const Metrics& m = outcomes[c * nk + k];
      const auto value = [&](const char* metric, double scale, int decimals) {
        return formatMarkdownValue(metricOrNan(m, metric), {metric, "", scale, decimals});
      };
      o << markdownRow(
          {s.cases[c].name, joined(s.cases[c].truth, "nominal"), s.controllers[k].name,
           joined(resolvedBelief(s, c, k), "as the base config"), mm(ssError(m)),
           mm(metricOrNan(m, "max_position_error_m_ss")), gain(r, ssError(m)),
           value("std_v_ss", 1.0, 5),
           value("evaluations_median", 1.0, 0) + " / " + value("evaluations_p99", 1.0, 0),
           value("solve_time_p99_s", 1000.0, 2), value("fallback_steps", 1.0, 0)});
    }
  }
  return o.str();
}

std::string robustnessCsv(const RobustnessStudy& s, const std::vector<Metrics>& outcomes) {
  requireOutcomes(s, outcomes);
  std::string out = "case,truth,controller,belief";
  for (const auto& col : reportColumns()) out += std::string(",") + col.metric;
  out += "\n";
  const size_t nk = s.controllers.size();
  for (size_t c = 0; c < s.cases.size(); ++c) {
    for (size_t k = 0; k < nk; ++k) {
      out += csvField(s.cases[c].name) + "," + csvField(joined(s.cases[c].truth, "nominal")) + "," +
             csvField(s.controllers[k].name) + "," +
             csvField(joined(resolvedBelief(s, c, k), "as the base config"));
      for (const auto& col : reportColumns()) {
        out += "," + csvCell(outcomes[c * nk + k], col);
      }
      out += "\n";
    }
  }
  return out;
}

}  // namespace agtrack
