#include "agtrack/plot/axes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <tuple>

namespace agtrack {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(PlotAxes, AddLineThrowsOnMismatchedLengthsNamingBoth) {
  Axes axes;
  try {
    axes.addLine({1, 2, 3}, {1, 2}, {}, "speed");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("addLine"), std::string::npos) << what;
    EXPECT_NE(what.find("3"), std::string::npos) << what;
    EXPECT_NE(what.find("2"), std::string::npos) << what;
    EXPECT_NE(what.find("speed"), std::string::npos) << what;
  }
  EXPECT_TRUE(axes.series().empty());
  EXPECT_THROW(axes.addScatter({1}, {}), std::invalid_argument);
  EXPECT_THROW(axes.addLine3d({1, 2}, {1, 2}, {1}), std::invalid_argument);
}

TEST(PlotAxes, RejectsNonPositiveOrNaNWidthsAndSizes) {
  Axes axes;
  EXPECT_THROW(axes.addLine({0, 1}, {0, 1}, {std::nullopt, 0.0, false}), std::invalid_argument);
  EXPECT_THROW(axes.addHLine(1.0, {std::nullopt, kNaN, false}), std::invalid_argument);
  EXPECT_THROW(axes.addScatter({0}, {0}, {std::nullopt, -3.0}), std::invalid_argument);
  EXPECT_NO_THROW(axes.addLine({0, 1}, {0, 1}, {std::nullopt, 0.5, true}));
}

TEST(PlotAxes, SetLimitsRejectsEmptyReversedAndNonFiniteRanges) {
  Axes axes;
  EXPECT_THROW(axes.setXLimits(1, 1), std::invalid_argument);
  EXPECT_THROW(axes.setXLimits(2, 1), std::invalid_argument);
  EXPECT_THROW(axes.setYLimits(kNaN, 1), std::invalid_argument);
  EXPECT_THROW(axes.setYLimits(0, kInf), std::invalid_argument);
}

TEST(PlotAxes, LimitsCoverLinesAndReferenceLinesWithPadding) {
  Axes axes;
  axes.addLine({0, 10}, {0, 1});
  axes.addHLine(5.0);         // a bound above the data must stay visible
  axes.addVLines({-2.0, 3});  // an event before the data
  const Limits l = axes.limits();
  EXPECT_LT(l.x_lo, -2.0);
  EXPECT_GT(l.x_hi, 10.0);
  EXPECT_LT(l.y_lo, 0.0);
  EXPECT_GT(l.y_hi, 5.0);
  EXPECT_LT(l.y_hi, 5.5);  // padding is a small fraction, not a doubling
}

TEST(PlotAxes, ExplicitLimitsOverrideData) {
  Axes axes;
  axes.addLine({0, 10}, {0, 1});
  axes.setXLimits(2, 4);
  const Limits l = axes.limits();
  EXPECT_EQ(l.x_lo, 2.0);
  EXPECT_EQ(l.x_hi, 4.0);
  EXPECT_LT(l.y_lo, 0.0);
}

TEST(PlotAxes, IgnoresSamplesWithAnyNonFiniteCoordinate) {
  Axes axes;
  axes.addScatter({kNaN, 1, 2}, {100, 0, 1});
  axes.addLine({3, 4, kInf}, {0, 1, 2});
  const Limits l = axes.limits();
  EXPECT_LT(l.y_hi, 2.0) << "the (NaN, 100) and (inf, 2) samples are not drawn";
  EXPECT_EQ(axes.nonFiniteCount(), 2u);
  EXPECT_FALSE(axes.empty());
}

TEST(PlotAxes, IsEmptyWhenNothingFiniteWasAdded) {
  Axes axes;
  EXPECT_TRUE(axes.empty());
  axes.addLine({}, {});
  axes.addLine({kNaN}, {1});
  EXPECT_TRUE(axes.empty());
  const Limits l = axes.limits();
  EXPECT_EQ(std::tie(l.x_lo, l.x_hi, l.y_lo, l.y_hi), std::make_tuple(0.0, 1.0, 0.0, 1.0));
}

TEST(PlotAxes, AssignsDistinctPaletteColoursToUnstyledSeries) {
  Axes axes;
  axes.addLine({0, 1}, {0, 1});
  axes.addLine({0, 1}, {1, 0}, {colors::kBlack});  // explicit colour keeps its slot free
  axes.addLine({0, 1}, {0, 0});
  axes.addScatter({0}, {0});
  const auto& s = axes.series();
  EXPECT_EQ(s[0].color, paletteColor(0));
  EXPECT_EQ(s[1].color, colors::kBlack);
  EXPECT_EQ(s[2].color, paletteColor(1));
  EXPECT_EQ(s[3].color, paletteColor(2));
}

TEST(PlotAxes, AppendsUnitToAxisLabels) {
  Axes axes;
  axes.setXLabel("time", "s");
  axes.setYLabel("heading");
  EXPECT_EQ(axes.xLabel(), "time [s]");
  EXPECT_EQ(axes.yLabel(), "heading");
}

TEST(PlotAxes, LogAxisRangesOverPositiveSamplesAndCountsTheOthers) {
  Axes axes;
  axes.setYScale(AxisScale::kLog);
  EXPECT_TRUE(axes.logY());
  axes.addLine({0, 1, 2, 3, 4}, {1e-6, 0.0, -2.0, kNaN, 1e-2});
  axes.addHLine(0.0);  // a zero bound cannot be drawn on a log axis either
  const Limits l = axes.limits();
  EXPECT_GT(l.y_lo, 0.0);
  EXPECT_LT(l.y_lo, 1e-6);
  EXPECT_GT(l.y_hi, 1e-2);
  EXPECT_LT(l.y_hi, 1e-1);  // padded by a fraction of the span in decades
  EXPECT_EQ(axes.nonPositiveCount(), 3u);
  EXPECT_EQ(axes.nonFiniteCount(), 1u);
  EXPECT_FALSE(axes.empty());
  axes.setYScale(AxisScale::kLinear);
  EXPECT_EQ(axes.nonPositiveCount(), 0u);
  EXPECT_LT(axes.limits().y_lo, -2.0);
}

TEST(PlotAxes, LogAxisWithOnlyNonPositiveDataIsEmpty) {
  Axes axes;
  axes.setYScale(AxisScale::kLog);
  axes.addLine({0, 1}, {0.0, -1.0});
  EXPECT_TRUE(axes.empty());
  const Limits l = axes.limits();
  EXPECT_EQ(std::tie(l.y_lo, l.y_hi), std::make_tuple(1.0, 10.0));
}

TEST(PlotAxes, LogAxisRejectsFixedLimitsThatIncludeZero) {
  Axes axes;
  axes.setYLimits(0.0, 1.0);
  EXPECT_THROW(axes.setYScale(AxisScale::kLog), std::invalid_argument);
  Axes log_axes;
  log_axes.setYScale(AxisScale::kLog);
  EXPECT_THROW(log_axes.setYLimits(-1.0, 1.0), std::invalid_argument);
  EXPECT_NO_THROW(log_axes.setYLimits(1e-9, 1.0));
}

TEST(PlotAxes, LogScaleIsIgnoredInThreeDPanels) {
  Axes axes;
  axes.setYScale(AxisScale::kLog);
  axes.set3dView(View3d{});
  axes.addLine3d({0, 1}, {-1, 1}, {0, 1});
  EXPECT_FALSE(axes.logY());
  EXPECT_EQ(axes.nonPositiveCount(), 0u);
}

TEST(PlotAxes, SpanWidensXButNotYAndIsNoDataOfItsOwn) {
  Axes axes;
  axes.addVSpan(30.0, 30.0, colors::kLightGray, "steady state");  // a window of one instant
  EXPECT_TRUE(axes.empty());
  axes.addLine({0, 20}, {0, 1});
  const Limits l = axes.limits();
  EXPECT_GT(l.x_hi, 30.0);
  EXPECT_LT(l.y_hi, 1.1);
  EXPECT_THROW(axes.addVSpan(2.0, 1.0, colors::kGray), std::invalid_argument);
  EXPECT_THROW(axes.addVSpan(kNaN, 1.0, colors::kGray), std::invalid_argument);
  EXPECT_EQ(axes.series().front().kind, Series::Kind::kVSpan);
}

TEST(PlotAxes, WrappedLineKeepsItsPeriodAndRejectsABadOne) {
  Axes axes;
  axes.addWrappedLine({0, 1}, {3.1, -3.1}, 2 * M_PI, {}, "heading");
  EXPECT_DOUBLE_EQ(axes.series().back().wrap_period, 2 * M_PI);
  EXPECT_EQ(axes.series().back().label, "heading");
  EXPECT_THROW(axes.addWrappedLine({0}, {0}, 0.0), std::invalid_argument);
  EXPECT_THROW(axes.addWrappedLine({0}, {0}, kInf), std::invalid_argument);
  EXPECT_THROW(axes.addWrappedLine({0, 1}, {0}, 1.0), std::invalid_argument);
}

TEST(PlotPalette, HasTenClearlyDistinctColoursAndWraps) {
  const auto& palette = defaultPalette();
  ASSERT_EQ(palette.size(), 10u);
  for (std::size_t i = 0; i < palette.size(); ++i) {
    for (std::size_t j = i + 1; j < palette.size(); ++j) {
      const int dr = palette[i].r - palette[j].r, dg = palette[i].g - palette[j].g,
                db = palette[i].b - palette[j].b;
      EXPECT_GT(dr * dr + dg * dg + db * db, 50 * 50) << i << " vs " << j;
    }
  }
  EXPECT_EQ(paletteColor(10), paletteColor(0));
}

}  // namespace
}  // namespace agtrack
