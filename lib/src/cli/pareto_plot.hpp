#pragma once
// The Pareto plot of a sweep (private to the CLI).

#include <string>
#include <vector>

#include "agtrack/sim/scenario.hpp"

namespace agtrack::cli {

/// Two panels: steady-state RMS error against control effort and against the median solve
/// time; the Pareto-optimal configurations highlighted.
void writeParetoPlot(const std::string& path, const std::vector<RunOutcome>& outcomes,
                     const std::vector<bool>& front);

}  // namespace agtrack::cli
