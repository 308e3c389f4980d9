// Limits, ticks and labels of base-10 log axes: decades, 1-2-5 steps, strided decades for
// ranges of many decades, and a linear fallback for ranges narrower than 1-2-5 steps.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "agtrack/plot/ticks.hpp"

namespace agtrack {
namespace {

// Slack in log10 units that keeps bounds such as 1e-3 = 10^-3 inside [1e-3, 1].
constexpr double kDecadeSlack = 1e-9;
// Plain decimal labels cover this range; outside it every label takes the exponent form.
constexpr double kPlainLo = 1e-3, kPlainHi = 1e4;

bool inside(double v, double lo, double hi) {
  if (!(v > 0.0)) return false;
  const double l = std::log10(v);
  return l >= std::log10(lo) - kDecadeSlack && l <= std::log10(hi) + kDecadeSlack;
}

int floorDecade(double v) { return static_cast<int>(std::floor(std::log10(v) + kDecadeSlack)); }
int ceilDecade(double v) { return static_cast<int>(std::ceil(std::log10(v) - kDecadeSlack)); }

// m x 10^k inside [lo, hi] for every decade k and every m of `mantissas`, ascending.
std::vector<double> multiples(double lo, double hi, const std::vector<int>& mantissas) {
  std::vector<double> out;
  for (int k = floorDecade(lo); k <= floorDecade(hi); ++k) {
    for (const int m : mantissas) {
      const double v = m * std::pow(10.0, k);
      if (inside(v, lo, hi)) out.push_back(v);
    }
  }
  return out;
}

bool isMultipleOf(int k, int stride) { return ((k % stride) + stride) % stride == 0; }

int stridedCount(int k0, int k1, int stride) {
  int n = 0;
  for (int k = k0; k <= k1; ++k) n += isMultipleOf(k, stride) ? 1 : 0;
  return n;
}

// Smallest stride of 1, 2, 3, 5, 10, 20, 30, 50, ... decades that leaves at most max_ticks,
// skipping strides that would leave a single labelled decade when a larger one leaves two.
int decadeStride(int k0, int k1, int max_ticks) {
  int first_fit = 0;
  for (int base = 1; base <= 2 * (k1 - k0 + 1); base *= 10) {
    for (const int m : {1, 2, 3, 5}) {
      const int count = stridedCount(k0, k1, m * base);
      if (count > max_ticks) continue;
      if (count >= 2) return m * base;
      if (first_fit == 0) first_fit = m * base;
    }
  }
  return first_fit > 0 ? first_fit : k1 - k0 + 1;
}

LogTicks decadeTicks(double lo, double hi, int max_ticks) {
  LogTicks t;
  const int k0 = ceilDecade(lo), k1 = floorDecade(hi);
  const int stride = decadeStride(k0, k1, max_ticks);
  for (int k = k0; k <= k1; ++k) {
    (isMultipleOf(k, stride) ? t.major : t.minor).push_back(std::pow(10.0, k));
  }
  if (stride == 1) t.minor = multiples(lo, hi, {2, 3, 4, 5, 6, 7, 8, 9});
  return t;
}

std::string exponentLabel(double v) {
  const int k = floorDecade(v);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0fe%d", std::round(v / std::pow(10.0, k)), k);
  return buffer;
}

}  // namespace

std::pair<double, double> logAxisRange(double lo, double hi, double padding_fraction) {
  if (!(lo <= hi) || !(lo > 0.0)) return {1.0, 10.0};
  const double a = std::log10(lo), b = std::log10(hi);
  const double pad = b - a > 1e-12 * std::max(1.0, std::abs(a)) ? padding_fraction * (b - a) : 0.5;
  const double out_lo = std::pow(10.0, a - pad), out_hi = std::pow(10.0, b + pad);
  // A denormal or near-overflow constant cannot be widened; the data is then drawn unpadded.
  if (!(out_lo > 0.0) || !std::isfinite(out_hi)) {
    return lo < hi ? std::make_pair(lo, hi) : std::make_pair(1.0, 10.0);
  }
  return {out_lo, out_hi};
}

LogTicks logTicks(double lo, double hi, int max_ticks) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo > 0.0) || !(hi > 0.0)) {
    throw std::invalid_argument("logTicks: range bounds must be finite and positive");
  }
  if (max_ticks < 2) throw std::invalid_argument("logTicks: max_ticks must be >= 2");
  if (lo > hi) std::swap(lo, hi);
  const std::vector<double> steps = multiples(lo, hi, {1, 2, 5});
  const int decades = floorDecade(hi) - ceilDecade(lo) + 1;
  if (decades >= 2 && static_cast<int>(steps.size()) > max_ticks) {
    return decadeTicks(lo, hi, max_ticks);
  }
  LogTicks t;
  if (steps.size() >= 2 && static_cast<int>(steps.size()) <= max_ticks) {
    t.major = steps;
    t.minor = multiples(lo, hi, {3, 4, 6, 7, 8, 9});
    return t;
  }
  t.major = niceTicks(lo, hi, max_ticks);
  t.linear = true;
  return t;
}

std::vector<std::string> logTickLabels(const std::vector<double>& ticks) {
  const bool plain = std::all_of(ticks.begin(), ticks.end(), [](double v) {
    return v >= kPlainLo * (1.0 - 1e-9) && v <= kPlainHi * (1.0 + 1e-9);
  });
  std::vector<std::string> labels;
  for (const double v : ticks) labels.push_back(plain ? formatTick(v, v) : exponentLabel(v));
  return labels;
}

}  // namespace agtrack
