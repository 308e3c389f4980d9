#pragma once
// The option table itself (private): one entry per accepted key, in the order of the
// effective config.ini, assembled from the bindings of io/option_bindings.hpp.

#include <vector>

#include "agtrack/control/controller.hpp"
#include "agtrack/io/options.hpp"

namespace agtrack {

/// Harmonic blocks a config may define: rows of [disturbance] and [observer] z, m, freq_radps.
inline constexpr int kMaxHarmonicBlocks = kMaxHarmonics;

std::vector<OptionDef> buildOptionTable();

}  // namespace agtrack
