#include "agtrack/plot/axes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "agtrack/plot/ticks.hpp"
#include "box3d.hpp"
#include "sample.hpp"

namespace agtrack {
namespace {

using plot_detail::drawnSample;
using plot_detail::SampleState;
using plot_detail::sampleState;

std::string withUnit(const std::string& label, const std::string& unit) {
  return unit.empty() ? label : label + " [" + unit + "]";
}

std::pair<double, double> checkedLimits(double lo, double hi, const char* what) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
    throw std::invalid_argument(std::string("Axes::") + what + ": need finite lo < hi, got [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return {lo, hi};
}

void merge(std::pair<double, double>& into, const std::pair<double, double>& r) {
  into.first = std::min(into.first, r.first);
  into.second = std::max(into.second, r.second);
}

// Only samples that are drawn count: (NaN, 1) must not stretch the y axis to include 1.
void mergeDrawnSamples(const Series& s, bool log_y, std::pair<double, double>& xr,
                       std::pair<double, double>& yr) {
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!drawnSample(s, i, log_y)) continue;
    if (s.kind != Series::Kind::kHLine) merge(xr, {s.x[i], s.x[i]});
    if (s.kind != Series::Kind::kVLines && s.kind != Series::Kind::kVSpan) {
      merge(yr, {s.y[i], s.y[i]});
    }
  }
}

std::size_t countState(const std::vector<Series>& series, bool log_y, SampleState state) {
  std::size_t count = 0;
  for (const Series& s : series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) count += sampleState(s, i, log_y) == state;
  }
  return count;
}

void requirePositive(const std::optional<std::pair<double, double>>& limits, const char* what) {
  if (limits && !(limits->first > 0.0)) {
    throw std::invalid_argument(
        std::string("Axes::") + what + ": a log axis needs y limits > 0, got [" +
        std::to_string(limits->first) + ", " + std::to_string(limits->second) + "]");
  }
}

void checkSize(double px, const char* what, const char* name) {
  if (!(px > 0.0 && px <= 100.0)) {
    throw std::invalid_argument(std::string("Axes::") + what + ": " + name +
                                " must be in (0, 100] px, got " + std::to_string(px));
  }
}

}  // namespace

void Axes::setXLabel(const std::string& label, const std::string& unit) {
  x_label_ = withUnit(label, unit);
}

void Axes::setYLabel(const std::string& label, const std::string& unit) {
  y_label_ = withUnit(label, unit);
}

Color Axes::nextColor(const std::optional<Color>& requested) {
  return requested ? *requested : paletteColor(auto_colors_used_++);
}

void Axes::addXy(Series::Kind kind, const std::vector<double>& x, const std::vector<double>& y,
                 const std::vector<double>* z, Color color, std::string label, const char* what) {
  if (x.size() != y.size() || (z && z->size() != x.size())) {
    throw std::invalid_argument(std::string("Axes::") + what + ": x has " +
                                std::to_string(x.size()) + " samples but y has " +
                                std::to_string(y.size()) +
                                (z ? " and z has " + std::to_string(z->size()) : std::string()) +
                                " (series '" + label + "')");
  }
  Series s;
  s.kind = kind;
  s.x = x;
  s.y = y;
  if (z) s.z = *z;
  s.color = color;
  s.label = std::move(label);
  series_.push_back(std::move(s));
}

void Axes::addLine(const std::vector<double>& x, const std::vector<double>& y, LineStyle style,
                   std::string label) {
  checkSize(style.width, "addLine", "width");
  addXy(Series::Kind::kLine, x, y, nullptr, nextColor(style.color), std::move(label), "addLine");
  series_.back().width = style.width;
  series_.back().dashed = style.dashed;
}

void Axes::addScatter(const std::vector<double>& x, const std::vector<double>& y, MarkerStyle style,
                      std::string label) {
  checkSize(style.size, "addScatter", "marker size");
  addXy(Series::Kind::kScatter, x, y, nullptr, nextColor(style.color), std::move(label),
        "addScatter");
  series_.back().marker = style;
}

void Axes::addHLine(double y, LineStyle style, std::string label) {
  checkSize(style.width, "addHLine", "width");
  addXy(Series::Kind::kHLine, {0.0}, {y}, nullptr, nextColor(style.color), std::move(label),
        "addHLine");
  series_.back().width = style.width;
  series_.back().dashed = style.dashed;
}

void Axes::addVLines(const std::vector<double>& xs, LineStyle style, std::string label) {
  checkSize(style.width, "addVLines", "width");
  addXy(Series::Kind::kVLines, xs, std::vector<double>(xs.size(), 0.0), nullptr,
        nextColor(style.color), std::move(label), "addVLines");
  series_.back().width = style.width;
  series_.back().dashed = style.dashed;
}

void Axes::addVSpan(double x_lo, double x_hi, Color color, std::string label) {
  if (!std::isfinite(x_lo) || !std::isfinite(x_hi) || x_lo > x_hi) {
    throw std::invalid_argument("Axes::addVSpan: need finite x_lo <= x_hi, got [" +
                                std::to_string(x_lo) + ", " + std::to_string(x_hi) + "] (span '" +
                                label + "')");
  }
  addXy(Series::Kind::kVSpan, {x_lo, x_hi}, {0.0, 0.0}, nullptr, color, std::move(label),
        "addVSpan");
}

void Axes::addWrappedLine(const std::vector<double>& x, const std::vector<double>& y, double period,
                          LineStyle style, std::string label) {
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw std::invalid_argument("Axes::addWrappedLine: period must be finite and > 0, got " +
                                std::to_string(period) + " (series '" + label + "')");
  }
  addLine(x, y, style, std::move(label));
  series_.back().wrap_period = period;
}

void Axes::setYScale(AxisScale scale) {
  if (scale == AxisScale::kLog) requirePositive(y_limits_, "setYScale");
  y_scale_ = scale;
}

void Axes::set3dView(const View3d& view) { view3d_ = view; }

void Axes::addLine3d(const std::vector<double>& x, const std::vector<double>& y,
                     const std::vector<double>& z, LineStyle style, std::string label) {
  checkSize(style.width, "addLine3d", "width");
  addXy(Series::Kind::kLine, x, y, &z, nextColor(style.color), std::move(label), "addLine3d");
  series_.back().width = style.width;
  series_.back().dashed = style.dashed;
}

void Axes::addScatter3d(const std::vector<double>& x, const std::vector<double>& y,
                        const std::vector<double>& z, MarkerStyle style, std::string label) {
  checkSize(style.size, "addScatter3d", "marker size");
  addXy(Series::Kind::kScatter, x, y, &z, nextColor(style.color), std::move(label), "addScatter3d");
  series_.back().marker = style;
}

void Axes::setXLimits(double lo, double hi) { x_limits_ = checkedLimits(lo, hi, "setXLimits"); }

void Axes::setYLimits(double lo, double hi) {
  const auto limits = checkedLimits(lo, hi, "setYLimits");
  if (y_scale_ == AxisScale::kLog) requirePositive(limits, "setYLimits");
  y_limits_ = limits;
}

Limits Axes::limits() const {
  std::pair<double, double> xr = dataRange({}), yr = dataRange({});
  if (view3d_) {
    // The box corners bound everything drawn in a 3-D panel, labels aside.
    const plot_detail::Box3d box = plot_detail::computeBox(*this);
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector2d p =
          box.project(corner & 1 ? box.hi[0] : box.lo[0], corner & 2 ? box.hi[1] : box.lo[1],
                      corner & 4 ? box.hi[2] : box.lo[2]);
      merge(xr, {p.x(), p.x()});
      merge(yr, {p.y(), p.y()});
    }
  } else {
    for (const Series& s : series_) mergeDrawnSamples(s, logY(), xr, yr);
  }
  // A 3-D box ends on ticks already; its labels get room from the panel layout.
  const double padding = view3d_ ? 0.01 : 0.05;
  const auto [x_lo, x_hi] = x_limits_.value_or(axisRange(xr.first, xr.second, padding));
  const auto [y_lo, y_hi] = y_limits_.value_or(logY() ? logAxisRange(yr.first, yr.second, padding)
                                                      : axisRange(yr.first, yr.second, padding));
  return {x_lo, x_hi, y_lo, y_hi};
}

std::size_t Axes::nonFiniteCount() const {
  return countState(series_, logY(), SampleState::kNonFinite);
}

std::size_t Axes::nonPositiveCount() const {
  return countState(series_, logY(), SampleState::kNonPositive);
}

bool Axes::empty() const {
  for (const Series& s : series_) {
    if (s.kind == Series::Kind::kVSpan) continue;  // a backdrop is not data
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (drawnSample(s, i, logY())) return false;
    }
  }
  return true;
}

}  // namespace agtrack
