#include "agtrack/sim/variants.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "agtrack/io/config.hpp"
#include "agtrack/sim/scenario.hpp"
#include "report_table.hpp"

namespace agtrack {

namespace {

struct Variant {
  const char* name;
  std::vector<std::string> overrides;
};

// Kanayama ignores mpc.model, so its variants leave it as the base config has it.
const std::vector<Variant>& variantTable() {
  static const std::vector<Variant> kVariants = {
      {"mpc_do", {"controller.type=mpc", "mpc.model=unicycle", "observer.enabled=true"}},
      {"mpc", {"controller.type=mpc", "mpc.model=unicycle", "observer.enabled=false"}},
      {"polar_mpc_do", {"controller.type=mpc", "mpc.model=polar", "observer.enabled=true"}},
      {"polar_mpc", {"controller.type=mpc", "mpc.model=polar", "observer.enabled=false"}},
      {"kanayama", {"controller.type=kanayama", "observer.enabled=false"}},
      {"kanayama_do", {"controller.type=kanayama", "observer.enabled=true"}},
  };
  return kVariants;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

void requireSameLength(const std::vector<std::string>& names, const std::vector<Metrics>& runs) {
  if (names.size() != runs.size()) {
    throw std::invalid_argument("comparison table: " + std::to_string(names.size()) +
                                " names for " + std::to_string(runs.size()) + " runs");
  }
}

}  // namespace

std::vector<std::string> knownVariants() {
  std::vector<std::string> names;
  for (const auto& v : variantTable()) names.emplace_back(v.name);
  return names;
}

std::vector<std::string> variantOverrides(const std::string& name) {
  for (const auto& v : variantTable()) {
    if (name == v.name) return v.overrides;
  }
  std::string msg = "unknown controller variant '" + name + "'";
  const std::string close = closestMatch(name, knownVariants());
  if (!close.empty()) msg += " (did you mean '" + close + "'?)";
  throw ConfigError(msg + "; known variants: " + joinNames(knownVariants()));
}

Config applyVariant(const Config& base, const std::string& name) {
  Config c = base;
  for (const auto& o : variantOverrides(name)) c.set(o);
  return c;
}

std::vector<Config> variantConfigs(const Config& base, const std::vector<std::string>& names) {
  std::vector<Config> configs;
  configs.reserve(names.size());
  for (const auto& name : names) {
    Config c = applyVariant(base, name);  // an unknown name already names itself
    try {
      buildScenario(c);
    } catch (const std::invalid_argument& e) {
      throw ConfigError("controller variant '" + name + "': " + e.what());
    }
    configs.push_back(std::move(c));
  }
  return configs;
}

std::vector<std::string> parseVariantList(const std::string& list) {
  if (trimBlanks(list).empty()) {
    throw ConfigError("empty controller variant list; known variants: " +
                      joinNames(knownVariants()));
  }
  std::vector<std::string> names;
  for (const std::string& name : splitCommaList(list, "controller variant list '" + list + "'")) {
    if (name.empty()) throw ConfigError("empty entry in controller variant list '" + list + "'");
    variantOverrides(name);  // throws for an unknown name
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      throw ConfigError("controller variant '" + name + "' listed twice in '" + list + "'");
    }
    names.push_back(name);
  }
  return names;
}

std::string comparisonMarkdown(const std::vector<std::string>& names,
                               const std::vector<Metrics>& runs) {
  requireSameLength(names, runs);
  std::vector<std::size_t> order(names.size());
  std::iota(order.begin(), order.end(), 0);
  auto key = [&](std::size_t i) { return metricOrNan(runs[i], "rms_position_error_m_ss"); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double ka = key(a), kb = key(b);
    if (std::isnan(kb)) return !std::isnan(ka);
    return !std::isnan(ka) && ka < kb;
  });
  std::vector<std::string> header = {"rank", "variant"};
  for (const auto& c : reportColumns()) header.emplace_back(c.md_header);
  std::string md = markdownRow(header) + markdownSeparator(header.size());
  for (std::size_t r = 0; r < order.size(); ++r) {
    std::vector<std::string> row = {std::to_string(r + 1), names[order[r]]};
    for (const auto& c : reportColumns()) row.push_back(markdownCell(runs[order[r]], c));
    md += markdownRow(row);
  }
  return md;
}

std::string comparisonCsv(const std::vector<std::string>& names, const std::vector<Metrics>& runs) {
  requireSameLength(names, runs);
  std::string csv = "variant";
  for (const auto& c : reportColumns()) csv += std::string(",") + c.metric;
  csv += "\n";
  for (std::size_t i = 0; i < names.size(); ++i) {
    csv += csvField(names[i]);
    for (const auto& c : reportColumns()) csv += "," + csvCell(runs[i], c);
    csv += "\n";
  }
  return csv;
}

}  // namespace agtrack
