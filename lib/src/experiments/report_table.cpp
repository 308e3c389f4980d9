#include "report_table.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace agtrack {

const std::vector<ReportColumn>& reportColumns() {
  // Distances in mm and times in ms in Markdown: the errors of interest are a few mm and the
  // solves a few ms, which read badly as 0.00312 m.
  static const std::vector<ReportColumn> kColumns = {
      {"rms_position_error_m_ss", "RMS pos. ss [mm]", 1e3, 3},
      {"rms_position_error_m", "RMS pos. [mm]", 1e3, 3},
      {"max_position_error_m_ss", "max pos. ss [mm]", 1e3, 3},
      {"max_position_error_m", "max pos. [mm]", 1e3, 3},
      {"rms_lateral_error_m_ss", "RMS lat. ss [mm]", 1e3, 3},
      {"rms_heading_error_rad_ss", "RMS heading ss [mrad]", 1e3, 3},
      {"control_effort", "effort [int v^2+w^2 dt]", 1.0, 4},
      {"slack_active_steps", "slack steps", 1.0, 0},
      {"fallback_steps", "fallback steps", 1.0, 0},
      {"solve_time_median_s", "solve median [ms]", 1e3, 3},
      {"solve_time_p99_s", "solve p99 [ms]", 1e3, 3},
  };
  return kColumns;
}

std::string formatMarkdownValue(double value, const ReportColumn& column) {
  if (!std::isfinite(value)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", column.md_decimals, value * column.md_scale);
  return buf;
}

std::string markdownCell(const Metrics& metrics, const ReportColumn& column) {
  if (!metrics.has(column.metric)) return "n/a";
  return formatMarkdownValue(metrics.get(column.metric), column);
}

std::string formatRoundTrip(double value) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

std::string formatCsvNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", value);
  return buf;
}

std::string csvCell(const Metrics& metrics, const ReportColumn& column) {
  if (!metrics.has(column.metric)) return "n/a";
  return formatCsvNumber(metrics.get(column.metric));
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char ch : text) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

std::string markdownRow(const std::vector<std::string>& cells) {
  std::string row = "|";
  for (const auto& c : cells) {
    std::string escaped;  // a '|' inside a cell would split it
    for (const char ch : c) escaped += ch == '|' ? std::string("\\|") : std::string(1, ch);
    row += " " + escaped + " |";
  }
  return row + "\n";
}

std::string markdownSeparator(std::size_t columns) {
  std::string row = "|";
  for (std::size_t i = 0; i < columns; ++i) row += "---|";
  return row + "\n";
}

double metricOrNan(const Metrics& metrics, const std::string& metric) {
  return metrics.has(metric) ? metrics.get(metric) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace agtrack
