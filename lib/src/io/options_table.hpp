#pragma once
// The option table itself (private): one entry per accepted key.

#include <vector>

#include "agtrack/control/controller.hpp"
#include "agtrack/io/options.hpp"

namespace agtrack {

/// Harmonic blocks a config may define ([disturbance] Z1..Z12, ...).
inline constexpr int kMaxHarmonicBlocks = kMaxHarmonics;

std::vector<OptionDef> buildOptionTable();

}  // namespace agtrack
