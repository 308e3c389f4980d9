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

enum class SampleState { kDrawn, kNonFinite, kNonPositive };

/// Whether sample `i` of `s` is drawn: every coordinate its kind uses is drawable (z only for
/// 3-D series; reference lines and spans use x or y alone) and, on a log y axis, y > 0.
inline SampleState sampleState(const Series& s, std::size_t i, bool log_y) {
  const bool uses_x = s.kind != Series::Kind::kHLine;
  const bool uses_y = s.kind != Series::Kind::kVLines && s.kind != Series::Kind::kVSpan;
  if ((uses_x && !drawable(s.x[i])) || (uses_y && !drawable(s.y[i])) ||
      (!s.z.empty() && !drawable(s.z[i]))) {
    return SampleState::kNonFinite;
  }
  if (log_y && uses_y && !(s.y[i] > 0.0)) return SampleState::kNonPositive;
  return SampleState::kDrawn;
}

inline bool drawnSample(const Series& s, std::size_t i, bool log_y) {
  return sampleState(s, i, log_y) == SampleState::kDrawn;
}

}  // namespace agtrack::plot_detail
