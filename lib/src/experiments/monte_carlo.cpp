#include "agtrack/sim/monte_carlo.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "agtrack/model/types.hpp"
#include "agtrack/setup/controller_setup.hpp"
#include "agtrack/sim/batch.hpp"
#include "io/option_bindings.hpp"
#include "report_table.hpp"

namespace agtrack {

namespace {

constexpr int kMaxSeed = 2147483647;  // simulation.seed range

struct RunDraws {
  double dx, dy, dtheta_deg;
  std::array<double, kMaxHarmonics> phase;
  int seed;
};

// Always the same draws in the same order, whichever perturbations are enabled, so enabling one
// does not change the others.
RunDraws drawRun(const MonteCarloOptions& o, int i) {
  const auto s = o.seed;
  const auto k = static_cast<std::uint64_t>(i);
  std::seed_seq seq{static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(s >> 32),
                    static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(k >> 32)};
  std::mt19937_64 rng(seq);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * kPi);
  std::uniform_int_distribution<int> seed(0, kMaxSeed);
  RunDraws d{};
  d.dx = o.pose_offset_m * normal(rng);
  d.dy = o.pose_offset_m * normal(rng);
  d.dtheta_deg = o.heading_offset_deg * normal(rng);
  for (double& p : d.phase) p = angle(rng);
  d.seed = seed(rng);
  return d;
}

// Perturbed values are written round-trip exact, so a zero offset leaves a value bit-identical.
void rotateDisturbancePhases(const Config& base, const RunDraws& d, Config& c) {
  const std::vector<HarmonicBlock> blocks =
      disturbanceBlocksFromConfig(base, simulationOptions(base).period_s);
  if (blocks.empty()) return;
  std::string rows;
  for (size_t b = 0; b < blocks.size(); ++b) {
    const Eigen::Vector2d& z = blocks[b].zeta0;  // as given, or the default [0.05 0]
    const double ca = std::cos(d.phase[b]), sa = std::sin(d.phase[b]);
    rows += (b == 0 ? "" : "; ") + formatRoundTrip(ca * z(0) - sa * z(1)) + " " +
            formatRoundTrip(sa * z(0) + ca * z(1));
  }
  c.set("disturbance.zeta0=[" + rows + "]");
}

// Means and spreads of step counts are fractional: one decimal more than the count itself.
std::string stat(double v, const ReportColumn* column) {
  if (!column) return formatMarkdownValue(v, {"", "", 1.0, 6});
  ReportColumn c = *column;
  if (c.md_decimals == 0) c.md_decimals = 1;
  return formatMarkdownValue(v, c);
}

}  // namespace

void MonteCarloOptions::validate() const {
  if (runs < 1 || runs > kMaxBatchRuns) {
    throw ConfigError("Monte Carlo runs = " + std::to_string(runs) + ": must be in [1, " +
                      std::to_string(kMaxBatchRuns) + "]");
  }
  if (!(std::isfinite(pose_offset_m) && pose_offset_m >= 0)) {
    throw ConfigError("Monte Carlo pose_offset_m = " + formatRoundTrip(pose_offset_m) +
                      ": must be a finite number >= 0");
  }
  if (!(std::isfinite(heading_offset_deg) && heading_offset_deg >= 0)) {
    throw ConfigError("Monte Carlo heading_offset_deg = " + formatRoundTrip(heading_offset_deg) +
                      ": must be a finite number >= 0");
  }
}

Config monteCarloConfig(const Config& base, const MonteCarloOptions& o, int run) {
  o.validate();
  if (run < 0 || run >= o.runs) {
    throw ConfigError("Monte Carlo run " + std::to_string(run + 1) +
                      " does not exist (runs = " + std::to_string(o.runs) + ")");
  }
  const RunDraws d = drawRun(o, run);
  Config c = base;
  if (o.pose_offset_m > 0) {
    c.set("robot.x0=" + formatRoundTrip(base.getDouble("robot", "x0") + d.dx));
    c.set("robot.y0=" + formatRoundTrip(base.getDouble("robot", "y0") + d.dy));
  }
  if (o.heading_offset_deg > 0) {
    c.set("robot.theta0_deg=" +
          formatRoundTrip(base.getDouble("robot", "theta0_deg") + d.dtheta_deg));
  }
  if (o.random_disturbance_phase) rotateDisturbancePhases(base, d, c);
  if (o.noise) c.set("simulation.seed=" + std::to_string(d.seed));
  return c;
}

std::vector<Config> monteCarloConfigs(const Config& base, const MonteCarloOptions& o) {
  o.validate();
  std::vector<Config> configs;
  configs.reserve(static_cast<std::size_t>(o.runs));
  for (int i = 0; i < o.runs; ++i) configs.push_back(monteCarloConfig(base, o, i));
  return configs;
}

std::vector<std::string> monteCarloMetricNames() {
  std::vector<std::string> names;
  for (const auto& c : reportColumns()) names.emplace_back(c.metric);
  names.emplace_back("rms_disturbance_estimation_error_ss");
  return names;
}

MonteCarloSummary summarize(const std::vector<Metrics>& runs) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  MonteCarloSummary s;
  s.runs = static_cast<int>(runs.size());
  for (const auto& name : monteCarloMetricNames()) {
    MetricStatistics m;
    m.name = name;
    double sum = 0.0, worst = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const double v = metricOrNan(runs[i], name);
      if (!std::isfinite(v)) continue;
      ++m.count;
      sum += v;
      if (v > worst) {
        worst = v;
        m.worst_run = static_cast<int>(i);
      }
    }
    m.mean = m.count > 0 ? sum / m.count : kNan;
    double ss = 0.0;  // two-pass: no cancellation for small spreads around large means
    for (const auto& run : runs) {
      const double v = metricOrNan(run, name);
      if (std::isfinite(v)) ss += (v - m.mean) * (v - m.mean);
    }
    m.stddev = m.count > 1 ? std::sqrt(ss / (m.count - 1)) : (m.count == 1 ? 0.0 : kNan);
    m.worst = m.count > 0 ? worst : kNan;
    s.metrics.push_back(m);
  }
  return s;
}

std::string monteCarloMarkdown(const MonteCarloSummary& summary) {
  std::string md =
      markdownRow({"metric", "runs", "mean", "std", "worst", "worst run"}) + markdownSeparator(6);
  for (const auto& m : summary.metrics) {
    const ReportColumn* column = nullptr;
    for (const auto& c : reportColumns()) {
      if (m.name == c.metric) column = &c;
    }
    const std::string label = column ? column->md_header : m.name;
    md += markdownRow({label, std::to_string(m.count), stat(m.mean, column), stat(m.stddev, column),
                       stat(m.worst, column),
                       m.worst_run >= 0 ? std::to_string(m.worst_run + 1) : "n/a"});
  }
  return md;
}

std::string monteCarloCsv(const MonteCarloSummary& summary) {
  std::string csv = "metric,count,mean,std,worst,worst_run\n";
  for (const auto& m : summary.metrics) {
    csv += m.name + "," + std::to_string(m.count) + "," + formatCsvNumber(m.mean) + "," +
           formatCsvNumber(m.stddev) + "," + formatCsvNumber(m.worst) + "," +
           (m.worst_run >= 0 ? std::to_string(m.worst_run + 1) : "n/a") + "\n";
  }
  return csv;
}

std::string monteCarloRunsCsv(const std::vector<Metrics>& runs) {
  const std::vector<std::string> names = monteCarloMetricNames();
  std::string csv = "run";
  for (const auto& n : names) csv += "," + n;
  csv += "\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    csv += std::to_string(i + 1);
    for (const auto& n : names) {
      csv += "," + (runs[i].has(n) ? formatCsvNumber(runs[i].get(n)) : std::string("n/a"));
    }
    csv += "\n";
  }
  return csv;
}

}  // namespace agtrack
