// Layout rules of a panel (private API in lib/src/plot): tick labels keep apart, margins leave
// room for every label, and the automatic legend avoids the data.

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "agtrack/plot/figure.hpp"
#include "plot/canvas.hpp"
#include "plot/panel.hpp"
#include "unit/plot/plot_test_util.hpp"

namespace agtrack {
namespace {

using plot_detail::computeGeometry;
using plot_detail::kTickFont;
using plot_detail::textSize;

struct RangeCase {
  double x_lo, x_hi, y_lo, y_hi;
};

TEST(PlotLayout, TickLabelsNeitherOverlapNorLeaveTheCell) {
  const RangeCase cases[] = {{0, 30, -1, 1},
                             {1.7e9, 1.7e9 + 30, 1e-7, 3e-7},
                             {-1e12, 1e12, 0, 1e12},
                             {123456.7, 123999.1, -0.00123, 0.0042},
                             {0, 1e-12, 1e6, 1e6 + 1}};
  const cv::Rect cells[] = {{0, 0, 700, 300}, {0, 0, 240, 160}, {700, 300, 1400 / 3, 900 / 3}};
  for (const auto& c : cases) {
    for (const auto& cell : cells) {
      SCOPED_TRACE(::testing::Message() << "x [" << c.x_lo << ", " << c.x_hi << "] cell "
                                        << cell.width << "x" << cell.height);
      Axes axes;
      axes.setXLabel("time", "s");
      axes.setYLabel("value", "unit");
      axes.setTitle("Title");
      axes.addLine({c.x_lo, c.x_hi}, {c.y_lo, c.y_hi});
      const auto g = computeGeometry(axes, cell);
      ASSERT_EQ(g.x_ticks.values.size(), g.x_ticks.labels.size());
      ASSERT_GE(g.x_ticks.values.size(), 1u);
      const double px_per_unit = g.plot.width / (g.limits.x_hi - g.limits.x_lo);
      int widest = 0;
      for (const auto& label : g.x_ticks.labels)
        widest = std::max(widest, textSize(label, kTickFont).width);
      if (g.x_ticks.values.size() > 1) {
        EXPECT_GT(g.x_ticks.step * px_per_unit, widest + 4.0) << "neighbouring labels overlap";
      }
      int widest_y = 0;
      for (const auto& label : g.y_ticks.labels)
        widest_y = std::max(widest_y, textSize(label, kTickFont).width);
      EXPECT_GE(g.plot.x - cell.x, widest_y + plot_detail::kTickLength) << "y labels clipped";
      EXPECT_GE(cell.x + cell.width - (g.plot.x + g.plot.width), widest / 2) << "x label clipped";
      EXPECT_EQ(g.plot & cell, g.plot);
    }
  }
}

TEST(PlotLayout, LogAxisLabelsKeepApartAndMinorTicksFallBetweenThem) {
  const std::pair<double, double> ranges[] = {{1e-7, 0.4}, {1e-3, 0.2}, {2.1, 4.3}, {1e-300, 1}};
  const cv::Rect cells[] = {{0, 0, 700, 300}, {0, 0, 240, 160}, {0, 0, 640, 900}};
  for (const auto& [lo, hi] : ranges) {
    for (const auto& cell : cells) {
      SCOPED_TRACE(::testing::Message()
                   << "y [" << lo << ", " << hi << "] cell " << cell.width << "x" << cell.height);
      Axes axes;
      axes.setYScale(AxisScale::kLog);
      axes.setYLabel("|e|", "mm");
      axes.addLine({0, 1}, {lo, hi});
      const auto g = computeGeometry(axes, cell);
      ASSERT_TRUE(g.log_y);
      ASSERT_EQ(g.y_ticks.values.size(), g.y_ticks.labels.size());
      ASSERT_GE(g.y_ticks.values.size(), 2u);
      for (std::size_t i = 1; i < g.y_ticks.values.size(); ++i) {
        const double gap =
            g.toPixel(0, g.y_ticks.values[i - 1]).y - g.toPixel(0, g.y_ticks.values[i]).y;
        EXPECT_GE(gap, plot_detail::digitHeight(kTickFont) + 4) << "labels overlap";
      }
      for (const double v : g.y_ticks.values) {
        EXPECT_GE(v, g.limits.y_lo);
        EXPECT_LE(v, g.limits.y_hi);
      }
      int widest = 0;
      for (const auto& label : g.y_ticks.labels)
        widest = std::max(widest, textSize(label, kTickFont).width);
      EXPECT_GE(g.plot.x - cell.x, widest + plot_detail::kTickLength) << "y labels clipped";
    }
  }
}

TEST(PlotLayout, ShortAxesStillGetAtLeastTwoTicks) {
  Axes axes;
  axes.setXLabel("time", "s");
  axes.setYLabel("w", "rad/s");
  axes.addLine({0, 30}, {-0.8, 0.8});  // with 1-2-5 steps and 3 ticks only "0" would fit
  for (const int height : {130, 160, 200}) {
    const auto g = computeGeometry(axes, cv::Rect(0, 0, 400, height));
    EXPECT_GE(g.y_ticks.values.size(), 2u) << "cell height " << height;
    EXPECT_GE(g.x_ticks.values.size(), 2u) << "cell height " << height;
  }
}

TEST(PlotLayout, AutoLegendGoesToTheCornerWithoutData) {
  Figure figure(1, 1, 800, 500);
  Axes& axes = figure.axes();
  // Data along the top and left edges: only the bottom-right corner is free.
  axes.addLine({0, 0, 1}, {0, 1, 1}, {}, "edges");
  axes.addLine({0, 0.5}, {1, 0.5}, {}, "diagonal");
  const auto path = plot_test::freshDir() / "legend.png";
  figure.savePng(path.string());
  const cv::Mat img = cv::imread(path.string());
  const PanelLayout l = figure.layout(0, 0);
  const cv::Rect plot(l.left, l.top, l.width, l.height);
  // The legend border is the only (190, 190, 190) grey inside a 2-D plot area.
  const cv::Rect box = cv::boundingRect(plot_test::colorMask(img(plot), {190, 190, 190}, 3));
  ASSERT_GT(box.area(), 100);
  EXPECT_GT(box.x + box.width / 2, plot.width / 2);
  EXPECT_GT(box.y + box.height / 2, plot.height / 2);
}

}  // namespace
}  // namespace agtrack
