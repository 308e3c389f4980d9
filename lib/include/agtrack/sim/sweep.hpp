#pragma once
// Parameter sweeps (`agtrack sweep --set-grid section.key=v1,v2,...`) and their Pareto front.

#include <array>
#include <string>
#include <vector>

#include "agtrack/io/config.hpp"
#include "agtrack/metrics/metrics.hpp"

namespace agtrack {

/// One swept option and its values, as written after "section.key=".
struct GridAxis {
  std::string key;                  ///< "section.key"
  std::vector<std::string> values;  ///< raw option values, in the given order
};

/// "section.key=v1,v2,v3". Values are split on commas outside brackets, so "[1, 2],[3, 4]" is two
/// vectors and "[1 0; 0 1]" one matrix; spaces around a value are dropped. Throws ConfigError
/// naming the entry for a missing '=', a key without "section.", an empty value, unbalanced
/// brackets, a line break in a value or a repeated value. Values are checked against the option
/// registry only when applied (gridConfigs).
GridAxis parseGridAxis(const std::string& text);

/// The Cartesian product of the axes, each combination a list of "section.key=value" in axis
/// order; the first axis varies slowest, the last fastest. No axes: one empty combination.
/// Throws ConfigError when two axes name the same key or the grid has more than kMaxBatchRuns
/// combinations.
std::vector<std::vector<std::string>> gridAssignments(const std::vector<GridAxis>& axes);

/// "section.key=value, section.key=value" (a combination in messages and labels).
std::string describeAssignment(const std::vector<std::string>& assignment);

/// One Config per combination: `base` with the combination applied, then every scenario built
/// once (validates cross-key rules such as steady_state_start_s < duration_s) before anything
/// runs. Throws ConfigError naming the combination's index and assignments.
std::vector<Config> gridConfigs(const Config& base,
                                const std::vector<std::vector<std::string>>& assignments);
/// Combination `i` (0-based) of gridConfigs alone, e.g. the runs of one shard.
Config gridConfig(const Config& base, const std::vector<std::vector<std::string>>& assignments,
                  std::size_t i);

/// For each point, whether no other point dominates it (all minimised: another point is no worse
/// in every coordinate and strictly better in one). Equal points do not dominate each other. A
/// point with a NaN coordinate is never on the front and dominates nothing.
std::vector<bool> paretoFront(const std::vector<std::array<double, 3>>& points);

/// (rms_position_error_m_ss, control_effort, solve_time_median_s) of each run, NaN when
/// missing, and their Pareto front.
std::vector<bool> sweepParetoFront(const std::vector<Metrics>& runs);

/// Markdown: the varied keys as leading columns, then the metrics (units in the header) and a
/// "pareto" column ("*" on the front), one row per combination in the given order.
std::string sweepMarkdown(const std::vector<GridAxis>& axes,
                          const std::vector<std::vector<std::string>>& assignments,
                          const std::vector<Metrics>& runs);
/// CSV of the same: key columns, SI metrics (10 significant digits), pareto as 1/0.
std::string sweepCsv(const std::vector<GridAxis>& axes,
                     const std::vector<std::vector<std::string>>& assignments,
                     const std::vector<Metrics>& runs);

}  // namespace agtrack
