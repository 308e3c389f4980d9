// Layout of one panel: tick selection and margins sized from the actual label extents, so
// labels neither overlap each other nor get clipped by the cell.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "agtrack/plot/ticks.hpp"
#include "canvas.hpp"
#include "panel.hpp"

namespace agtrack::plot_detail {
namespace {

// Above this ratio of magnitude to step the labels would need ~7+ significant digits each.
constexpr double kOffsetRatio = 1e6;
constexpr int kMinTicks = 2;
constexpr int kMaxTicks = 10;
constexpr int kMinPlotSide = 20;
constexpr double kMinMinorGapPx = 4.0;

std::string offsetText(double offset) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%s%.15g", offset >= 0 ? "+" : "", offset);
  return buffer;
}

// Power of ten factored out of scientific-range labels so they read 0, 0.5, 1.0 with one
// "x1e12" note instead of mixing "5e11" and "1.0e12". Limited so labels keep <= 4 digits.
int commonExponent(const std::vector<double>& shown, double step) {
  double magnitude = 0.0;
  for (const double v : shown) magnitude = std::max(magnitude, std::abs(v));
  const int step_exponent = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  if (magnitude == 0.0) return step_exponent;
  return std::min(static_cast<int>(std::floor(std::log10(magnitude) + 1e-9)), step_exponent + 3);
}

AxisTicks labelTicks(double lo, double hi, int max_ticks) {
  AxisTicks t;
  t.values = niceTicks(lo, hi, max_ticks);
  t.step = niceStep(lo, hi, max_ticks);
  if (!(t.step > 0.0) || t.values.empty()) {
    for (const double v : t.values) t.labels.push_back(formatTick(v, 0.0));
    return t;
  }
  const double magnitude = std::max(std::abs(lo), std::abs(hi));
  const bool offset = magnitude / t.step >= kOffsetRatio;
  const double k0 = std::round(t.values.front() / t.step);
  std::vector<double> shown;
  for (const double v : t.values) {
    // Relative values come from integer multiples so the huge offset cannot leak rounding noise.
    shown.push_back(offset ? (std::round(v / t.step) - k0) * t.step : v);
  }
  int exponent = 0;
  if (t.step >= 1e5 || t.step < 1e-4) exponent = commonExponent(shown, t.step);
  const double scale = std::pow(10.0, exponent);
  for (const double v : shown) t.labels.push_back(formatTick(v / scale, t.step / scale));
  if (exponent != 0) t.offset_label = "x1e" + std::to_string(exponent);
  if (offset) {
    t.offset_label += (t.offset_label.empty() ? "" : " ") + offsetText(t.values.front());
  }
  return t;
}

// Labelled and minor ticks of a log axis. A range too narrow for 1-2-5 steps gets the linear
// nice ticks, labelled with their step like a linear axis.
AxisTicks logLabelTicks(double lo, double hi, int max_ticks) {
  LogTicks lt = logTicks(lo, hi, max_ticks);
  if (lt.linear) return labelTicks(lo, hi, max_ticks);
  AxisTicks t;
  t.labels = logTickLabels(lt.major);
  t.values = std::move(lt.major);
  t.minor = std::move(lt.minor);
  return t;
}

// Position along an axis as a fraction of its length.
double axisFraction(double v, double lo, double hi, bool log_axis) {
  if (!log_axis) return (v - lo) / (hi - lo);
  return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
}

double smallestGapPx(const std::vector<double>& values, double lo, double hi, int length_px,
                     bool log_axis) {
  double gap = HUGE_VAL;
  for (std::size_t i = 1; i < values.size(); ++i) {
    gap = std::min(gap, std::abs(axisFraction(values[i], lo, hi, log_axis) -
                                 axisFraction(values[i - 1], lo, hi, log_axis)) *
                            length_px);
  }
  return gap;
}

int widestLabel(const AxisTicks& t) {
  int w = 0;
  for (const auto& label : t.labels) w = std::max(w, textSize(label, kTickFont).width);
  return w;
}

bool labelsFit(const AxisTicks& t, double lo, double hi, int length_px, bool horizontal,
               bool log_axis) {
  if (t.values.size() < 2) return true;
  // Side by side labels need a word gap; stacked ones only a little air.
  const int needed = horizontal ? widestLabel(t) + 2 * kPad : digitHeight(kTickFont) + 4;
  return smallestGapPx(t.values, lo, hi, length_px, log_axis) >= needed;
}

// About one tick per 110 px along x and 60 px along y (36 px on a log axis, where a label per
// decade is what the reader counts), fewer where labels would collide; more where the density
// rule would leave a single tick (short axes with 1-2-5 steps).
AxisTicks fitTicks(double lo, double hi, int length_px, bool horizontal, bool log_axis = false) {
  const auto ticks = [&](int max_ticks) {
    return log_axis ? logLabelTicks(lo, hi, max_ticks) : labelTicks(lo, hi, max_ticks);
  };
  const int per_tick = horizontal ? 110 : (log_axis ? 36 : 60);
  const int wanted = std::clamp(length_px / per_tick + 1, kMinTicks + 1, kMaxTicks);
  AxisTicks best = ticks(kMinTicks);
  for (int max_ticks = wanted; max_ticks >= kMinTicks; --max_ticks) {
    AxisTicks t = ticks(max_ticks);
    if (labelsFit(t, lo, hi, length_px, horizontal, log_axis)) {
      best = std::move(t);
      break;
    }
  }
  for (int max_ticks = wanted + 1; best.values.size() < 2 && max_ticks <= kMaxTicks; ++max_ticks) {
    AxisTicks t = ticks(max_ticks);
    if (t.values.size() >= 2 && labelsFit(t, lo, hi, length_px, horizontal, log_axis)) {
      best = std::move(t);
    }
  }
  // Minor ticks closer than a few pixels would merge into a grey band.
  std::vector<double> all = best.values;
  all.insert(all.end(), best.minor.begin(), best.minor.end());
  std::sort(all.begin(), all.end());
  if (smallestGapPx(all, lo, hi, length_px, log_axis) < kMinMinorGapPx) best.minor.clear();
  return best;
}

Limits equalAspect(Limits l, int width, int height) {
  const double ux = (l.x_hi - l.x_lo) / width, uy = (l.y_hi - l.y_lo) / height;
  if (ux > uy) {
    const double c = 0.5 * (l.y_lo + l.y_hi), half = 0.5 * ux * height;
    l.y_lo = c - half;
    l.y_hi = c + half;
  } else {
    const double c = 0.5 * (l.x_lo + l.x_hi), half = 0.5 * uy * width;
    l.x_lo = c - half;
    l.x_hi = c + half;
  }
  return l;
}

int titleBand(const Axes& axes) {
  return kPad + (axes.title().empty() ? 0 : textSize(axes.title(), kTitleFont).height + kPad);
}

cv::Rect clampedRect(int x0, int y0, int x1, int y1) {
  return {x0, y0, std::max(kMinPlotSide, x1 - x0), std::max(kMinPlotSide, y1 - y0)};
}

void chooseTicks(const Axes& axes, const Limits& data_limits, PanelGeometry& g) {
  // Equal pixels per unit mean nothing against a log axis.
  const bool equal = axes.equalAspect() && !g.log_y;
  g.limits = equal ? equalAspect(data_limits, g.plot.width, g.plot.height) : data_limits;
  g.x_ticks = fitTicks(g.limits.x_lo, g.limits.x_hi, g.plot.width, true);
  g.y_ticks = fitTicks(g.limits.y_lo, g.limits.y_hi, g.plot.height, false, g.log_y);
}

// Plot rectangle left after reserving room for the labels the current ticks need.
cv::Rect plotRectFor(const Axes& axes, const PanelGeometry& g, int top) {
  const int label_h = textSize("Ag", kLabelFont).height;
  const int tick_h = textSize("0", kTickFont).height;
  const int left = kPad + (axes.yLabel().empty() ? 0 : label_h + kPad) + widestLabel(g.y_ticks) +
                   kTickLength + 4;
  const int offset_row = g.x_ticks.offset_label.empty() ? 0 : tick_h + 4;
  const int bottom =
      kTickLength + 4 + tick_h + offset_row + (axes.xLabel().empty() ? 0 : kPad + label_h) + kPad;
  // Room for the half of the last x label that sticks out past the frame.
  const int right = kPad + widestLabel(g.x_ticks) / 2;
  // Half a label above the frame for the top y tick label, plus the y offset note if any.
  const int offset_band = g.y_ticks.offset_label.empty() ? 0 : tick_h + 4;
  const cv::Rect& cell = g.cell;
  return clampedRect(cell.x + left, top + offset_band + tick_h / 2, cell.x + cell.width - right,
                     cell.y + cell.height - bottom);
}

}  // namespace

cv::Point2d PanelGeometry::toPixel(double x, double y) const {
  const double px = (x - limits.x_lo) / (limits.x_hi - limits.x_lo) * plot.width;
  if (log_y) return {px, (1.0 - axisFraction(y, limits.y_lo, limits.y_hi, true)) * plot.height};
  return {px, (limits.y_hi - y) / (limits.y_hi - limits.y_lo) * plot.height};
}

PanelGeometry computeGeometry(const Axes& axes, const cv::Rect& cell) {
  PanelGeometry g;
  g.cell = cell;
  g.log_y = axes.logY();
  const Limits data_limits = axes.limits();
  const int top = cell.y + titleBand(axes);
  if (axes.view3d()) {
    // The box's tick and axis labels hang outside its outline: reserve room on every side
    // that a floor edge or the z axis can face.
    const int label_room = 2 * kPad + textSize("-0.00", kTickFont).width +
                           textSize("Ag", kLabelFont).height + kTickLength;
    g.plot = clampedRect(cell.x + label_room, top, cell.x + cell.width - label_room,
                         cell.y + cell.height - label_room);
    g.limits = equalAspect(data_limits, g.plot.width, g.plot.height);
    return g;
  }
  // Ticks depend on the plot size and the margins on the tick labels: iterate to a fixed point
  // (labels change little, so two or three passes settle).
  g.plot = clampedRect(cell.x + 80, top, cell.x + cell.width - kPad, cell.y + cell.height - 60);
  for (int pass = 0; pass < 3; ++pass) {
    chooseTicks(axes, data_limits, g);
    const cv::Rect plot = plotRectFor(axes, g, top);
    if (plot == g.plot) return g;
    g.plot = plot;
  }
  chooseTicks(axes, data_limits, g);
  return g;
}

}  // namespace agtrack::plot_detail
