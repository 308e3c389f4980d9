#pragma once
// The option table itself (private): one entry per accepted key.

#include <vector>

#include "agtrack/io/options.hpp"

namespace agtrack {

/// Harmonic blocks a config may define ([disturbance] Z1..Z12, ...).
inline constexpr int kMaxHarmonicBlocks = 12;

std::vector<OptionDef> buildOptionTable();

}  // namespace agtrack
