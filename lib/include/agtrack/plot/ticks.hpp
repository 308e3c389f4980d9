#pragma once
// Axis scaling: data ranges, padded axis limits, "nice" 1-2-5 ticks and noise-free tick labels.
// Pure functions so they can be tested without rendering anything.

#include <string>
#include <utility>
#include <vector>

namespace agtrack {

/// Minimum and maximum of the drawable `values`: NaN, +-inf and magnitudes beyond 1e15 (which
/// no axis can show) are ignored. With no finite
/// entry the result is the empty range {+inf, -inf} (lo > hi), which merges correctly with
/// std::min/std::max when several series are combined.
std::pair<double, double> dataRange(const std::vector<double>& values);

/// Axis limits for data spanning [lo, hi]: widened by `padding_fraction` of the span on each
/// side. An empty range (lo > hi) gives [0, 1]; a constant (or numerically constant) range is
/// widened around its value by 5 % of its magnitude, or by 1 when the value is 0; data whose
/// magnitude is below 1e-250 counts as 0 and gives [-1, 1].
std::pair<double, double> axisRange(double lo, double hi, double padding_fraction = 0.05);

/// Step of the ticks `niceTicks` returns for the same arguments: 1, 2 or 5 times a power of 10,
/// the smallest one that puts at most `max_ticks` ticks inside [lo, hi].
double niceStep(double lo, double hi, int max_ticks);

/// Multiples of `niceStep(lo, hi, max_ticks)` inside [lo, hi] (ascending; lo and hi may come in
/// either order); at least two of them when max_ticks >= 6 (1-2-5 steps are up to 2.5x apart,
/// so fewer allowed ticks may leave a single one). A degenerate range lo == hi yields {lo}. Throws
/// std::invalid_argument for non-finite bounds or max_ticks < 2.
std::vector<double> niceTicks(double lo, double hi, int max_ticks);

/// Label for a tick `value` on an axis whose ticks are `step` apart: as many decimals as the
/// step needs and no more (0.1, not 0.100000001), "0" for values within rounding of zero, and
/// mantissa-exponent form ("2e11", "5e-13", "1.5e12") when the step is >= 1e5 or < 1e-4.
std::string formatTick(double value, double step);

/// Limits of a base-10 log axis for positive data spanning [lo, hi]: widened by
/// `padding_fraction` of the span in decades on each side. No positive data (lo > hi or
/// hi <= 0) gives [1, 10]; a constant range gives the decade centred on its value.
std::pair<double, double> logAxisRange(double lo, double hi, double padding_fraction = 0.05);

/// Ticks of a base-10 log axis.
struct LogTicks {
  std::vector<double> major;  ///< labelled, ascending
  std::vector<double> minor;  ///< unlabelled, ascending, none of them a major tick
  /// True when `major` are the linear niceTicks of a range too narrow for 1-2-5 steps.
  bool linear = false;
};

/// Ticks of a log axis over [lo, hi] (0 < lo < hi, either order): the decades 10^k, every
/// n-th (n = 2, 3, 5, 10, 20, ...) when more than `max_ticks` would fall inside; 1-2-5 steps
/// (1, 2, 5 x 10^k) when they fit in max_ticks; and, for a range holding fewer than two of
/// those, niceTicks(lo, hi, max_ticks) with `linear` set. Minor ticks: 2..9 x 10^k under
/// labelled decades, 3, 4, 6..9 x 10^k under 1-2-5 steps, the unlabelled decades under strided
/// ones, none when linear. Throws std::invalid_argument for bounds that are not finite and
/// positive, or max_ticks < 2.
LogTicks logTicks(double lo, double hi, int max_ticks);

/// Labels of log ticks (1-2-5 multiples of powers of ten): plain decimals ("0.001", "50") when
/// all of them lie in [1e-3, 1e4], else mantissa-exponent form for all ("1e-6", "5e-6", "1e0")
/// so that one axis never mixes the two.
std::vector<std::string> logTickLabels(const std::vector<double>& ticks);

}  // namespace agtrack
