#pragma once
// Private: layout and rendering of one Axes inside its cell of the figure.

#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "agtrack/plot/axes.hpp"

namespace agtrack::plot_detail {

inline constexpr int kPad = 8;
inline constexpr int kTickLength = 5;

struct AxisTicks {
  std::vector<double> values;
  std::vector<std::string> labels;
  std::vector<double> minor;  ///< unlabelled ticks between the labelled ones (log axes)
  double step = 0.0;          ///< 0 on a log axis, whose labelled ticks are not evenly spaced
  /// Non-empty when labels are relative to an offset (huge values with tiny steps, e.g. epoch
  /// times in seconds): "+1700000000".
  std::string offset_label;
};

struct PanelGeometry {
  cv::Rect cell;
  cv::Rect plot;  ///< plot area; data is drawn only inside it
  Limits limits;
  bool log_y = false;
  AxisTicks x_ticks, y_ticks;

  /// Data -> pixel coordinates relative to the plot area: x_lo is column 0, x_hi column width,
  /// y_hi row 0, y_lo row height (linear in log10(y) on a log axis; y must then be > 0).
  cv::Point2d toPixel(double x, double y) const;
};

/// Marker for a line stretch with a single finite sample, which has no segment to draw.
inline MarkerStyle loneSampleMarker(const Series& s) {
  return MarkerStyle{s.color, 3.0 * s.width + 3.0, MarkerShape::kCircle};
}

PanelGeometry computeGeometry(const Axes& axes, const cv::Rect& cell);

void renderPanel(const Axes& axes, const PanelGeometry& geometry, cv::Mat& img);

/// Calls `run` with each maximal stretch of finite samples of `s`, mapped to plot pixels
/// (3-D series through the box projection). Non-finite samples split the stretches.
void forEachRun(const Axes& axes, const Series& s, const PanelGeometry& g,
                const std::function<void(const std::vector<cv::Point2d>&)>& run);

/// Legend inside the plot area `plot` (a view of the image). `avoid_bottom_left` reserves the
/// corner where notes are written.
void drawLegend(const Axes& axes, const PanelGeometry& g, cv::Mat& plot, bool avoid_bottom_left);

/// Floor grid, back panes, z axis and tick labels of a 3-D panel.
void draw3dBox(const Axes& axes, const PanelGeometry& g, cv::Mat& img);

}  // namespace agtrack::plot_detail
