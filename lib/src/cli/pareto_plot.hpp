#pragma once
// The Pareto plot of a sweep (private to the CLI).

#include <string>
#include <vector>

#include "agtrack/metrics/metrics.hpp"

namespace agtrack::cli {

/// Two panels: steady-state RMS error against control effort and against the median solve
/// time; the Pareto-optimal configurations highlighted.
void writeParetoPlot(const std::string& path, const std::vector<Metrics>& runs,
                     const std::vector<bool>& front);

}  // namespace agtrack::cli
