#include "agtrack/plot/figure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "unit/plot/plot_test_util.hpp"

namespace agtrack {
namespace {

namespace fs = std::filesystem;
using plot_test::countColor;
using plot_test::freshDir;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr Color kProbe{230, 0, 0};  // a colour nothing else in a figure uses

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
  return v;
}

cv::Mat saveAndLoad(const Figure& figure, const fs::path& path) {
  figure.savePng(path.string());
  return cv::imread(path.string(), cv::IMREAD_COLOR);
}

TEST(PlotFigure, SavePngWritesDecodableImageOfRequestedSizeWithTheLine) {
  Figure figure(1, 1, 800, 600);
  Axes& axes = figure.axes();
  axes.setTitle("Sine");
  axes.setXLabel("time", "s");
  axes.setYLabel("amplitude", "m");
  std::vector<double> t = linspace(0, 10, 200), y;
  for (const double v : t) y.push_back(std::sin(v));
  axes.addLine(t, y, {kProbe, 2.0, false}, "sin");
  const fs::path path = freshDir() / "sine.png";
  const cv::Mat img = saveAndLoad(figure, path);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 800);
  EXPECT_EQ(img.rows, 600);
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
  const double ink = plot_test::nonWhiteFraction(img);
  EXPECT_GT(ink, 0.01);  // frame, grid, labels and the curve
  EXPECT_LT(ink, 0.25);  // but mostly white paper
  // A 2 px curve across ~700 px of plot is well over 1000 pixels of its colour.
  EXPECT_GT(countColor(img, kProbe), 1000);
}

TEST(PlotFigure, DrawsNothingOfTheSeriesOutsideThePlotArea) {
  Figure figure(1, 1, 700, 500);
  Axes& axes = figure.axes();
  // Data far beyond the limits on every side, unlabelled so no legend sample is drawn.
  axes.addLine({-100, 100, 100, -100, -100}, {-100, -100, 100, 100, -100}, {kProbe, 3.0, false});
  axes.addLine({-100, 100}, {-100, 100}, {kProbe, 3.0, false});
  axes.setXLimits(-1, 1);
  axes.setYLimits(-1, 1);
  const cv::Mat img = saveAndLoad(figure, freshDir() / "clip.png");
  const PanelLayout layout = figure.layout(0, 0);
  const cv::Rect plot(layout.left, layout.top, layout.width, layout.height);
  cv::Mat mask = plot_test::colorMask(img, kProbe);
  const int inside = cv::countNonZero(mask(plot));
  EXPECT_GT(inside, 100);  // the diagonal crosses the plot area
  EXPECT_EQ(cv::countNonZero(mask), inside) << "series pixels drawn outside the plot area";
}

TEST(PlotFigure, EqualAspectGivesSamePixelsPerUnitOnBothAxes) {
  for (const bool equal : {true, false}) {
    SCOPED_TRACE(equal ? "equal aspect" : "free aspect");
    Figure figure(1, 1, 1400, 900);
    Axes& axes = figure.axes();
    // A unit square plus a far point that makes the x range much wider than the y range.
    axes.addLine({0, 1, 1, 0, 0}, {0, 0, 1, 1, 0}, {kProbe, 2.0, false});
    axes.addScatter({6}, {0.5}, {colors::kBlack, 4.0});
    axes.setEqualAspect(equal);
    const cv::Mat img = saveAndLoad(figure, freshDir() / "aspect.png");
    const cv::Rect box = cv::boundingRect(plot_test::colorMask(img, kProbe));
    const PanelLayout l = figure.layout(0, 0);
    const double ppu_x = l.width / (l.limits.x_hi - l.limits.x_lo);
    const double ppu_y = l.height / (l.limits.y_hi - l.limits.y_lo);
    if (equal) {
      EXPECT_NEAR(ppu_x, ppu_y, 0.01 * ppu_x);
      // Measured on the image: the drawn square is square within 1 px per 100 px.
      EXPECT_NEAR(box.width, box.height, 1.0 + 0.01 * box.width);
    } else {
      EXPECT_GT(std::abs(box.width - box.height), 0.2 * box.width);
    }
  }
}

TEST(PlotFigure, DegenerateSeriesRenderWithoutThrowing) {
  const std::vector<double> t = linspace(0, 1, 50);
  std::vector<double> with_nan = linspace(-1, 1, 50);
  with_nan[10] = kNaN;
  with_nan[30] = std::numeric_limits<double>::infinity();
  std::vector<double> tiny, huge;
  for (const double v : t) {
    tiny.push_back(1e6 + 1e-12 * v);
    huge.push_back(1e12 * v * v);
  }
  Figure figure(3, 3, 1200, 900);
  figure.setSuptitle("Degenerate data");
  figure.axes(0, 0).addLine({}, {}, {}, "empty");
  figure.axes(0, 1).addLine(t, std::vector<double>(t.size(), 2.5), {}, "constant");
  figure.axes(0, 2).addLine(t, with_nan, {}, "gaps");
  figure.axes(1, 0).addLine({0.3}, {0.7}, {kProbe, 2.0, false}, "single");
  figure.axes(1, 1).addLine(t, huge, {}, "huge");
  figure.axes(1, 2).addLine(t, tiny, {}, "tiny");
  figure.axes(2, 0).addLine(t, std::vector<double>(t.size(), kNaN), {}, "all NaN");
  figure.axes(2, 1).addScatter({kNaN}, {1.0}, {}, "NaN scatter");
  figure.axes(2, 2).addVLines({0.5, kNaN}, {}, "events");
  const cv::Mat img = saveAndLoad(figure, freshDir() / "degenerate.png");
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.size(), cv::Size(1200, 900));
  EXPECT_GT(plot_test::nonWhiteFraction(img), 0.01);
  EXPECT_GT(countColor(img, kProbe), 30) << "single sample must be drawn as a marker";
}

// 1e308 and -1e308 are finite, but their span is not: an equal-aspect panel and a 3-D box used to
// fail on them ("niceStep: range bounds must be finite"). They are skipped like NaN.
TEST(PlotFigure, ExtremeFiniteValuesAreSkippedInsteadOfFailing) {
  const std::vector<double> x = {0.0, 1.0, 2.0, 3.0}, y = {0.0, 1e308, -1e308, 1.0};
  Figure figure(1, 2, 800, 400);
  figure.axes(0, 0).setEqualAspect(true);
  figure.axes(0, 0).addLine(x, y, {kProbe, 2.0, false}, "extreme");
  figure.axes(0, 1).set3dView(View3d{});
  figure.axes(0, 1).addLine3d(x, x, y, {}, "extreme 3-D");
  const cv::Mat img = saveAndLoad(figure, freshDir() / "extreme.png");
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(figure.axes(0, 0).nonFiniteCount(), 2u);
  EXPECT_GT(countColor(img, kProbe), 10) << "the drawable samples are still drawn";
}

TEST(PlotFigure, BreaksLineAtNonFiniteSamples) {
  Figure figure(1, 1, 800, 500);
  Axes& axes = figure.axes();
  std::vector<double> x = linspace(0, 10, 101), y(101, 0.0);
  for (int i = 40; i <= 60; ++i) y[i] = kNaN;  // gap from x = 3.9 to x = 6.1
  axes.addLine(x, y, {kProbe, 2.0, false});
  axes.setYLimits(-1, 1);
  const cv::Mat img = saveAndLoad(figure, freshDir() / "gap.png");
  const PanelLayout l = figure.layout(0, 0);
  auto column = [&](double data_x) {
    return l.left +
           static_cast<int>((data_x - l.limits.x_lo) / (l.limits.x_hi - l.limits.x_lo) * l.width);
  };
  const cv::Mat mask = plot_test::colorMask(img, kProbe);
  EXPECT_GT(cv::countNonZero(mask.col(column(2.0))), 0);
  EXPECT_GT(cv::countNonZero(mask.col(column(8.0))), 0);
  EXPECT_EQ(cv::countNonZero(mask.col(column(5.0))), 0) << "line drawn across the NaN gap";
}

TEST(PlotFigure, DenseSeriesKeepsItsFullEnvelopeInEveryColumn) {
  // 100k samples, zero but for isolated spikes to +1 and -1 every ~90 samples (several per
  // pixel column): every column must still reach both spikes, not just its end points.
  const int n = 100000;
  std::vector<double> x = linspace(0, 1, n), y(n, 0.0);
  for (int i = 0; i < n; ++i) y[i] = i % 97 == 50 ? 1.0 : (i % 89 == 10 ? -1.0 : 0.0);
  Figure figure(1, 1, 600, 400);
  figure.axes().addLine(x, y, {kProbe, 1.0, false});
  figure.axes().setYLimits(-2, 2);
  figure.axes().setXLimits(0, 1);
  const cv::Mat img = saveAndLoad(figure, freshDir() / "dense.png");
  const PanelLayout l = figure.layout(0, 0);
  const cv::Mat mask = plot_test::colorMask(img, kProbe);
  auto row = [&](double data_y) {
    return l.top +
           static_cast<int>((l.limits.y_hi - data_y) / (l.limits.y_hi - l.limits.y_lo) * l.height);
  };
  int missing = 0;
  for (int c = l.left + 2; c < l.left + l.width - 2; ++c) {
    const cv::Mat column = mask.col(c);
    const bool top = cv::countNonZero(column.rowRange(row(1.0) - 2, row(1.0) + 3)) > 0;
    const bool bottom = cv::countNonZero(column.rowRange(row(-1.0) - 2, row(-1.0) + 3)) > 0;
    missing += top && bottom ? 0 : 1;
  }
  EXPECT_EQ(missing, 0);
}

TEST(PlotFigure, SavePngIntoMissingDirectoryThrowsNamingPathAndLeavesNoFile) {
  Figure figure;
  figure.axes().addLine({0, 1}, {0, 1});
  const fs::path path = freshDir() / "no_such_dir" / "plot.png";
  try {
    figure.savePng(path.string());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

TEST(PlotFigure, SavePngReplacesExistingFile) {
  const fs::path path = freshDir() / "twice.png";
  Figure small(1, 1, 400, 300);
  small.axes().addLine({0, 1}, {0, 1});
  small.savePng(path.string());
  Figure large(1, 1, 640, 480);
  large.axes().addLine({0, 1}, {1, 0});
  large.savePng(path.string());
  const cv::Mat img = cv::imread(path.string());
  EXPECT_EQ(img.size(), cv::Size(640, 480));
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
}

TEST(PlotFigure, RenderRgbMatchesTheSavedPngPixelForPixel) {
  Figure figure(1, 2, 500, 300);
  figure.axes(0, 0).addLine({0, 1, 2}, {1, 0, 1}, {kProbe, 2.0, false}, "v");
  figure.axes(0, 1).addScatter({0, 1}, {0, 1}, {}, "points");
  const std::vector<unsigned char> rgb = figure.renderRgb();
  ASSERT_EQ(rgb.size(), 500u * 300u * 3u);
  const cv::Mat png = saveAndLoad(figure, freshDir() / "rgb.png");
  cv::Mat png_rgb;
  cv::cvtColor(png, png_rgb, cv::COLOR_BGR2RGB);
  const cv::Mat rendered(300, 500, CV_8UC3, const_cast<unsigned char*>(rgb.data()));
  EXPECT_EQ(cv::norm(rendered, png_rgb, cv::NORM_INF), 0.0);
  // RGB order: the probe's red channel is the first byte of its pixels.
  EXPECT_GT(countColor(rendered, Color{kProbe.b, kProbe.g, kProbe.r}), 50);
}

TEST(PlotFigure, RejectsBadGridAndOutOfRangePanels) {
  EXPECT_THROW(Figure(0, 1), std::invalid_argument);
  EXPECT_THROW(Figure(1, 1, 50, 50), std::invalid_argument);
  Figure figure(3, 2);
  EXPECT_NO_THROW(figure.axes(2, 1));
  EXPECT_THROW(figure.axes(3, 0), std::out_of_range);
  EXPECT_THROW(figure.axes(0, -1), std::out_of_range);
}

TEST(PlotFigure, OverviewSheetPanelsDoNotOverlap) {
  Figure figure(3, 2);
  figure.setSuptitle("Overview");
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 2; ++c) {
      Axes& axes = figure.axes(r, c);
      axes.setTitle("Panel");
      axes.setXLabel("time", "s");
      axes.setYLabel("value", "m");
      axes.addLine({0, 1e4}, {-1e5, 1e5});
    }
  }
  std::vector<cv::Rect> plots;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 2; ++c) {
      const PanelLayout l = figure.layout(r, c);
      const cv::Rect rect(l.left, l.top, l.width, l.height);
      EXPECT_GT(rect.area(), 0.5 * (1400 / 2) * (900 / 3) * 0.5) << "panel too small";
      EXPECT_EQ(rect & cv::Rect(0, 0, 1400, 900), rect) << "panel leaves the figure";
      for (const auto& other : plots) EXPECT_EQ((rect & other).area(), 0);
      plots.push_back(rect);
    }
  }
}

}  // namespace
}  // namespace agtrack
