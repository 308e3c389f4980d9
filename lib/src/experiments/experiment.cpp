#include "agtrack/sim/experiment.hpp"

#include <cstdint>
#include <cstdio>
#include <map>
#include <sstream>

#include "agtrack/io/path_loader.hpp"
#include "agtrack/sim/variants.hpp"
#include "report_table.hpp"

namespace agtrack {

namespace {

constexpr const char* kFormatLine = "agtrack experiment definition, format 1";
constexpr const char* kBaseConfigLine = "base config:";

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ",") + s;
  return out;
}

const char* boolText(bool b) { return b ? "true" : "false"; }

// The parameter lines between the version line and the base config, keyed by their first word
// (repeatable keys keep their order), each with its 1-based line number for messages.
struct Parameters {
  std::multimap<std::string, std::pair<std::string, int>> lines;
  std::string where;

  const std::pair<std::string, int>& one(const std::string& key) const {
    const auto n = lines.count(key);
    if (n != 1) {
      throw DataError(where + ": " + (n == 0 ? "no '" : "more than one '") + key + "' line");
    }
    return lines.find(key)->second;
  }
  template <typename F>
  auto parsed(const std::string& key, F parse) const {
    const auto& [text, line] = one(key);
    try {
      return parse(text, key);
    } catch (const std::exception& e) {
      throw DataError(where + ":" + std::to_string(line) + ": " + e.what());
    }
  }
};

// Reads the "name value" lines up to the base config line.
Parameters readParameters(std::istream& in, const std::string& where) {
  Parameters p;
  p.where = where;
  std::string line;
  for (int number = 3; std::getline(in, line); ++number) {
    if (line == kBaseConfigLine) return p;
    const std::size_t space = line.find(' ');
    if (space == std::string::npos) {
      throw DataError(where + ":" + std::to_string(number) + ": expected 'name value', got '" +
                      line + "'");
    }
    p.lines.emplace(line.substr(0, space), std::make_pair(line.substr(space + 1), number));
  }
  throw DataError(where + ": no '" + kBaseConfigLine + "' line");
}

Experiment fromParameters(ExperimentKind kind, const Parameters& p) {
  Experiment e;
  e.kind = kind;
  if (kind == ExperimentKind::kCompare) {
    e.variants = p.parsed(
        "variants", [](const std::string& t, const std::string&) { return parseVariantList(t); });
  } else if (kind == ExperimentKind::kSweep) {
    const auto range = p.lines.equal_range("grid");
    for (auto it = range.first; it != range.second; ++it) {
      try {
        e.axes.push_back(parseGridAxis(it->second.first));
      } catch (const std::exception& ex) {
        throw DataError(p.where + ":" + std::to_string(it->second.second) + ": " + ex.what());
      }
    }
  } else {
    MonteCarloOptions& o = e.monte_carlo;
    o.runs = p.parsed("runs", parseInteger);
    o.seed = p.parsed("seed", [](const std::string& t, const std::string& what) {
      if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || t.size() > 20) {
        throw ConfigError(what + " '" + t + "' is not a seed");
      }
      return static_cast<std::uint64_t>(std::stoull(t));
    });
    o.pose_offset_m = p.parsed("pose_offset_m", parseNumber);
    o.heading_offset_deg = p.parsed("heading_offset_deg", parseNumber);
    o.random_disturbance_phase = p.parsed("random_phase", parseBool);
    o.noise = p.parsed("noise", parseBool);
  }
  return e;
}

ExperimentKind kindNamed(const std::string& name, const std::string& where) {
  for (auto k : {ExperimentKind::kCompare, ExperimentKind::kSweep, ExperimentKind::kMonteCarlo}) {
    if (name == experimentKindName(k)) return k;
  }
  throw DataError(where + ": unknown experiment command '" + name + "'");
}

}  // namespace

const char* experimentKindName(ExperimentKind kind) {
  switch (kind) {
    case ExperimentKind::kCompare:
      return "compare";
    case ExperimentKind::kSweep:
      return "sweep";
    case ExperimentKind::kMonteCarlo:
      return "montecarlo";
  }
  return "?";
}

int Experiment::runCount() const {
  switch (kind) {
    case ExperimentKind::kCompare:
      return static_cast<int>(variants.size());
    case ExperimentKind::kSweep:
      return static_cast<int>(gridAssignments(axes).size());
    case ExperimentKind::kMonteCarlo:
      return monte_carlo.runs;
  }
  return 0;
}

std::vector<std::string> Experiment::runLabels() const {
  if (kind == ExperimentKind::kCompare) return variants;
  std::vector<std::string> labels;
  if (kind == ExperimentKind::kSweep) {
    for (const auto& a : gridAssignments(axes)) labels.push_back(describeAssignment(a));
    return labels;
  }
  for (int i = 0; i < monte_carlo.runs; ++i) {
    labels.push_back("Monte Carlo run " + std::to_string(i + 1) + "/" +
                     std::to_string(monte_carlo.runs));
  }
  return labels;
}

std::vector<Config> Experiment::runConfigs(const Config& base, const std::vector<int>& runs) const {
  std::vector<Config> configs;
  configs.reserve(runs.size());
  if (kind == ExperimentKind::kCompare) {
    std::vector<std::string> names;
    for (int r : runs) names.push_back(variants.at(static_cast<std::size_t>(r)));
    return variantConfigs(base, names);
  }
  if (kind == ExperimentKind::kSweep) {
    const auto assignments = gridAssignments(axes);
    for (int r : runs)
      configs.push_back(gridConfig(base, assignments, static_cast<std::size_t>(r)));
    return configs;
  }
  for (int r : runs) configs.push_back(monteCarloConfig(base, monte_carlo, r));
  return configs;
}

std::string experimentDefinition(const Experiment& e) {
  std::ostringstream o;
  o << kFormatLine << "\nwritten by agtrack " << AGTRACK_VERSION << "\ncommand "
    << experimentKindName(e.kind) << "\n";
  if (e.kind == ExperimentKind::kCompare) o << "variants " << joined(e.variants) << "\n";
  for (const auto& a : e.axes) o << "grid " << a.key << "=" << joined(a.values) << "\n";
  if (e.kind == ExperimentKind::kMonteCarlo) {
    const MonteCarloOptions& m = e.monte_carlo;
    o << "seed " << m.seed << "\npose_offset_m " << formatRoundTrip(m.pose_offset_m)
      << "\nheading_offset_deg " << formatRoundTrip(m.heading_offset_deg) << "\nrandom_phase "
      << boolText(m.random_disturbance_phase) << "\nnoise " << boolText(m.noise) << "\n";
  }
  o << "runs " << e.runCount() << "\n" << kBaseConfigLine << "\n" << e.base_ini;
  return o.str();
}

Experiment parseExperimentDefinition(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kFormatLine) {
    throw DataError(where + ":1: not an agtrack experiment definition (expected '" +
                    std::string(kFormatLine) + "')");
  }
  const std::string version = std::string("written by agtrack ") + AGTRACK_VERSION;
  if (!std::getline(in, line) || line != version) {
    throw DataError(where + ":2: '" + line + "', but this is agtrack " + AGTRACK_VERSION +
                    ": shards must be written and merged by one agtrack version");
  }
  const Parameters p = readParameters(in, where);
  Experiment e = fromParameters(kindNamed(p.one("command").first, where), p);
  const std::string separator = std::string("\n") + kBaseConfigLine + "\n";
  const std::size_t base_start = text.find(separator);
  if (base_start == std::string::npos) throw DataError(where + ": the base config is missing");
  e.base_ini = text.substr(base_start + separator.size());
  try {
    if (e.kind == ExperimentKind::kMonteCarlo) e.monte_carlo.validate();
    if (experimentDefinition(e) != text) {
      throw DataError("not in the form agtrack writes (an unknown, repeated or edited line)");
    }
  } catch (const std::exception& ex) {
    throw DataError(where + ": " + ex.what());
  }
  return e;
}

std::string textHash(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis and prime
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace agtrack
