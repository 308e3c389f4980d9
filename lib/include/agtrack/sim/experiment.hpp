#pragma once
// An experiment (controller comparison, sweep or Monte Carlo study) as plain data: what the
// command asked for. Every shard stores its canonical text (the definition), so `agtrack merge`
// can rebuild the report from the shards alone and refuse shards of different experiments.

#include <string>
#include <vector>

#include "agtrack/io/config.hpp"
#include "agtrack/sim/monte_carlo.hpp"
#include "agtrack/sim/sweep.hpp"

namespace agtrack {

enum class ExperimentKind { kCompare, kSweep, kMonteCarlo };

/// "compare", "sweep" or "montecarlo" (the command).
const char* experimentKindName(ExperimentKind kind);

struct Experiment {
  ExperimentKind kind = ExperimentKind::kMonteCarlo;
  std::vector<std::string> variants;  ///< compare: the controller variants, in order
  std::vector<GridAxis> axes;         ///< sweep: the grid, first axis slowest
  MonteCarloOptions monte_carlo;      ///< montecarlo
  std::string base_ini;               ///< effectiveIni() of the config the runs derive from

  /// The number of runs: variants, grid combinations or Monte Carlo runs.
  int runCount() const;
  /// One name per run, in run order: the variant, the combination ("mpc.horizon=5, ...") or
  /// "Monte Carlo run i/n" (1-based).
  std::vector<std::string> runLabels() const;
  /// The configs of `runs` (0-based, a subset of [0, runCount())) from `base`, the config whose
  /// effectiveIni() is base_ini: applyVariant, gridConfig or monteCarloConfig per run; compare
  /// and sweep build each scenario once to check it (ConfigError naming the run).
  std::vector<Config> runConfigs(const Config& base, const std::vector<int>& runs) const;
};

/// The canonical text of `e`: a format line, the agtrack version, the command, its parameters one
/// per line (doubles round-trip exact), the run count, then base_ini. Equal experiments give
/// equal text; the thread count and output folder are not part of it.
std::string experimentDefinition(const Experiment& e);

/// experimentDefinition's text back to the experiment. Throws DataError naming `where` (and the
/// line) for another format, another agtrack version, a missing, unknown or malformed line, or
/// text that is not exactly what experimentDefinition writes.
Experiment parseExperimentDefinition(const std::string& text, const std::string& where);

/// 64-bit FNV-1a of `text` as 16 hex digits: names an experiment definition or a shard's metrics
/// file in the shard markers (a check against damage and mix-ups, not against forgery).
std::string textHash(const std::string& text);

}  // namespace agtrack
