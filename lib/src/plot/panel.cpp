// Rendering of one panel: grid, series clipped to the plot area, frame, ticks, labels, notes.

#include "panel.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "box3d.hpp"
#include "canvas.hpp"
#include "sample.hpp"

namespace agtrack::plot_detail {
namespace {

constexpr Color kGridColor{228, 228, 228};
constexpr Color kMinorGridColor{243, 243, 243};
constexpr int kMinorTickLength = 3;
constexpr Color kFrameColor{40, 40, 40};
constexpr Color kNoteColor{110, 110, 110};

// Spans are a backdrop: drawn first, so the grid and the data stay visible on top.
void drawSpans(const Axes& axes, const PanelGeometry& g, cv::Mat& plot) {
  for (const Series& s : axes.series()) {
    if (s.kind != Series::Kind::kVSpan || !drawnSample(s, 0, false)) continue;
    const double a = std::clamp(g.toPixel(s.x[0], 0).x, 0.0, double(plot.cols));
    const double b = std::clamp(g.toPixel(s.x[1], 0).x, 0.0, double(plot.cols));
    const int x0 = int(std::lround(a)), x1 = std::max(x0 + 1, int(std::lround(b)));
    if (x0 >= plot.cols) continue;
    cv::rectangle(plot, cv::Rect(x0, 0, x1 - x0, plot.rows), bgr(s.color), cv::FILLED);
  }
}

void drawGrid(const PanelGeometry& g, cv::Mat& plot) {
  for (const double y : g.y_ticks.minor) {
    const double py = g.toPixel(0, y).y;
    drawPolyline(plot, {{0.0, py}, {double(plot.cols), py}}, kMinorGridColor, 1.0, false);
  }
  for (const double x : g.x_ticks.values) {
    const double px = g.toPixel(x, 0).x;
    drawPolyline(plot, {{px, 0.0}, {px, double(plot.rows)}}, kGridColor, 1.0, false);
  }
  for (const double y : g.y_ticks.values) {
    const double py = g.toPixel(0, y).y;
    drawPolyline(plot, {{0.0, py}, {double(plot.cols), py}}, kGridColor, 1.0, false);
  }
}

void drawSeries(const Axes& axes, const Series& s, const PanelGeometry& g, cv::Mat& plot) {
  const double w = plot.cols, h = plot.rows;
  const bool reference = s.kind == Series::Kind::kHLine || s.kind == Series::Kind::kVLines;
  if (reference && axes.view3d()) return;  // a screen-space line means nothing in a 3-D box
  switch (s.kind) {
    case Series::Kind::kVSpan:
      return;  // drawn before the grid (drawSpans)
    case Series::Kind::kHLine:
      if (drawnSample(s, 0, axes.logY())) {
        const double py = g.toPixel(0, s.y[0]).y;
        drawPolyline(plot, {{0.0, py}, {w, py}}, s.color, s.width, s.dashed);
      }
      return;
    case Series::Kind::kVLines:
      for (const double x : s.x) {
        if (!std::isfinite(x)) continue;
        const double px = g.toPixel(x, 0).x;
        drawPolyline(plot, {{px, 0.0}, {px, h}}, s.color, s.width, s.dashed);
      }
      return;
    case Series::Kind::kScatter:
      forEachRun(axes, s, g, [&](const std::vector<cv::Point2d>& run) {
        for (const auto& p : run) drawMarker(plot, p, s.marker, s.color);
      });
      return;
    case Series::Kind::kLine:
      forEachRun(axes, s, g, [&](const std::vector<cv::Point2d>& run) {
        if (run.size() == 1) {
          // A lone sample has no segment to draw; a marker keeps it visible.
          drawMarker(plot, run[0], loneSampleMarker(s), s.color);
        } else {
          drawPolyline(plot, run, s.color, s.width, s.dashed);
        }
      });
      return;
  }
}

void drawXAxis(const Axes& axes, const PanelGeometry& g, cv::Mat& img) {
  const cv::Rect& p = g.plot;
  const int y0 = p.y + p.height;
  for (std::size_t i = 0; i < g.x_ticks.values.size(); ++i) {
    const double x = p.x + g.toPixel(g.x_ticks.values[i], 0).x;
    cv::line(img, {int(std::lround(x)), y0}, {int(std::lround(x)), y0 + kTickLength},
             bgr(kFrameColor), 1, cv::LINE_AA);
    drawText(img, g.x_ticks.labels[i], {x, double(y0 + kTickLength + 4)}, kTickFont, kFrameColor,
             HAlign::kCenter, VAlign::kTop);
  }
  const int tick_h = textSize("0", kTickFont).height;
  if (!g.x_ticks.offset_label.empty()) {
    drawText(img, g.x_ticks.offset_label,
             {double(p.x + p.width), double(y0 + kTickLength + 8 + tick_h)}, kTickFont, kFrameColor,
             HAlign::kRight, VAlign::kTop);
  }
  if (!axes.xLabel().empty()) {
    const double cy = g.cell.y + g.cell.height - kPad;
    drawText(img, axes.xLabel(), {p.x + p.width / 2.0, cy}, kLabelFont, kFrameColor,
             HAlign::kCenter, VAlign::kBottom);
  }
}

void drawYAxis(const Axes& axes, const PanelGeometry& g, cv::Mat& img) {
  const cv::Rect& p = g.plot;
  for (std::size_t i = 0; i < g.y_ticks.values.size(); ++i) {
    const double y = p.y + g.toPixel(0, g.y_ticks.values[i]).y;
    cv::line(img, {p.x - 1, int(std::lround(y))}, {p.x - 1 - kTickLength, int(std::lround(y))},
             bgr(kFrameColor), 1, cv::LINE_AA);
    drawText(img, g.y_ticks.labels[i], {double(p.x - kTickLength - 4), y}, kTickFont, kFrameColor,
             HAlign::kRight, VAlign::kCenter);
  }
  for (const double minor : g.y_ticks.minor) {
    const int y = int(std::lround(p.y + g.toPixel(0, minor).y));
    cv::line(img, {p.x - 1, y}, {p.x - 1 - kMinorTickLength, y}, bgr(kFrameColor), 1, cv::LINE_AA);
  }
  if (!g.y_ticks.offset_label.empty()) {
    drawText(img, g.y_ticks.offset_label, {double(p.x), double(p.y - 4)}, kTickFont, kFrameColor,
             HAlign::kLeft, VAlign::kBottom);
  }
  if (!axes.yLabel().empty()) {
    const double h = textSize(axes.yLabel(), kLabelFont).height;
    drawVerticalText(img, axes.yLabel(), {g.cell.x + kPad + h / 2.0, p.y + p.height / 2.0},
                     kLabelFont, kFrameColor);
  }
}

// "3 non-finite samples skipped", "12 samples <= 0 skipped (log axis)", or both; "" for none.
std::string skippedNote(const Axes& axes) {
  const std::size_t bad = axes.nonFiniteCount(), non_positive = axes.nonPositiveCount();
  const auto samples = [](std::size_t n) { return n == 1 ? " sample" : " samples"; };
  if (bad == 0 && non_positive == 0) return "";
  if (non_positive == 0) {
    return std::to_string(bad) + " non-finite" + samples(bad) +
           " skipped (NaN, inf or beyond 1e15)";
  }
  if (bad == 0)
    return std::to_string(non_positive) + samples(non_positive) + " <= 0 skipped (log axis)";
  return std::to_string(bad) + " non-finite, " + std::to_string(non_positive) + " <= 0" +
         samples(bad + non_positive) + " skipped (log axis)";
}

// Returns true when a note occupies the bottom-left corner of the plot area.
bool drawNotes(const Axes& axes, cv::Mat& plot) {
  if (axes.empty()) {
    drawText(plot, "no data", {plot.cols / 2.0, plot.rows / 2.0}, kLabelFont, kNoteColor,
             HAlign::kCenter, VAlign::kCenter);
  }
  const std::string note = skippedNote(axes);
  if (note.empty()) return false;
  const cv::Size size = textSize(note, kNoteFont);
  const cv::Point2d anchor(kPad, plot.rows - kPad);
  cv::rectangle(
      plot, cv::Rect(kPad - 3, plot.rows - kPad - size.height - 3, size.width + 6, size.height + 6),
      cv::Scalar::all(255), cv::FILLED);
  drawText(plot, note, anchor, kNoteFont, kNoteColor, HAlign::kLeft, VAlign::kBottom);
  return true;
}

}  // namespace

void forEachRun(const Axes& axes, const Series& s, const PanelGeometry& g,
                const std::function<void(const std::vector<cv::Point2d>&)>& run) {
  std::optional<Box3d> box;
  if (axes.view3d()) box = computeBox(axes);
  const bool log_y = axes.logY();
  const bool wrapped = s.wrap_period > 0.0 && !box && !log_y;
  std::vector<cv::Point2d> points;
  std::size_t last = 0;  // the previous sample of the current stretch
  for (std::size_t i = 0; i <= s.x.size(); ++i) {
    if (i == s.x.size() || !drawnSample(s, i, log_y)) {
      if (!points.empty()) run(points);
      points.clear();
      continue;
    }
    if (box) {
      const Eigen::Vector2d q = box->project(s.x[i], s.y[i], box->zOf(s, i));
      points.push_back(g.toPixel(q.x(), q.y()));
      continue;
    }
    if (wrapped && !points.empty() && std::abs(s.y[i] - s.y[last]) > 0.5 * s.wrap_period) {
      // A wrap: run on to the unwrapped value (off the panel, clipped), then come back in from
      // the other side, instead of a vertical line across the panel.
      const double shift = s.y[i] > s.y[last] ? -s.wrap_period : s.wrap_period;
      points.push_back(g.toPixel(s.x[i], s.y[i] + shift));
      run(points);
      points.assign(1, g.toPixel(s.x[last], s.y[last] - shift));
    }
    points.push_back(g.toPixel(s.x[i], s.y[i]));
    last = i;
  }
}

void renderPanel(const Axes& axes, const PanelGeometry& g, cv::Mat& img) {
  cv::Mat plot = img(g.plot);  // a view: drawing through it cannot leave the plot area
  if (axes.view3d()) {
    draw3dBox(axes, g, img);
  } else {
    drawSpans(axes, g, plot);
    if (axes.grid()) drawGrid(g, plot);
  }
  for (const Series& s : axes.series()) drawSeries(axes, s, g, plot);
  if (!axes.view3d()) {
    cv::rectangle(img, cv::Rect(g.plot.x - 1, g.plot.y - 1, g.plot.width + 2, g.plot.height + 2),
                  bgr(kFrameColor), 1);
    drawXAxis(axes, g, img);
    drawYAxis(axes, g, img);
  }
  if (!axes.title().empty()) {
    drawText(img, axes.title(), {g.plot.x + g.plot.width / 2.0, double(g.cell.y + kPad)},
             kTitleFont, kFrameColor, HAlign::kCenter, VAlign::kTop);
  }
  const bool notes_bottom_left = drawNotes(axes, plot);
  drawLegend(axes, g, plot, notes_bottom_left);
}

}  // namespace agtrack::plot_detail
