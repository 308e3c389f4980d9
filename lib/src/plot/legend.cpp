// Legend: one entry per labelled series, placed in the corner that hides the least data.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "canvas.hpp"
#include "panel.hpp"
#include "sample.hpp"

namespace agtrack::plot_detail {
namespace {

constexpr int kSampleWidth = 28;
constexpr int kRowGap = 6;
constexpr double kSampleSpacingPx = 4.0;
constexpr Color kBorderColor{190, 190, 190};
constexpr Color kTextColor{40, 40, 40};

// Points along everything drawn, every few pixels, so long segments count as much as dense
// samples when judging which corner is free.
std::vector<cv::Point2d> occupiedPixels(const Axes& axes, const PanelGeometry& g, cv::Size size) {
  std::vector<cv::Point2d> out;
  auto along = [&](cv::Point2d a, cv::Point2d b) {
    const double n = std::min(1e4, std::ceil(std::hypot(b.x - a.x, b.y - a.y) / kSampleSpacingPx));
    for (double k = 0; k <= n; ++k) out.push_back(a + (b - a) * (n > 0 ? k / n : 0.0));
  };
  for (const Series& s : axes.series()) {
    if (s.kind == Series::Kind::kVSpan) continue;  // a backdrop: a legend may cover it
    if (s.kind == Series::Kind::kHLine && drawnSample(s, 0, axes.logY())) {
      const double y = g.toPixel(0, s.y[0]).y;
      along({0, y}, {double(size.width), y});
    } else if (s.kind == Series::Kind::kVLines) {
      for (const double x : s.x) {
        if (std::isfinite(x))
          along({g.toPixel(x, 0).x, 0}, {g.toPixel(x, 0).x, double(size.height)});
      }
    } else {
      forEachRun(axes, s, g, [&](const std::vector<cv::Point2d>& run) {
        out.push_back(run.front());
        for (std::size_t i = 1; i < run.size(); ++i) along(run[i - 1], run[i]);
      });
    }
  }
  return out;
}

std::size_t drawnSamples(const Series& s, bool log_y) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    n += drawnSample(s, i, log_y) ? 1 : 0;
  }
  return n;
}

cv::Rect cornerRect(LegendPosition where, cv::Size box, cv::Size plot) {
  const bool right = where == LegendPosition::kTopRight || where == LegendPosition::kBottomRight;
  const bool bottom = where == LegendPosition::kBottomLeft || where == LegendPosition::kBottomRight;
  return {right ? plot.width - kPad - box.width : kPad,
          bottom ? plot.height - kPad - box.height : kPad, box.width, box.height};
}

LegendPosition bestCorner(const Axes& axes, const PanelGeometry& g, cv::Size box, cv::Size plot,
                          bool avoid_bottom_left) {
  // matplotlib's order of preference breaks ties.
  const std::array<LegendPosition, 4> order = {LegendPosition::kTopRight, LegendPosition::kTopLeft,
                                               LegendPosition::kBottomLeft,
                                               LegendPosition::kBottomRight};
  const auto points = occupiedPixels(axes, g, plot);
  LegendPosition best = order[0];
  double best_count = std::numeric_limits<double>::infinity();
  for (const LegendPosition where : order) {
    const cv::Rect r = cornerRect(where, box, plot);
    double count = 0;
    for (const auto& p : points) count += r.contains(cv::Point(int(p.x), int(p.y))) ? 1 : 0;
    if (avoid_bottom_left && where == LegendPosition::kBottomLeft) count += 1e12;
    if (count < best_count) {
      best_count = count;
      best = where;
    }
  }
  return best;
}

}  // namespace

void drawLegend(const Axes& axes, const PanelGeometry& g, cv::Mat& plot, bool avoid_bottom_left) {
  if (axes.legend() == LegendPosition::kNone) return;
  std::vector<const Series*> entries;
  int text_w = 0;
  for (const Series& s : axes.series()) {
    if (s.label.empty()) continue;
    entries.push_back(&s);
    text_w = std::max(text_w, textSize(s.label, kTickFont).width);
  }
  if (entries.empty()) return;
  const int row_h = textSize("Ag", kTickFont).height + kRowGap;
  const cv::Size box(kPad + kSampleWidth + kPad + text_w + kPad,
                     kRowGap + static_cast<int>(entries.size()) * row_h);
  const LegendPosition where = axes.legend() == LegendPosition::kAuto
                                   ? bestCorner(axes, g, box, plot.size(), avoid_bottom_left)
                                   : axes.legend();
  const cv::Rect r = cornerRect(where, box, plot.size());
  cv::rectangle(plot, r, cv::Scalar::all(255), cv::FILLED);
  cv::rectangle(plot, r, bgr(kBorderColor), 1);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Series& s = *entries[i];
    const double cy = r.y + kRowGap / 2.0 + (i + 0.5) * row_h;
    const double x0 = r.x + kPad;
    if (s.kind == Series::Kind::kScatter) {
      drawMarker(plot, {x0 + kSampleWidth / 2.0, cy}, s.marker, s.color);
    } else if (s.kind == Series::Kind::kVSpan) {
      const int half = row_h / 2 - kRowGap / 2;
      const cv::Rect swatch(int(x0), int(std::lround(cy)) - half, kSampleWidth, 2 * half);
      cv::rectangle(plot, swatch, bgr(s.color), cv::FILLED);
      cv::rectangle(plot, swatch, bgr(kBorderColor), 1);
    } else if (s.kind == Series::Kind::kLine && drawnSamples(s, axes.logY()) == 1) {
      // Matches how the lone sample is drawn in the plot.
      drawMarker(plot, {x0 + kSampleWidth / 2.0, cy}, loneSampleMarker(s), s.color);
    } else {
      drawPolyline(plot, {{x0, cy}, {x0 + kSampleWidth, cy}}, s.color, s.width, s.dashed);
    }
    drawText(plot, s.label, {x0 + kSampleWidth + kPad, cy}, kTickFont, kTextColor, HAlign::kLeft,
             VAlign::kCenter);
  }
}

}  // namespace agtrack::plot_detail
