#include "agtrack/plot/ticks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>

namespace agtrack {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Mantissa of a positive step: must be 1, 2 or 5 for a "nice" step.
double mantissaOf(double step) {
  return step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
}

void expectNiceTicks(double lo, double hi, int max_ticks) {
  SCOPED_TRACE(::testing::Message() << "range [" << lo << ", " << hi << "] max " << max_ticks);
  const std::vector<double> ticks = niceTicks(lo, hi, max_ticks);
  const double step = niceStep(lo, hi, max_ticks);
  // Steps 2.5x apart cannot always hit 2..max ticks; from 6 ticks on they always can.
  ASSERT_GE(ticks.size(), max_ticks >= 6 ? 2u : 1u);
  ASSERT_LE(ticks.size(), static_cast<std::size_t>(max_ticks));
  const double m = mantissaOf(step);
  EXPECT_TRUE(std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9) << m;
  // Far from zero the spacing of doubles, not the algorithm, limits how exact a tick can be.
  const double ulps = 8 * std::numeric_limits<double>::epsilon() * std::max(-lo, hi);
  const double tol = 1e-6 * step + ulps;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const double k = ticks[i] / step;
    EXPECT_NEAR(k, std::round(k), tol / step) << ticks[i] << " not a multiple of " << step;
    if (i > 0) {
      EXPECT_NEAR(ticks[i] - ticks[i - 1], step, tol);
    }
  }
  // Covers the range: no whole step left uncovered at either end, nothing outside it.
  EXPECT_GE(ticks.front(), lo - tol);
  EXPECT_LE(ticks.back(), hi + tol);
  EXPECT_LT(ticks.front() - lo, step + tol);
  EXPECT_LT(hi - ticks.back(), step + tol);
}

TEST(PlotNiceTicks, ProducesRoundStepsForKnownRanges) {
  EXPECT_EQ(niceTicks(0, 10, 6), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(niceTicks(-7.3, -2.1, 6), (std::vector<double>{-7, -6, -5, -4, -3}));
  EXPECT_DOUBLE_EQ(niceStep(0, 1, 11), 0.1);
  EXPECT_EQ(niceTicks(0, 1, 11).size(), 11u);
  EXPECT_DOUBLE_EQ(niceStep(0, 1e12, 6), 2e11);
  EXPECT_DOUBLE_EQ(niceStep(-3e-12, 3e-12, 7), 1e-12);
}

TEST(PlotNiceTicks, CoversRangeWithAtMostMaxTicksOnRandomRanges) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> exponent(-13, 13), unit(-1, 1);
  std::uniform_int_distribution<int> max_ticks(4, 12);
  for (int trial = 0; trial < 500; ++trial) {
    const double scale = std::pow(10.0, exponent(rng));
    const double a = unit(rng) * scale, b = unit(rng) * scale;
    if (a == b) continue;
    expectNiceTicks(std::min(a, b), std::max(a, b), max_ticks(rng));
  }
}

TEST(PlotNiceTicks, HandlesNegativeHugeTinyAndOffsetRanges) {
  expectNiceTicks(-1e12, -1e3, 6);
  expectNiceTicks(0, 1e12, 6);
  expectNiceTicks(-1e-12, 1e-12, 6);
  expectNiceTicks(1e6, 1e6 + 1e-6, 6);  // tiny span far from zero
  expectNiceTicks(1.7e9, 1.7e9 + 30, 8);
}

TEST(PlotNiceTicks, AcceptsReversedBoundsAndDegenerateRange) {
  EXPECT_EQ(niceTicks(10, 0, 6), niceTicks(0, 10, 6));
  EXPECT_EQ(niceTicks(3.5, 3.5, 6), (std::vector<double>{3.5}));
}

TEST(PlotNiceTicks, ThrowsOnNonFiniteBoundsOrTooFewTicks) {
  EXPECT_THROW(niceTicks(kNaN, 1, 5), std::invalid_argument);
  EXPECT_THROW(niceTicks(0, kInf, 5), std::invalid_argument);
  EXPECT_THROW(niceTicks(0, 1, 1), std::invalid_argument);
}

TEST(PlotFormatTick, PrintsNoFloatingPointNoise) {
  EXPECT_EQ(formatTick(0.1 + 0.2, 0.1), "0.3");
  EXPECT_EQ(formatTick(3 * 0.1, 0.1), "0.3");
  EXPECT_EQ(formatTick(20, 10), "20");
  EXPECT_EQ(formatTick(-2.5, 0.5), "-2.5");
  EXPECT_EQ(formatTick(0.25, 0.05), "0.25");
  const std::vector<double> ticks = niceTicks(0, 1, 11);
  const std::vector<std::string> expected = {"0",   "0.1", "0.2", "0.3", "0.4", "0.5",
                                             "0.6", "0.7", "0.8", "0.9", "1.0"};
  ASSERT_EQ(ticks.size(), expected.size());
  for (std::size_t i = 0; i < ticks.size(); ++i) EXPECT_EQ(formatTick(ticks[i], 0.1), expected[i]);
}

TEST(PlotFormatTick, PrintsZeroWithoutSignOrResidue) {
  EXPECT_EQ(formatTick(-1e-17, 0.1), "0");
  EXPECT_EQ(formatTick(0.1 + 0.2 - 0.3, 0.1), "0");
  EXPECT_EQ(formatTick(0.0, 1e11), "0");
}

TEST(PlotFormatTick, UsesExponentFormForHugeAndTinySteps) {
  EXPECT_EQ(formatTick(2e11, 2e11), "2e11");
  EXPECT_EQ(formatTick(1.5e12, 5e11), "1.5e12");
  EXPECT_EQ(formatTick(5e-13, 5e-13), "5e-13");
  EXPECT_EQ(formatTick(-2e-7, 1e-7), "-2e-7");
  EXPECT_EQ(formatTick(1e-12, 5e-13), "1.0e-12");
}

TEST(PlotFormatTick, LabelsOfRandomRangesAreShortDistinctAndParseBack) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> exponent(-13, 13), unit(-1, 1);
  for (int trial = 0; trial < 300; ++trial) {
    const double scale = std::pow(10.0, exponent(rng));
    const double a = unit(rng) * scale, b = unit(rng) * scale;
    if (a == b) continue;
    const double step = niceStep(a, b, 7);
    std::set<std::string> seen;
    for (const double t : niceTicks(a, b, 7)) {
      const std::string label = formatTick(t, step);
      EXPECT_LE(label.size(), 9u) << label;
      EXPECT_NEAR(std::stod(label), t, 1e-6 * step) << label;
      EXPECT_TRUE(seen.insert(label).second) << "duplicate label " << label;
    }
  }
}

TEST(PlotDataRange, SkipsNonFiniteValues) {
  const auto [lo, hi] = dataRange({1.0, kNaN, -kInf, 3.0, kInf, 2.0});
  EXPECT_EQ(lo, 1.0);
  EXPECT_EQ(hi, 3.0);
}

TEST(PlotDataRange, IsEmptyWhenNoValueIsFinite) {
  for (const auto& values : {std::vector<double>{}, std::vector<double>{kNaN, kInf}}) {
    const auto [lo, hi] = dataRange(values);
    EXPECT_GT(lo, hi);
    EXPECT_EQ(axisRange(lo, hi), (std::pair<double, double>{0.0, 1.0}));
  }
}

TEST(PlotAxisRange, PadsByFractionOfSpan) {
  const auto [lo, hi] = axisRange(0, 10);
  EXPECT_DOUBLE_EQ(lo, -0.5);
  EXPECT_DOUBLE_EQ(hi, 10.5);
}

TEST(PlotAxisRange, WidensConstantAndSingleSampleData) {
  const auto single = dataRange({2.5});
  const auto [lo, hi] = axisRange(single.first, single.second);
  EXPECT_DOUBLE_EQ(lo, 2.375);
  EXPECT_DOUBLE_EQ(hi, 2.625);
  EXPECT_EQ(axisRange(0, 0), (std::pair<double, double>{-1.0, 1.0}));
  const auto [nlo, nhi] = axisRange(-4, -4);
  EXPECT_DOUBLE_EQ(nlo, -4.2);
  EXPECT_DOUBLE_EQ(nhi, -3.8);
}

TEST(PlotAxisRange, TreatsSpanOfAFewUlpsAsConstant) {
  const double v = 1e6;
  const auto [lo, hi] = axisRange(v, std::nextafter(v, 2 * v));
  EXPECT_NEAR(lo, 0.95e6, 1e-6);
  EXPECT_NEAR(hi, 1.05e6, 1e-6);
  expectNiceTicks(lo, hi, 6);
}

// A flipped bit in a recorded zero gives a denormal like 1.7e-310: its "nice" step is denormal
// too, and the 3-D box counted ~1e8 ticks on it (1.1 GB). Such data counts as zero.
TEST(PlotAxisRange, TreatsNegligibleMagnitudesAsZero) {
  EXPECT_EQ(axisRange(0.0, 1.7e-310), (std::pair<double, double>{-1.0, 1.0}));
  EXPECT_EQ(axisRange(-1e-300, 1e-300), (std::pair<double, double>{-1.0, 1.0}));
  const auto [lo, hi] = axisRange(0.0, 1e-100);  // tiny but not negligible: kept
  EXPECT_LT(hi, 1e-99);
  EXPECT_LE(niceTicks(lo, hi, 6).size(), 6u);
  EXPECT_EQ(formatTick(0.0, 1e-310), "0");
}

}  // namespace
}  // namespace agtrack
