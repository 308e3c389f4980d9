#pragma once
// One plot panel: series, labels, limits and options. Pure data; rendering lives in
// lib/src/plot so that no OpenCV type reaches this header.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "agtrack/plot/color.hpp"
#include "agtrack/plot/projection.hpp"

namespace agtrack {

struct LineStyle {
  std::optional<Color> color;  ///< unset: the next colour of the default palette
  double width = 2.0;          ///< px
  bool dashed = false;
};

enum class MarkerShape { kCircle, kSquare, kTriangle, kCross };

struct MarkerStyle {
  std::optional<Color> color;  ///< unset: the next colour of the default palette
  double size = 7.0;           ///< px, diameter
  MarkerShape shape = MarkerShape::kCircle;
};

enum class LegendPosition { kAuto, kNone, kTopRight, kTopLeft, kBottomRight, kBottomLeft };

enum class AxisScale { kLinear, kLog };

/// One thing drawn in an Axes. `z` is filled only for 3-D lines and markers.
struct Series {
  enum class Kind { kLine, kScatter, kHLine, kVLines, kVSpan };
  Kind kind = Kind::kLine;
  std::vector<double> x, y, z;
  Color color;
  double width = 2.0;
  bool dashed = false;
  MarkerStyle marker;
  std::string label;
  /// Lines of wrapped values (angles): a jump of more than half this period between
  /// neighbouring samples is a wrap, not a move. 0: not wrapped.
  double wrap_period = 0.0;
};

/// Axis limits of a panel in data units.
struct Limits {
  double x_lo = 0.0, x_hi = 1.0, y_lo = 0.0, y_hi = 1.0;
};

class Axes {
 public:
  void setTitle(std::string title) { title_ = std::move(title); }
  /// Axis labels; a non-empty unit is appended as "label [unit]".
  void setXLabel(const std::string& label, const std::string& unit = "");
  void setYLabel(const std::string& label, const std::string& unit = "");

  /// Polyline through (x[i], y[i]). Non-finite samples are skipped and break the line; a line
  /// with a single finite sample is drawn as a marker. Throws std::invalid_argument when the
  /// lengths differ or the width is not in (0, 100] px.
  void addLine(const std::vector<double>& x, const std::vector<double>& y, LineStyle style = {},
               std::string label = "");
  void addScatter(const std::vector<double>& x, const std::vector<double>& y,
                  MarkerStyle style = {}, std::string label = "");
  /// Horizontal line across the panel, e.g. an actuator bound or a reference value. Reference
  /// lines (addHLine, addVLines) belong to 2-D panels and are not drawn in a 3-D view.
  void addHLine(double y, LineStyle style = {}, std::string label = "");
  /// Vertical lines at each of `xs`, e.g. events on a time axis; one legend entry.
  void addVLines(const std::vector<double>& xs, LineStyle style = {}, std::string label = "");
  /// Shaded band over x_lo <= x <= x_hi and the full height, behind the grid and the data,
  /// e.g. a time window. Throws std::invalid_argument unless x_lo <= x_hi (both finite).
  void addVSpan(double x_lo, double x_hi, Color color, std::string label = "");
  /// A line of values wrapped to one `period` (2 pi for angles in (-pi, pi]): where two
  /// neighbouring samples differ by more than period / 2 the line leaves the panel on one side
  /// and comes back on the other, as the unwrapped value would, instead of crossing it
  /// vertically. Not applied on a log axis. Throws std::invalid_argument as addLine does and
  /// for a period that is not finite and positive.
  void addWrappedLine(const std::vector<double>& x, const std::vector<double>& y, double period,
                      LineStyle style = {}, std::string label = "");

  /// Switches the panel to a 3-D view; afterwards use addLine3d/addScatter3d. 2-D lines added
  /// to a 3-D panel lie on the floor of the box (z = bottom of the box), e.g. a ground path.
  void set3dView(const View3d& view);
  void addLine3d(const std::vector<double>& x, const std::vector<double>& y,
                 const std::vector<double>& z, LineStyle style = {}, std::string label = "");
  void addScatter3d(const std::vector<double>& x, const std::vector<double>& y,
                    const std::vector<double>& z, MarkerStyle style = {}, std::string label = "");

  /// Same pixels per unit on both axes; the shorter range is widened to fill the panel.
  void setEqualAspect(bool equal) { equal_aspect_ = equal; }
  /// Fixed limits instead of the data range. Throw std::invalid_argument unless lo < hi, finite.
  void setXLimits(double lo, double hi);
  void setYLimits(double lo, double hi);
  /// kLog: base-10 y axis with decade ticks (2-D panels only). Samples with y <= 0 cannot be
  /// drawn there: they break the line like non-finite ones and are counted in the panel note.
  /// Throws std::invalid_argument for kLog when fixed y limits include y <= 0.
  void setYScale(AxisScale scale);
  void setGrid(bool grid) { grid_ = grid; }
  void setLegend(LegendPosition position) { legend_ = position; }

  const std::string& title() const { return title_; }
  const std::string& xLabel() const { return x_label_; }
  const std::string& yLabel() const { return y_label_; }
  const std::vector<Series>& series() const { return series_; }
  bool equalAspect() const { return equal_aspect_ || view3d_.has_value(); }
  bool grid() const { return grid_; }
  LegendPosition legend() const { return legend_; }
  AxisScale yScale() const { return y_scale_; }
  /// True when y is drawn on a log scale: kLog in a 2-D panel.
  bool logY() const { return y_scale_ == AxisScale::kLog && !view3d_; }
  const std::optional<View3d>& view3d() const { return view3d_; }

  /// Limits from the user's setXLimits/setYLimits or else from the padded data range (all
  /// series, including reference lines; on a log axis the positive y only, padded in decades).
  /// For a 3-D panel these are the projected coordinates.
  Limits limits() const;
  /// Count of samples skipped because x, y (or z) was NaN or infinite.
  std::size_t nonFiniteCount() const;
  /// Count of finite samples skipped because y <= 0 on a log axis (0 on a linear one).
  std::size_t nonPositiveCount() const;
  /// True when no series has a single finite sample to draw.
  bool empty() const;

 private:
  Color nextColor(const std::optional<Color>& requested);
  void addXy(Series::Kind kind, const std::vector<double>& x, const std::vector<double>& y,
             const std::vector<double>* z, Color color, std::string label, const char* what);

  std::string title_, x_label_, y_label_;
  std::vector<Series> series_;
  std::optional<std::pair<double, double>> x_limits_, y_limits_;
  std::optional<View3d> view3d_;
  bool equal_aspect_ = false;
  bool grid_ = true;
  AxisScale y_scale_ = AxisScale::kLinear;
  LegendPosition legend_ = LegendPosition::kAuto;
  std::size_t auto_colors_used_ = 0;
};

}  // namespace agtrack
