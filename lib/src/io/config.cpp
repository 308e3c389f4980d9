#include "agtrack/io/config.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "agtrack/io/options.hpp"
#include "ini_lines.hpp"
#include "input_file.hpp"
#include "options_table.hpp"

namespace agtrack {

std::string_view embeddedDefaultConfig();  // generated from config/default.ini

namespace {

std::string mapKey(const std::string& section, const std::string& key) {
  return toLower(section) + "." + toLower(key);
}

[[noreturn]] void fail(const std::string& what, const std::string& message) {
  throw ConfigError(what + ": " + message);
}

// Splits "a b, c" into tokens on blanks and commas; an empty item ("1,,2", "1,") is an error.
std::vector<std::string> tokens(const std::string& text, const std::string& what) {
  std::vector<std::string> out;
  std::string cur;
  bool after_comma = false;  // a comma was seen since the last item
  for (char c : text + " ") {
    if (c != ' ' && c != '\t' && c != ',') {
      cur += c;
      continue;
    }
    if (!cur.empty()) {
      out.push_back(cur);
      cur.clear();
      after_comma = false;
    }
    if (c == ',') {
      if (after_comma || out.empty()) fail(what, "'" + text + "' has an empty entry");
      after_comma = true;
    }
  }
  if (after_comma) fail(what, "'" + text + "' has an empty entry");
  return out;
}

std::string stripBrackets(const std::string& text, const std::string& what) {
  std::string t = trimBlanks(text);
  const bool open = !t.empty() && t.front() == '[', close = !t.empty() && t.back() == ']';
  if (open != close) fail(what, "'" + text + "' has an unbalanced bracket");
  return open ? t.substr(1, t.size() - 2) : t;
}

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

void checkRange(double x, const OptionDef& def, const std::string& what, const std::string& text) {
  const bool below = def.min_exclusive ? x <= def.min : x < def.min;
  if (below || x > def.max) {
    fail(what, "value '" + text + "' is out of range (expected " + describeExpected(def) + ")");
  }
}

// Validates `text` for `def`; throws ConfigError naming `what`.
void validateValue(const OptionDef& def, const std::string& text, const std::string& what) {
  if (text.empty()) {
    if (def.optional) return;
    fail(what, "empty value (expected " + describeExpected(def) + ")");
  }
  switch (def.kind) {
    case OptionKind::kDouble:
      checkRange(parseNumber(text, what), def, what, text);
      break;
    case OptionKind::kInt:
      checkRange(parseInteger(text, what), def, what, text);
      break;
    case OptionKind::kBool:
      parseBool(text, what);
      break;
    case OptionKind::kString:
      break;
    case OptionKind::kChoice:
      if (std::find(def.choices.begin(), def.choices.end(), toLower(text)) == def.choices.end()) {
        fail(what, "'" + text + "' is not " + describeExpected(def));
      }
      break;
    case OptionKind::kVector: {
      const Eigen::VectorXd v = parseVector(text, what);
      if (def.rows == 0 && v.size() > kMaxListRows) {
        fail(what, "has " + std::to_string(v.size()) + " entries, at most " +
                       std::to_string(kMaxListRows));
      }
      if (def.rows > 0 && v.size() != def.rows) {
        fail(what, "'" + text + "' has " + std::to_string(v.size()) + " entries, expected " +
                       describeExpected(def));
      }
      for (double x : v) checkRange(x, def, what, text);
      break;
    }
    case OptionKind::kMatrix: {
      const Eigen::MatrixXd m = parseMatrix(text, what);
      if (def.rows == 0 && m.rows() > kMaxListRows) {
        fail(what,
             "has " + std::to_string(m.rows()) + " rows, at most " + std::to_string(kMaxListRows));
      }
      if ((def.rows > 0 && m.rows() != def.rows) || m.cols() != def.cols) {
        fail(what, "'" + text + "' is " + std::to_string(m.rows()) + "x" +
                       std::to_string(m.cols()) + ", expected " + describeExpected(def));
      }
      for (double x : m.reshaped()) checkRange(x, def, what, text);
      break;
    }
  }
}

std::vector<std::string> keysOf(const std::string& section) {
  std::vector<std::string> out;
  for (const auto& d : optionDefinitions()) {
    if (d.section == section) out.push_back(d.key);
  }
  return out;
}

std::vector<std::string> allSections() {
  std::vector<std::string> out;
  for (const auto& d : optionDefinitions()) {
    if (std::find(out.begin(), out.end(), d.section) == out.end()) out.push_back(d.section);
  }
  return out;
}

// Before 0.2 the blocks of [disturbance] were numbered keys (z1, m1, zeta0_1, freq_radps_1,
// decay_per_s_1, ... up to 12); doc/migration.md shows the one-row-per-block form that replaced
// them.
std::string numberedBlockHint(const std::string& section, const std::string& key) {
  if (section != "disturbance") return "";
  for (const std::string stem : {"zeta0_", "freq_radps_", "decay_per_s_", "z", "m"}) {
    if (key.compare(0, stem.size(), stem) != 0) continue;
    const std::string n = key.substr(stem.size());
    if (n.empty() || n.size() > 2 || n.find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    const int i = std::stoi(n);  // at most two digits
    if (i < 1 || i > kMaxHarmonicBlocks) continue;
    const std::string to = stem.back() == '_' ? stem.substr(0, stem.size() - 1) : stem;
    std::string where = "row " + n + " of `" + to + "`";
    if (to == "z") {
      where = "rows " + std::to_string(2 * i - 1) + "-" + std::to_string(2 * i) +
              " of `z` (the 2x2 blocks stacked)";
    } else if (to == "freq_radps" || to == "decay_per_s") {
      where = "entry " + n + " of `" + to + "`";
    }
    return ": the numbered block keys were replaced in 0.2; block " + n + " is " + where +
           " (doc/migration.md)";
  }
  return "";
}

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string m = closestMatch(toLower(word), candidates);
  return m.empty() ? "" : " (did you mean '" + m + "'?)";
}

}  // namespace

std::string trimBlanks(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::vector<std::string> splitCommaList(const std::string& text, const std::string& what) {
  std::vector<std::string> items;
  std::string current;
  int depth = 0;
  for (const char ch : text) {
    if (ch == '[') ++depth;
    if (ch == ']' && --depth < 0) throw ConfigError(what + ": ']' without a matching '['");
    if (ch == ',' && depth == 0) {
      items.push_back(trimBlanks(current));
      current.clear();
    } else {
      current += ch;
    }
  }
  if (depth != 0) throw ConfigError(what + ": '[' without a matching ']'");
  items.push_back(trimBlanks(current));
  return items;
}

std::string toLower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

double parseNumber(const std::string& text, const std::string& what) {
  const std::string t = trimBlanks(text);
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size()) {
    fail(what, "'" + text + "' is not a number");
  }
  if (!std::isfinite(x) || errno == ERANGE) fail(what, "'" + text + "' is not a finite number");
  return x;
}

int parseInteger(const std::string& text, const std::string& what) {
  const std::string t = trimBlanks(text);
  errno = 0;
  char* end = nullptr;
  const long x = std::strtol(t.c_str(), &end, 10);
  if (t.empty() || end != t.c_str() + t.size()) {
    fail(what, "'" + text + "' is not an integer");
  }
  if (errno == ERANGE || x > 2147483647L || x < -2147483647L) {
    fail(what, "'" + text + "' is too large");
  }
  return static_cast<int>(x);
}

bool parseBool(const std::string& text, const std::string& what) {
  const std::string t = toLower(trimBlanks(text));
  if (t == "true" || t == "1" || t == "yes") return true;
  if (t == "false" || t == "0" || t == "no") return false;
  fail(what, "'" + text + "' is not a boolean (expected true or false)");
}

Eigen::VectorXd parseVector(const std::string& text, const std::string& what) {
  const std::string inner = stripBrackets(text, what);
  if (inner.find(';') != std::string::npos) {
    fail(what, "'" + text + "' has ';' but a vector was expected");
  }
  const auto items = tokens(inner, what);
  if (items.empty()) fail(what, "'" + text + "' is an empty vector");
  Eigen::VectorXd v(static_cast<Eigen::Index>(items.size()));
  for (size_t i = 0; i < items.size(); ++i)
    v(static_cast<Eigen::Index>(i)) = parseNumber(items[i], what);
  return v;
}

Eigen::MatrixXd parseMatrix(const std::string& text, const std::string& what) {
  const std::string t = trimBlanks(text);
  if (t.size() < 2 || t.front() != '[' || t.back() != ']') {
    fail(what, "'" + text + "' is not a matrix (expected [a b; c d])");
  }
  const std::string inner = t.substr(1, t.size() - 2);
  if (trimBlanks(inner).empty()) fail(what, "'" + text + "' is an empty matrix");
  std::vector<Eigen::VectorXd> rows;
  for (size_t from = 0;;) {
    const size_t semi = inner.find(';', from);
    const std::string row = inner.substr(from, semi == std::string::npos ? semi : semi - from);
    if (trimBlanks(row).empty()) fail(what, "'" + text + "' has an empty row");
    if (row.find_first_of("[]") != std::string::npos) {
      fail(what, "'" + text + "' has a bracket inside (expected [a b; c d])");
    }
    rows.push_back(parseVector(row, what));
    if (semi == std::string::npos) break;
    from = semi + 1;
  }
  for (const auto& r : rows) {
    if (r.size() != rows.front().size()) fail(what, "'" + text + "' has rows of unequal length");
  }
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), rows.front().size());
  for (size_t i = 0; i < rows.size(); ++i)
    m.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
  return m;
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_d = std::max<size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const size_t d = editDistance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

Config::Config(std::string source) : source_(std::move(source)) {
  for (const auto& d : optionDefinitions()) values_[mapKey(d.section, d.key)] = d.default_value;
}

Config Config::fromFile(const std::string& path) {
  Config cfg =
      fromText(readInputFile(path, "a config file", kMaxConfigBytes, InputKind::kConfig), path);
  cfg.base_dir_ = std::filesystem::path(path).parent_path().string();
  return cfg;
}

Config Config::embeddedDefault() {
  return fromText(std::string(embeddedDefaultConfig()), "<embedded config/default.ini>");
}

Config Config::fromText(const std::string& text, const std::string& source) {
  Config cfg(source);
  const auto known_sections = allSections();
  const IniText ini = parseIniLines(text, source);
  for (const IniEntry& s : ini.sections) {
    if (std::find(known_sections.begin(), known_sections.end(), toLower(s.section)) ==
        known_sections.end()) {
      throw ConfigError(source + ":" + std::to_string(s.line) + ": unknown section [" + s.section +
                        "]" + suggestion(s.section, known_sections));
    }
  }
  for (const IniEntry& e : ini.entries) {
    cfg.assign(toLower(e.section), e.key, e.value,
               source + ":" + std::to_string(e.line) + " [" + e.section + "] " + e.key);
  }
  return cfg;
}

void Config::assign(const std::string& section, const std::string& key, const std::string& value,
                    const std::string& where) {
  const OptionDef* def = findOption(section, key);
  if (!def) {
    throw ConfigError(where + ": unknown key in section [" + section + "]" +
                      numberedBlockHint(toLower(section), toLower(key)) +
                      suggestion(key, keysOf(toLower(section))));
  }
  validateValue(*def, value, where);
  values_[mapKey(section, key)] = def->kind == OptionKind::kChoice ? toLower(value) : value;
}

void Config::set(const std::string& assignment) {
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq) {
    throw ConfigError("--set '" + assignment + "': expected section.key=value");
  }
  const std::string section = toLower(trimBlanks(assignment.substr(0, dot)));
  const std::string key = trimBlanks(assignment.substr(dot + 1, eq - dot - 1));
  const auto known = allSections();
  if (std::find(known.begin(), known.end(), section) == known.end()) {
    throw ConfigError("--set '" + assignment + "': unknown section [" + section + "]" +
                      suggestion(section, known));
  }
  assign(section, key, trimBlanks(assignment.substr(eq + 1)), "--set " + section + "." + key);
  overrides_.push_back(assignment);
  from_command_line_.push_back(mapKey(section, key));
}

std::string Config::getPath(const std::string& section, const std::string& key) const {
  const std::string& v = raw(section, key);
  const bool cli = std::find(from_command_line_.begin(), from_command_line_.end(),
                             mapKey(section, key)) != from_command_line_.end();
  if (v.empty() || cli || base_dir_.empty() || std::filesystem::path(v).is_absolute()) return v;
  return (std::filesystem::path(base_dir_) / v).lexically_normal().string();
}

const std::string& Config::raw(const std::string& section, const std::string& key) const {
  const auto it = values_.find(mapKey(section, key));
  if (it == values_.end()) {
    throw std::logic_error("agtrack: option " + section + "." + key + " is not registered");
  }
  return it->second;
}

bool Config::isSet(const std::string& section, const std::string& key) const {
  return !raw(section, key).empty();
}

double Config::getDouble(const std::string& s, const std::string& k) const {
  return parseNumber(raw(s, k), s + "." + k);
}
int Config::getInt(const std::string& s, const std::string& k) const {
  return parseInteger(raw(s, k), s + "." + k);
}
bool Config::getBool(const std::string& s, const std::string& k) const {
  return parseBool(raw(s, k), s + "." + k);
}
std::string Config::getString(const std::string& s, const std::string& k) const {
  return raw(s, k);
}
Eigen::VectorXd Config::getVector(const std::string& s, const std::string& k) const {
  return parseVector(raw(s, k), s + "." + k);
}
Eigen::MatrixXd Config::getMatrix(const std::string& s, const std::string& k) const {
  return parseMatrix(raw(s, k), s + "." + k);
}

std::string Config::effectiveIni() const {
  std::ostringstream o;
  o << "// agtrack effective configuration (every option; defaults filled in)\n"
    << "// source: " << source_ << "\n";
  for (const auto& ov : overrides_) o << "// override: --set " << ov << "\n";
  std::string section;
  for (const auto& d : optionDefinitions()) {
    if (d.section != section) {
      section = d.section;
      o << "\n// " << sectionHelp(section) << "\n[" << section << "]\n";
    }
    o << d.key << " = " << raw(d.section, d.key) << "  // " << d.help << "\n";
  }
  return o.str();
}

}  // namespace agtrack
