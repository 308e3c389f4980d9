#pragma once
// The metric columns shared by the compare, sweep and Monte Carlo tables, and their formatting.

#include <string>
#include <vector>

#include "agtrack/metrics/metrics.hpp"

namespace agtrack {

/// One metric as a table column: Markdown shows value * md_scale with md_decimals decimals under
/// md_header (which names the unit); CSV shows the SI value under the metric name.
struct ReportColumn {
  const char* metric;
  const char* md_header;
  double md_scale;
  int md_decimals;
};

/// The columns of every experiment table, in order (doc/outputs.md metric names).
const std::vector<ReportColumn>& reportColumns();

/// `value` for Markdown ("n/a" when not finite).
std::string formatMarkdownValue(double value, const ReportColumn& column);
/// The column's cell of `metrics` for Markdown ("n/a" when missing or not finite).
std::string markdownCell(const Metrics& metrics, const ReportColumn& column);
/// 17 significant digits ("%.17g"): strtod reads back the same double, so a value stored this
/// way (a perturbed option, a shard's metric) is bit-identical to the original.
std::string formatRoundTrip(double value);
/// 10 significant digits, "nan"/"inf"/"-inf" when not finite.
std::string formatCsvNumber(double value);
/// The column's cell of `metrics` for CSV ("n/a" when missing).
std::string csvCell(const Metrics& metrics, const ReportColumn& column);
/// `text` as a CSV field: quoted (with doubled quotes) when it holds a comma, quote or newline.
std::string csvField(const std::string& text);
/// "| a | b |\n" and the matching "|---|---|\n" separator.
std::string markdownRow(const std::vector<std::string>& cells);
std::string markdownSeparator(std::size_t columns);
/// The value of `metric`, NaN when missing (for ranking: NaN sorts last).
double metricOrNan(const Metrics& metrics, const std::string& metric);

}  // namespace agtrack
