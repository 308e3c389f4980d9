#pragma once
// The harmonic blocks of one section, one row (two for Z_i) per block in each key: freq_radps
// and decay_per_s, or z stacked; m; zeta0 (the plant's blocks only). Declared once in
// io/option_bindings.cpp (addHarmonicBlockRows).

#include <string>
#include <vector>

#include "agtrack/disturbance/exosystem.hpp"
#include "agtrack/io/config.hpp"

namespace agtrack {

struct HarmonicBlockKeys {
  std::string section;  ///< "disturbance" or "observer"
  /// The plant's blocks: m is required and zeta0 is read (default [0.05 0] per block). The
  /// observer's own model: m defaults to [1 0] per block and the initial states are zero.
  bool plant = true;
  /// At least one block: the section must give freq_radps or z ([observer] with model = own).
  bool required = false;
};

/// The blocks the section defines; none when it gives neither freq_radps nor z (an error when
/// `required`). Throws
/// ConfigError naming the file, section and key for inconsistent sizes or a missing m.
std::vector<HarmonicBlock> harmonicBlocksFromConfig(const Config& c, const HarmonicBlockKeys& keys,
                                                    double T);

}  // namespace agtrack
