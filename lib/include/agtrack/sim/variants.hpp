#pragma once
// Named controller presets for `agtrack compare`, and the comparison table of their runs.

#include <string>
#include <vector>

#include "agtrack/io/config.hpp"
#include "agtrack/metrics/metrics.hpp"

namespace agtrack {

/// The preset names, in their canonical order: mpc_do, mpc, polar_mpc_do, polar_mpc, kanayama,
/// kanayama_do ("_do": with the disturbance observer's feed-forward).
std::vector<std::string> knownVariants();

/// The overrides ("section.key=value") of a preset. They touch only [controller] type,
/// [mpc] model and [observer] enabled, so every variant of one base config sees the same
/// reference, disturbance realisation, noise and initial state. Throws ConfigError listing the
/// known names for an unknown one.
std::vector<std::string> variantOverrides(const std::string& name);

/// `base` with the preset's overrides applied.
Config applyVariant(const Config& base, const std::string& name);

/// One config per name (applyVariant), each scenario built once before anything runs, so a
/// variant the base config cannot support (e.g. an observer without disturbance blocks) fails
/// at once. Throws ConfigError naming the variant.
std::vector<Config> variantConfigs(const Config& base, const std::vector<std::string>& names);

/// "a,b,c" (spaces around names ignored) -> names, each checked with variantOverrides. Throws
/// ConfigError for an empty list, an empty entry, an unknown name or a duplicate.
std::vector<std::string> parseVariantList(const std::string& list);

/// A Markdown table, one row per variant ranked by steady-state RMS position error (ties and
/// missing values keep the given order, missing last), units in the header, "n/a" where a
/// metric was not computed. `names` and `runs` (the metrics of each variant's run) have the same
/// length.
std::string comparisonMarkdown(const std::vector<std::string>& names,
                               const std::vector<Metrics>& runs);

/// One row per variant in the given order: variant, then the metrics of the Markdown table in
/// SI units (column names are the metric names), 10 significant digits.
std::string comparisonCsv(const std::vector<std::string>& names, const std::vector<Metrics>& runs);

}  // namespace agtrack
