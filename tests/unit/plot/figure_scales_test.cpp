// Rendered log axes, wrapped angle lines and shaded spans, checked on the decoded pixels.

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "agtrack/plot/figure.hpp"
#include "unit/plot/plot_test_util.hpp"

namespace agtrack {
namespace {

using plot_test::colorMask;
using plot_test::freshDir;

constexpr Color kProbe{230, 0, 0};     // nothing else in a figure uses it
constexpr Color kSpan{200, 230, 255};  // nor this light blue

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
  return v;
}

cv::Mat render(const Figure& figure, const std::string& name) {
  const auto path = freshDir() / name;
  figure.savePng(path.string());
  return cv::imread(path.string(), cv::IMREAD_COLOR);
}

int column(const PanelLayout& l, double x) {
  return l.left + static_cast<int>(
                      std::lround((x - l.limits.x_lo) / (l.limits.x_hi - l.limits.x_lo) * l.width));
}

int linearRow(const PanelLayout& l, double y) {
  return l.top + static_cast<int>(
                     std::lround((l.limits.y_hi - y) / (l.limits.y_hi - l.limits.y_lo) * l.height));
}

int logRow(const PanelLayout& l, double y) {
  const double a = std::log10(l.limits.y_lo), b = std::log10(l.limits.y_hi);
  return l.top + static_cast<int>(std::lround((b - std::log10(y)) / (b - a) * l.height));
}

// Probe pixels in a 3-px wide column around x, between the rows of y_top and y_bottom.
int probeBetween(const cv::Mat& img, const PanelLayout& l, double x, int row_top, int row_bottom) {
  const cv::Mat mask = colorMask(img, kProbe);
  const int c = column(l, x);
  return cv::countNonZero(mask(cv::Range(row_top, row_bottom), cv::Range(c - 1, c + 2)));
}

// A heading that increases through +pi and comes back wrapped to -pi at x = 2 (pi - 2) ~ 2.28.
Figure headingFigure(bool wrapped) {
  const std::vector<double> x = linspace(0, 10, 201);
  std::vector<double> y;
  for (const double v : x) y.push_back(std::remainder(2.0 + 0.5 * v, 2 * M_PI));
  Figure figure(1, 1, 800, 500);
  if (wrapped) {
    figure.axes().addWrappedLine(x, y, 2 * M_PI, {kProbe, 2.0, false});
  } else {
    figure.axes().addLine(x, y, {kProbe, 2.0, false});
  }
  figure.axes().setYLimits(-4, 4);
  return figure;
}

TEST(PlotFigureScales, WrappedAngleHasNoVerticalLineAtTheWrap) {
  const double wrap_x = 2.0 * (M_PI - 2.0);
  for (const bool wrapped : {false, true}) {
    SCOPED_TRACE(wrapped ? "addWrappedLine" : "addLine");
    const Figure figure = headingFigure(wrapped);
    const cv::Mat img = render(figure, wrapped ? "wrapped.png" : "plain.png");
    const PanelLayout l = figure.layout(0, 0);
    const int across = probeBetween(img, l, wrap_x, linearRow(l, 2.5), linearRow(l, -2.5));
    if (wrapped) {
      EXPECT_EQ(across, 0) << "a vertical line crosses the panel at the wrap";
      // The line still reaches both edges of the angle range there.
      EXPECT_GT(probeBetween(img, l, wrap_x, linearRow(l, 3.6), linearRow(l, 2.9)), 0);
      EXPECT_GT(probeBetween(img, l, wrap_x, linearRow(l, -2.9), linearRow(l, -3.6)), 0);
    } else {
      EXPECT_GT(across, 100) << "the control case must show the wrap line the test looks for";
    }
  }
}

TEST(PlotFigureScales, LogAxisDrawsAnExponentialAsAStraightLine) {
  const std::vector<double> x = linspace(0, 6, 121);
  std::vector<double> y;
  for (const double v : x) y.push_back(std::pow(10.0, -v));
  Figure figure(1, 1, 800, 500);
  figure.axes().setYScale(AxisScale::kLog);
  figure.axes().addLine(x, y, {kProbe, 2.0, false});
  const cv::Mat img = render(figure, "log.png");
  const PanelLayout l = figure.layout(0, 0);
  EXPECT_LT(l.limits.y_lo, 1e-6);
  EXPECT_GT(l.limits.y_hi, 1.0);
  for (const double at : {1.0, 3.0, 5.0}) {
    const int row = logRow(l, std::pow(10.0, -at));
    EXPECT_GT(probeBetween(img, l, at, row - 3, row + 4), 0) << "x = " << at;
    // Where a linear axis would put it (near the bottom for all three) there is nothing.
    if (at > 1.0) {
      EXPECT_EQ(probeBetween(img, l, at, row - 40, row - 10), 0) << "x = " << at;
    }
  }
}

TEST(PlotFigureScales, LogAxisBreaksTheLineAtNonPositiveSamples) {
  const std::vector<double> x = linspace(0, 10, 101);
  std::vector<double> y(x.size(), 1e-3);
  for (int i = 40; i <= 60; ++i) y[i] = i % 2 == 0 ? 0.0 : -1.0;  // x from 3.9 to 6.1
  Figure figure(1, 1, 800, 500);
  figure.axes().setYScale(AxisScale::kLog);
  figure.axes().addLine(x, y, {kProbe, 2.0, false});
  EXPECT_EQ(figure.axes().nonPositiveCount(), 21u);
  const cv::Mat img = render(figure, "log_gap.png");
  const PanelLayout l = figure.layout(0, 0);
  EXPECT_GT(probeBetween(img, l, 2.0, l.top, l.top + l.height), 0);
  EXPECT_GT(probeBetween(img, l, 8.0, l.top, l.top + l.height), 0);
  EXPECT_EQ(probeBetween(img, l, 5.0, l.top, l.top + l.height), 0);
}

TEST(PlotFigureScales, SimplifiedLinesKeepEverySpikeTip) {
  // 2.5 samples per pixel column: not dense enough for column aggregation, so the collinear
  // merge alone decides what is drawn. Each spike goes straight up and back down at one x, so
  // its three samples are collinear: the tip must still be drawn.
  const int n = 1500;
  std::vector<double> x = linspace(0, 1, n);
  std::vector<double> y(n, 0.0);
  std::vector<double> tips;
  for (int i = 25; i < n - 25; i += 50) {
    x[i - 1] = x[i + 1] = x[i];
    y[i] = 1.0;
    y[i + 1] = 0.1;  // back down, short of the base: base, tip and end are on one vertical
    tips.push_back(x[i]);
  }
  Figure figure(1, 1, 800, 500);
  figure.axes().addLine(x, y, {kProbe, 2.0, false});
  figure.axes().setXLimits(0, 1);
  figure.axes().setYLimits(-0.5, 1.5);
  const cv::Mat img = render(figure, "spikes.png");
  const PanelLayout l = figure.layout(0, 0);
  const int tip_row = linearRow(l, 1.0);
  for (const double tip : tips) {
    EXPECT_GT(probeBetween(img, l, tip, tip_row - 2, tip_row + 3), 0) << "spike at " << tip;
  }
}

TEST(PlotFigureScales, SpanIsShadedBehindTheDataOverItsXRangeOnly) {
  Figure figure(1, 1, 800, 500);
  figure.axes().addVSpan(4.0, 6.0, kSpan, "window");
  figure.axes().addLine({0, 10}, {0.5, 0.5}, {kProbe, 2.0, false}, "data");
  figure.axes().setYLimits(0, 1);
  const cv::Mat img = render(figure, "span.png");
  const PanelLayout l = figure.layout(0, 0);
  const cv::Mat span = colorMask(img, kSpan, 3);
  const auto shaded = [&](double x) {
    return cv::countNonZero(
        span(cv::Range(l.top, l.top + l.height), cv::Range(column(l, x), column(l, x) + 1)));
  };
  EXPECT_GT(shaded(5.0), 0.8 * l.height);
  EXPECT_EQ(shaded(2.0), 0);
  EXPECT_EQ(shaded(8.0), 0);
  // The data line stays on top of the span.
  const int row = linearRow(l, 0.5);
  EXPECT_GT(probeBetween(img, l, 5.0, row - 2, row + 3), 0);
}

}  // namespace
}  // namespace agtrack
