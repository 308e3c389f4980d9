#pragma once
// Private: the one definition of "this sample is drawn" shared by ranges, notes and drawing.

#include <cmath>
#include <cstddef>

#include "agtrack/plot/axes.hpp"

namespace agtrack::plot_detail {

/// True when every coordinate of sample `i` of `s` is finite (z only for 3-D series).
inline bool finiteSample(const Series& s, std::size_t i) {
  return std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && (s.z.empty() || std::isfinite(s.z[i]));
}

}  // namespace agtrack::plot_detail
