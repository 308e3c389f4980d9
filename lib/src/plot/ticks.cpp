#include "agtrack/plot/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "sample.hpp"

namespace agtrack {
namespace {

// A span below this fraction of the magnitude is a few hundred ulps: ticks there would be
// indistinguishable after rounding, so such data is treated as constant.
constexpr double kRelativeFlatSpan = 1e-13;
// Data below this magnitude (a flipped bit in a recorded zero, a denormal) is zero to a plot:
// steps there are denormal too, and a span divided by them counts billions of ticks.
constexpr double kNegligibleMagnitude = 1e-250;
// Ticks are k * step; this slack in k keeps bounds such as 0.3 = 3 * 0.1 inside the range.
constexpr double kTickSlack = 1e-9;
constexpr int kMaxDecimals = 12;

// Smallest number of decimals that represents x (> 0) exactly enough for a tick label.
int decimalsFor(double x) {
  for (int d = 0; d < kMaxDecimals; ++d) {
    const double scaled = x * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) return d;
  }
  return kMaxDecimals;
}

long long tickCount(double lo, double hi, double step) {
  const double k0 = std::ceil(lo / step - kTickSlack);
  const double k1 = std::floor(hi / step + kTickSlack);
  return static_cast<long long>(k1 - k0) + 1;
}

std::string formatScientific(double value, double step) {
  if (value == 0.0) return "0";
  int exponent = static_cast<int>(std::floor(std::log10(std::abs(value)) + 1e-9));
  int decimals = decimalsFor(step / std::pow(10.0, exponent));
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value / std::pow(10.0, exponent));
  std::string mantissa = buffer;
  // Rounding can carry into a new digit ("10.0"); renormalise instead of printing it.
  const std::string digits = mantissa[0] == '-' ? mantissa.substr(1) : mantissa;
  if (digits.rfind("10", 0) == 0) {
    ++exponent;
    decimals = std::max(0, decimals - 1);
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value / std::pow(10.0, exponent));
    mantissa = buffer;
  }
  return mantissa + "e" + std::to_string(exponent);
}

}  // namespace

std::pair<double, double> dataRange(const std::vector<double>& values) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const double v : values) {
    if (!plot_detail::drawable(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {lo, hi};
}

std::pair<double, double> axisRange(double lo, double hi, double padding_fraction) {
  if (!(lo <= hi)) return {0.0, 1.0};
  const double magnitude = std::max(std::abs(lo), std::abs(hi));
  if (magnitude < kNegligibleMagnitude) return {-1.0, 1.0};
  if (hi - lo <= kRelativeFlatSpan * magnitude) {
    const double center = 0.5 * (lo + hi);
    const double half = std::abs(center) < kNegligibleMagnitude ? 1.0 : 0.05 * std::abs(center);
    return {center - half, center + half};
  }
  const double pad = padding_fraction * (hi - lo);
  if (!std::isfinite(pad) || !std::isfinite(lo - pad) || !std::isfinite(hi + pad)) return {lo, hi};
  return {lo - pad, hi + pad};
}

double niceStep(double lo, double hi, int max_ticks) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    throw std::invalid_argument("niceStep: range bounds must be finite");
  }
  if (max_ticks < 2) throw std::invalid_argument("niceStep: max_ticks must be >= 2");
  if (lo > hi) std::swap(lo, hi);
  const double span = hi - lo;
  if (!(span > 0.0) || !std::isfinite(span)) return 0.0;
  const double raw = span / (max_ticks - 1);
  const int first_exponent = static_cast<int>(std::floor(std::log10(raw))) - 1;
  for (int exponent = first_exponent; exponent < first_exponent + 4; ++exponent) {
    for (const double mantissa : {1.0, 2.0, 5.0}) {
      const double step = mantissa * std::pow(10.0, exponent);
      if (step > 0.0 && tickCount(lo, hi, step) <= max_ticks) return step;
    }
  }
  return 10.0 * std::pow(10.0, first_exponent + 3);  // unreachable: 10 * raw always fits
}

std::vector<double> niceTicks(double lo, double hi, int max_ticks) {
  const double step = niceStep(lo, hi, max_ticks);
  if (lo > hi) std::swap(lo, hi);
  if (step == 0.0) return hi == lo ? std::vector<double>{lo} : std::vector<double>{lo, hi};
  const double k0 = std::ceil(lo / step - kTickSlack);
  const double k1 = std::floor(hi / step + kTickSlack);
  std::vector<double> ticks;
  for (double k = k0; k <= k1; k += 1.0) ticks.push_back(k == 0.0 ? 0.0 : k * step);
  return ticks;
}

std::string formatTick(double value, double step) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  step = std::abs(step);
  if (!(step > 0.0) || !std::isfinite(step)) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
  }
  // Printing only the decimals the step needs is what hides representation error
  // (0.30000000000000004); values within rounding of zero would otherwise print as "-0".
  if (std::abs(value) < 1e-6 * step) return "0";
  if (step >= 1e5 || step < 1e-4) return formatScientific(value, step);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimalsFor(step), value);
  return buffer;
}

}  // namespace agtrack
