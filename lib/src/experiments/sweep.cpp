#include "agtrack/sim/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <stdexcept>

#include "agtrack/io/config.hpp"
#include "agtrack/sim/batch.hpp"
#include "agtrack/sim/scenario.hpp"
#include "report_table.hpp"

namespace agtrack {

namespace {

std::string valueOf(const std::string& assignment) {
  return assignment.substr(assignment.find('=') + 1);
}

void requireSizes(const std::vector<std::vector<std::string>>& assignments,
                  const std::vector<Metrics>& runs) {
  if (assignments.size() != runs.size()) {
    throw std::invalid_argument("sweep table: " + std::to_string(assignments.size()) +
                                " combinations for " + std::to_string(runs.size()) + " runs");
  }
}

}  // namespace

GridAxis parseGridAxis(const std::string& text) {
  const std::string where = "--set-grid '" + text + "'";
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) {
    throw ConfigError(where + ": expected section.key=v1,v2,... (no '=')");
  }
  GridAxis axis;
  axis.key = trimBlanks(text.substr(0, eq));
  const std::size_t dot = axis.key.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == axis.key.size() ||
      axis.key.find_first_of(" \t") != std::string::npos) {
    throw ConfigError(where + ": the key must be section.key, got '" + axis.key + "'");
  }
  axis.values = splitCommaList(text.substr(eq + 1), where);
  for (std::size_t i = 0; i < axis.values.size(); ++i) {
    if (axis.values[i].empty()) {
      throw ConfigError(where + ": value " + std::to_string(i + 1) + " is empty");
    }
    if (axis.values[i].find_first_of("\n\r") != std::string::npos) {
      throw ConfigError(where + ": value " + std::to_string(i + 1) + " holds a line break");
    }
    const auto earlier_end = axis.values.begin() + static_cast<std::ptrdiff_t>(i);
    if (std::find(axis.values.begin(), earlier_end, axis.values[i]) != earlier_end) {
      throw ConfigError(where + ": value '" + axis.values[i] + "' is listed twice");
    }
  }
  return axis;
}

std::vector<std::vector<std::string>> gridAssignments(const std::vector<GridAxis>& axes) {
  for (std::size_t a = 0; a < axes.size(); ++a) {
    for (std::size_t b = 0; b < a; ++b) {
      if (axes[a].key == axes[b].key) {
        throw ConfigError("--set-grid: key '" + axes[a].key + "' is swept twice");
      }
    }
  }
  double combinations = 1.0;  // in floating point: 20 axes of 100 values must not overflow
  for (const auto& axis : axes) combinations *= static_cast<double>(axis.values.size());
  if (combinations > kMaxBatchRuns) {
    char count[32];
    std::snprintf(count, sizeof count, "%.6g", combinations);
    throw ConfigError(std::string("--set-grid: the grid has ") + count +
                      " combinations, more than the " + std::to_string(kMaxBatchRuns) +
                      " runs an experiment may have");
  }
  std::vector<std::vector<std::string>> out = {{}};
  for (const auto& axis : axes) {  // each axis multiplies the list; later axes vary faster
    std::vector<std::vector<std::string>> next;
    next.reserve(out.size() * axis.values.size());
    for (const auto& prefix : out) {
      for (const auto& v : axis.values) {
        next.push_back(prefix);
        next.back().push_back(axis.key + "=" + v);
      }
    }
    out = std::move(next);
  }
  return out;
}

std::string describeAssignment(const std::vector<std::string>& assignment) {
  std::string out;
  for (const auto& a : assignment) out += (out.empty() ? "" : ", ") + a;
  return out.empty() ? "(base config)" : out;
}

Config gridConfig(const Config& base, const std::vector<std::vector<std::string>>& assignments,
                  std::size_t i) {
  try {
    Config c = base;
    for (const auto& a : assignments.at(i)) c.set(a);
    buildScenario(c);  // cross-key checks now, not after hours of other runs
    return c;
  } catch (const std::invalid_argument& e) {
    throw ConfigError("sweep combination " + std::to_string(i + 1) + "/" +
                      std::to_string(assignments.size()) + " (" +
                      describeAssignment(assignments[i]) + "): " + e.what());
  }
}

std::vector<Config> gridConfigs(const Config& base,
                                const std::vector<std::vector<std::string>>& assignments) {
  std::vector<Config> configs;
  configs.reserve(assignments.size());
  for (std::size_t i = 0; i < assignments.size(); ++i) {
    configs.push_back(gridConfig(base, assignments, i));
  }
  return configs;
}

std::vector<bool> paretoFront(const std::vector<std::array<double, 3>>& points) {
  auto hasNan = [](const std::array<double, 3>& p) {
    return std::any_of(p.begin(), p.end(), [](double x) { return std::isnan(x); });
  };
  auto dominates = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    bool strictly = false;
    for (int k = 0; k < 3; ++k) {
      if (a[k] > b[k]) return false;
      if (a[k] < b[k]) strictly = true;
    }
    return strictly;
  };
  std::vector<bool> front(points.size(), false);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (hasNan(points[i])) continue;
    front[i] = std::none_of(points.begin(), points.end(), [&](const auto& other) {
      return !hasNan(other) && dominates(other, points[i]);
    });
  }
  return front;
}

std::vector<bool> sweepParetoFront(const std::vector<Metrics>& runs) {
  std::vector<std::array<double, 3>> points;
  points.reserve(runs.size());
  for (const auto& m : runs) {
    points.push_back({metricOrNan(m, "rms_position_error_m_ss"), metricOrNan(m, "control_effort"),
                      metricOrNan(m, "solve_time_median_s")});
  }
  return paretoFront(points);
}

std::string sweepMarkdown(const std::vector<GridAxis>& axes,
                          const std::vector<std::vector<std::string>>& assignments,
                          const std::vector<Metrics>& runs) {
  requireSizes(assignments, runs);
  const std::vector<bool> front = sweepParetoFront(runs);
  std::vector<std::string> header;
  for (const auto& a : axes) header.push_back(a.key);
  for (const auto& c : reportColumns()) header.emplace_back(c.md_header);
  header.emplace_back("pareto");
  std::string md = markdownRow(header) + markdownSeparator(header.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::vector<std::string> row;
    for (const auto& a : assignments[i]) row.push_back(valueOf(a));
    for (const auto& c : reportColumns()) row.push_back(markdownCell(runs[i], c));
    row.emplace_back(front[i] ? "*" : "");
    md += markdownRow(row);
  }
  return md;
}

std::string sweepCsv(const std::vector<GridAxis>& axes,
                     const std::vector<std::vector<std::string>>& assignments,
                     const std::vector<Metrics>& runs) {
  requireSizes(assignments, runs);
  const std::vector<bool> front = sweepParetoFront(runs);
  std::string csv;
  for (const auto& a : axes) csv += csvField(a.key) + ",";
  for (const auto& c : reportColumns()) csv += std::string(c.metric) + ",";
  csv += "pareto\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (const auto& a : assignments[i]) csv += csvField(valueOf(a)) + ",";
    for (const auto& c : reportColumns()) csv += csvCell(runs[i], c) + ",";
    csv += front[i] ? "1\n" : "0\n";
  }
  return csv;
}

}  // namespace agtrack
