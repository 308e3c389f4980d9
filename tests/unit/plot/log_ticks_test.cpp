// Log axes (lib/include/agtrack/plot/ticks.hpp): limits, decade / 1-2-5 / strided ticks, labels.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "agtrack/plot/ticks.hpp"

namespace agtrack {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Decades lo..hi as doubles, for exact comparisons with the ticks.
std::vector<double> decades(int lo, int hi, int stride = 1) {
  std::vector<double> out;
  for (int k = lo; k <= hi; k += stride) out.push_back(std::pow(10.0, k));
  return out;
}

void expectSameValues(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-12 * want[i]) << i;
}

TEST(PlotLogTicks, LabelsEveryDecadeWithTwoToNineAsMinorTicks) {
  const LogTicks t = logTicks(1e-6, 1.0, 8);
  expectSameValues(t.major, decades(-6, 0));
  EXPECT_FALSE(t.linear);
  EXPECT_EQ(t.minor.size(), 6u * 8u);  // 2..9 x 10^k for the six decades below 1
  EXPECT_NEAR(t.minor.front(), 2e-6, 1e-18);
  EXPECT_NEAR(t.minor.back(), 0.9, 1e-12);
}

TEST(PlotLogTicks, StridesDecadesWhenTooManyWouldFit) {
  const LogTicks t = logTicks(1e-12, 1e3, 6);
  expectSameValues(t.major, decades(-12, 3, 3));
  EXPECT_EQ(t.minor.size(), 10u);  // the other decades, unlabelled
  EXPECT_NEAR(t.minor.front(), 1e-11, 1e-23);
}

TEST(PlotLogTicks, UsesOneTwoFiveStepsOverAboutTwoDecades) {
  const LogTicks t = logTicks(1e-3, 0.1, 8);
  expectSameValues(t.major, {1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 0.1});
  expectSameValues(t.minor,
                   {3e-3, 4e-3, 6e-3, 7e-3, 8e-3, 9e-3, 3e-2, 4e-2, 6e-2, 7e-2, 8e-2, 9e-2});
}

TEST(PlotLogTicks, FallsBackToLinearTicksWithinAFactorOfTwo) {
  const LogTicks t = logTicks(2.1, 4.3, 6);
  EXPECT_TRUE(t.linear);
  EXPECT_EQ(t.major, niceTicks(2.1, 4.3, 6));
  EXPECT_TRUE(t.minor.empty());
}

TEST(PlotLogTicks, ThrowsForNonPositiveNonFiniteBoundsOrTooFewTicks) {
  EXPECT_THROW(logTicks(0.0, 1.0, 6), std::invalid_argument);
  EXPECT_THROW(logTicks(-1.0, 1.0, 6), std::invalid_argument);
  EXPECT_THROW(logTicks(kNaN, 1.0, 6), std::invalid_argument);
  EXPECT_THROW(logTicks(1.0, HUGE_VAL, 6), std::invalid_argument);
  EXPECT_THROW(logTicks(1.0, 10.0, 1), std::invalid_argument);
  EXPECT_NO_THROW(logTicks(10.0, 1.0, 6));  // either order
}

TEST(PlotLogTicks, RandomRangesGetAscendingTicksInsideTheRangeWithinTheBudget) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> exponent(-15.0, 15.0), span(0.05, 25.0);
  std::uniform_int_distribution<int> budget(2, 10);
  for (int trial = 0; trial < 2000; ++trial) {
    const double a = exponent(rng), lo = std::pow(10.0, a), hi = std::pow(10.0, a + span(rng));
    const int max_ticks = budget(rng);
    SCOPED_TRACE(::testing::Message() << "[" << lo << ", " << hi << "] max " << max_ticks);
    const LogTicks t = logTicks(lo, hi, max_ticks);
    ASSERT_FALSE(t.major.empty());
    EXPECT_LE(t.major.size(), static_cast<std::size_t>(max_ticks));
    for (std::size_t i = 0; i < t.major.size(); ++i) {
      EXPECT_GE(t.major[i], lo * (1 - 1e-8));
      EXPECT_LE(t.major[i], hi * (1 + 1e-8));
      if (i > 0) {
        EXPECT_GT(t.major[i], t.major[i - 1]);
      }
    }
    for (const double m : t.minor) {
      EXPECT_GE(m, lo * (1 - 1e-8));
      EXPECT_LE(m, hi * (1 + 1e-8));
      for (const double major : t.major) EXPECT_GT(std::abs(m - major), 1e-9 * major);
    }
    // Two decades or more get at least two labelled ticks from a budget of three (with two,
    // aligned strides cannot always pick two of, say, 10^5..10^16).
    if (hi / lo >= 100.0 && max_ticks >= 3) {
      EXPECT_GE(t.major.size(), 2u);
    }
  }
}

TEST(PlotLogAxisRange, PadsInDecadesAndHandlesEmptyAndConstantData) {
  const auto [lo, hi] = logAxisRange(1e-3, 10.0);
  EXPECT_NEAR(std::log10(lo), -3.2, 1e-12);
  EXPECT_NEAR(std::log10(hi), 1.2, 1e-12);
  EXPECT_EQ(logAxisRange(HUGE_VAL, -HUGE_VAL), (std::pair<double, double>{1.0, 10.0}));
  EXPECT_EQ(logAxisRange(0.0, 5.0), (std::pair<double, double>{1.0, 10.0}));
  const auto [clo, chi] = logAxisRange(5.0, 5.0);
  EXPECT_NEAR(clo, 5.0 / std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(chi, 5.0 * std::sqrt(10.0), 1e-12);
}

TEST(PlotLogTickLabels, PlainInsideAThousandthToTenThousandElseExponentForAll) {
  EXPECT_EQ(logTickLabels({1e-3, 1e-2, 0.1, 1.0, 10.0, 1e4}),
            (std::vector<std::string>{"0.001", "0.01", "0.1", "1", "10", "10000"}));
  EXPECT_EQ(logTickLabels({2e-3, 5e-3, 20.0}), (std::vector<std::string>{"0.002", "0.005", "20"}));
  EXPECT_EQ(logTickLabels(decades(-6, -4)), (std::vector<std::string>{"1e-6", "1e-5", "1e-4"}));
  // One label outside the plain range turns the whole axis to the exponent form.
  EXPECT_EQ(logTickLabels({1e-4, 1e-2, 1.0}), (std::vector<std::string>{"1e-4", "1e-2", "1e0"}));
  EXPECT_EQ(logTickLabels({2e-6, 5e-6, 1e5}), (std::vector<std::string>{"2e-6", "5e-6", "1e5"}));
}

}  // namespace
}  // namespace agtrack
