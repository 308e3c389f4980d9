#pragma once
// Private: the one definition of "this sample is drawn" shared by ranges, notes and drawing.

#include <cmath>
#include <cstddef>

#include "agtrack/plot/axes.hpp"

namespace agtrack::plot_detail {

/// Largest magnitude drawn. Beyond it, spans, paddings and equal-aspect extents would overflow
/// (1e308 - -1e308 = inf) and tick labels lose all meaning, so such a value is skipped like NaN.
inline constexpr double kMaxDrawnMagnitude = 1e15;

/// Finite and within kMaxDrawnMagnitude.
inline bool drawable(double v) { return std::abs(v) <= kMaxDrawnMagnitude; }

/// True when every coordinate of sample `i` of `s` is drawable (z only for 3-D series).
inline bool finiteSample(const Series& s, std::size_t i) {
  return drawable(s.x[i]) && drawable(s.y[i]) && (s.z.empty() || drawable(s.z[i]));
}

}  // namespace agtrack::plot_detail
