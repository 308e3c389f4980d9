#pragma once
// The option table itself (private): one entry per accepted key.

#include <vector>

#include "agtrack/io/options.hpp"

namespace agtrack {

std::vector<OptionDef> buildOptionTable();

}  // namespace agtrack
