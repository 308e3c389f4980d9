#pragma once
// Private OpenCV drawing primitives for the plot module: aligned text, rotated text, and
// polylines clipped in floating point before they reach OpenCV's integer coordinates.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "agtrack/plot/axes.hpp"
#include "agtrack/plot/color.hpp"

namespace agtrack::plot_detail {

struct Font {
  double scale;
  int thickness;
};

inline constexpr Font kTickFont{0.45, 1};
inline constexpr Font kLabelFont{0.52, 1};
inline constexpr Font kTitleFont{0.62, 2};
inline constexpr Font kSuptitleFont{0.8, 2};
inline constexpr Font kNoteFont{0.42, 1};

enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kTop, kCenter, kBottom };

inline cv::Scalar bgr(const Color& c) { return cv::Scalar(c.b, c.g, c.r); }

/// Width and height (ascent + descent) of `text`.
cv::Size textSize(const std::string& text, const Font& font);

/// Height of a digit (no descent): how much vertical room a numeric tick label really inks.
int digitHeight(const Font& font);

/// Draws `text` so that the point `anchor` sits at the given side/centre of its box.
void drawText(cv::Mat& img, const std::string& text, cv::Point2d anchor, const Font& font,
              const Color& color, HAlign h, VAlign v);

/// Text rotated 90 deg counter-clockwise (reading bottom to top), centred on `center`.
void drawVerticalText(cv::Mat& img, const std::string& text, cv::Point2d center, const Font& font,
                      const Color& color);

/// Polyline in `img` pixel coordinates (sub-pixel), clipped to the image, anti-aliased.
/// Dashes continue across vertices so the pattern does not restart at every sample.
void drawPolyline(cv::Mat& img, const std::vector<cv::Point2d>& points, const Color& color,
                  double width, bool dashed);

void drawMarker(cv::Mat& img, cv::Point2d center, const MarkerStyle& style, const Color& color);

}  // namespace agtrack::plot_detail
