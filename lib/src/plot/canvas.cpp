#include "canvas.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace agtrack::plot_detail {
namespace {

constexpr int kFontFace = cv::FONT_HERSHEY_SIMPLEX;
// Sub-pixel bits passed to OpenCV so anti-aliased lines sit where the data says.
constexpr int kShift = 4;
constexpr double kShiftScale = 1 << kShift;
constexpr double kDashOn = 9.0, kDashOff = 6.0;
// Segments are clipped to the image grown by this margin, keeping thick line ends intact.
constexpr double kClipMargin = 8.0;
constexpr double kMinStepPx = 0.5;
// A merged segment passes within this distance of every sample it stands for.
constexpr double kMaxOffLinePx = 0.25;
// Bounds the work per merged segment (a straight run of 1e5 samples costs O(n * this)).
constexpr std::size_t kMaxMergedPoints = 48;

cv::Point fixedPoint(cv::Point2d p) {
  return {static_cast<int>(std::lround(p.x * kShiftScale)),
          static_cast<int>(std::lround(p.y * kShiftScale))};
}

// Liang-Barsky clip of segment a-b against [x0, x1] x [y0, y1]; false if nothing is left.
bool clipSegment(cv::Point2d& a, cv::Point2d& b, double x0, double y0, double x1, double y1) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - x0, x1 - a.x, a.y - y0, y1 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  const cv::Point2d start = a;
  a = start + t0 * cv::Point2d(dx, dy);
  b = start + t1 * cv::Point2d(dx, dy);
  return true;
}

void drawSegment(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& color,
                 int thickness) {
  if (!clipSegment(a, b, -kClipMargin, -kClipMargin, img.cols + kClipMargin,
                   img.rows + kClipMargin)) {
    return;
  }
  cv::line(img, fixedPoint(a), fixedPoint(b), color, thickness, cv::LINE_AA, kShift);
}

// Solid polyline: the stretches that need no clipping go to OpenCV as one polyline each, which
// rounds each joint once instead of capping both ends of every segment (a third of the work of
// an anti-aliased thick line).
void drawSolid(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& color,
               int thickness) {
  std::vector<cv::Point> run;
  const auto flush = [&] {
    if (run.size() >= 2) cv::polylines(img, run, false, color, thickness, cv::LINE_AA, kShift);
    run.clear();
  };
  for (std::size_t i = 1; i < pts.size(); ++i) {
    cv::Point2d a = pts[i - 1], b = pts[i];
    if (!clipSegment(a, b, -kClipMargin, -kClipMargin, img.cols + kClipMargin,
                     img.rows + kClipMargin)) {
      flush();
      continue;
    }
    if (a != pts[i - 1] || run.empty()) {  // a new stretch: the first, or one entering here
      flush();
      run.push_back(fixedPoint(a));
    }
    run.push_back(fixedPoint(b));
    if (b != pts[i]) flush();  // the line leaves the image here
  }
  flush();
}

struct Dash {
  double on, off;
  double period() const { return on + off; }
};

// Dashes along the (already clipped) segment a-b, starting `phase` px into the pattern.
void drawDashes(cv::Mat& img, cv::Point2d a, cv::Point2d b, double phase, const Dash& dash,
                const cv::Scalar& color, int thickness) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  double s = 0.0;
  while (s < length) {
    const bool drawing = phase < dash.on;
    const double run = std::min(length - s, drawing ? dash.on - phase : dash.period() - phase);
    if (drawing) {
      drawSegment(img, a + (b - a) * (s / length), a + (b - a) * ((s + run) / length), color,
                  thickness);
    }
    s += run;
    phase = std::fmod(phase + run, dash.period());
  }
}

bool xMonotone(const std::vector<cv::Point2d>& points) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (points[i].x < points[i - 1].x) return false;
  }
  return true;
}

// M4 aggregation of a time series denser than the pixel grid: per pixel column (centred on
// integer x, as OpenCV rasterises) only the first, lowest, highest and last sample, in their
// original order. The drawn envelope is unchanged (every column still spans the same rows) but
// a 1e6-sample log costs ~4 segments per column.
std::vector<cv::Point2d> aggregateColumns(const std::vector<cv::Point2d>& points) {
  std::vector<cv::Point2d> out;
  std::size_t begin = 0;
  while (begin < points.size()) {
    const double column = std::floor(points[begin].x + 0.5);
    std::size_t end = begin, lo = begin, hi = begin;
    for (; end < points.size() && std::floor(points[end].x + 0.5) == column; ++end) {
      if (points[end].y < points[lo].y) lo = end;
      if (points[end].y > points[hi].y) hi = end;
    }
    std::size_t picks[4] = {begin, std::min(lo, hi), std::max(lo, hi), end - 1};
    for (int k = 0; k < 4; ++k) {
      if (k == 0 || picks[k] != picks[k - 1]) out.push_back(points[picks[k]]);
    }
    begin = end;
  }
  return out;
}

// Distance of p from the segment a-b: from the line between them, or from the nearer end when p
// lies beyond one (a spike that goes up and back down must not be cut to its base).
double offSegment(cv::Point2d p, cv::Point2d a, cv::Point2d b) {
  const cv::Point2d d = b - a;
  const double length2 = d.dot(d);
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(d) / length2, 0.0, 1.0) : 0.0;
  const cv::Point2d nearest = a + t * d;
  return std::hypot(p.x - nearest.x, p.y - nearest.y);
}

// Greedy simplification: one segment stands for a stretch of points as long as none of them is
// more than kMaxOffLinePx from it, which anti-aliasing cannot show. A smooth curve sampled
// every pixel then costs a few segments per wiggle instead of one per sample.
std::vector<cv::Point2d> mergeCollinear(const std::vector<cv::Point2d>& points) {
  if (points.size() < 3) return points;
  std::vector<cv::Point2d> kept = {points.front()};
  std::size_t anchor = 0;
  for (std::size_t end = 2; end < points.size(); ++end) {
    bool fits = end - anchor <= kMaxMergedPoints;
    for (std::size_t k = anchor + 1; fits && k < end; ++k) {
      fits = offSegment(points[k], points[anchor], points[end]) <= kMaxOffLinePx;
    }
    if (fits) continue;
    anchor = end - 1;
    kept.push_back(points[anchor]);
  }
  kept.push_back(points.back());
  return kept;
}

// Drops samples closer than kMinStepPx to the last kept one and merges nearly collinear ones:
// dense logs (1e5+ samples over a few hundred pixels) would otherwise cost one anti-aliased
// segment each, for no visible change.
std::vector<cv::Point2d> decimate(const std::vector<cv::Point2d>& raw, int width_px) {
  if (raw.size() < 3) return raw;
  const bool dense = raw.size() > 8 * static_cast<std::size_t>(width_px) && xMonotone(raw);
  const std::vector<cv::Point2d> points = dense ? aggregateColumns(raw) : raw;
  std::vector<cv::Point2d> kept = {points.front()};
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const cv::Point2d d = points[i] - kept.back();
    if (d.x * d.x + d.y * d.y >= kMinStepPx * kMinStepPx) kept.push_back(points[i]);
  }
  kept.push_back(points.back());
  return mergeCollinear(kept);
}

}  // namespace

cv::Size textSize(const std::string& text, const Font& font) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFontFace, font.scale, font.thickness, &baseline);
  return {size.width, size.height + baseline};
}

int digitHeight(const Font& font) {
  int baseline = 0;
  return cv::getTextSize("0", kFontFace, font.scale, font.thickness, &baseline).height;
}

void drawText(cv::Mat& img, const std::string& text, cv::Point2d anchor, const Font& font,
              const Color& color, HAlign h, VAlign v) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFontFace, font.scale, font.thickness, &baseline);
  double x = anchor.x;
  if (h == HAlign::kCenter) x -= size.width / 2.0;
  if (h == HAlign::kRight) x -= size.width;
  // putText's origin is the baseline; descenders hang below it by `baseline`.
  double y = anchor.y + size.height;
  if (v == VAlign::kCenter) y = anchor.y + (size.height - baseline) / 2.0;
  if (v == VAlign::kBottom) y = anchor.y - baseline;
  cv::putText(img, text,
              cv::Point(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))),
              kFontFace, font.scale, bgr(color), font.thickness, cv::LINE_AA);
}

void drawVerticalText(cv::Mat& img, const std::string& text, cv::Point2d center, const Font& font,
                      const Color& color) {
  const cv::Size size = textSize(text, font);
  cv::Mat horizontal(size.height + 4, size.width + 4, img.type(), cv::Scalar::all(255));
  drawText(horizontal, text, {2.0, 2.0}, font, color, HAlign::kLeft, VAlign::kTop);
  cv::Mat vertical;
  cv::rotate(horizontal, vertical, cv::ROTATE_90_COUNTERCLOCKWISE);
  cv::Rect target(static_cast<int>(std::lround(center.x - vertical.cols / 2.0)),
                  static_cast<int>(std::lround(center.y - vertical.rows / 2.0)), vertical.cols,
                  vertical.rows);
  const cv::Rect visible = target & cv::Rect(0, 0, img.cols, img.rows);
  if (visible.empty()) return;
  // Darkest-wins blending keeps whatever is already drawn under the white text background.
  cv::Mat dst = img(visible);
  cv::Mat src = vertical(visible - target.tl());
  cv::min(dst, src, dst);
}

void drawPolyline(cv::Mat& img, const std::vector<cv::Point2d>& points, const Color& color,
                  double width, bool dashed) {
  const std::vector<cv::Point2d> pts = decimate(points, img.cols);
  const int thickness = std::max(1, static_cast<int>(std::lround(width)));
  const cv::Scalar c = bgr(color);
  const double scale = std::max(1.0, width / 2.0);
  const Dash dash{kDashOn * scale, kDashOff * scale};
  double phase = 0.0;  // distance walked into the current on+off period
  if (!dashed) {
    drawSolid(img, pts, c, thickness);
    return;
  }
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const cv::Point2d a = pts[i - 1], b = pts[i];
    // Dash only the visible part, but keep the phase of the whole segment so the pattern
    // stays continuous however far outside the image the segment starts.
    cv::Point2d va = a, vb = b;
    if (clipSegment(va, vb, -kClipMargin, -kClipMargin, img.cols + kClipMargin,
                    img.rows + kClipMargin)) {
      const double start_phase =
          std::fmod(phase + std::hypot(va.x - a.x, va.y - a.y), dash.period());
      drawDashes(img, va, vb, start_phase, dash, c, thickness);
    }
    phase = std::fmod(phase + std::hypot(b.x - a.x, b.y - a.y), dash.period());
  }
}

void drawMarker(cv::Mat& img, cv::Point2d center, const MarkerStyle& style, const Color& color) {
  if (!(std::abs(center.x) < 1e6 && std::abs(center.y) < 1e6)) return;  // far outside the image
  const double r = std::max(1.0, style.size / 2.0);
  const cv::Scalar c = bgr(color);
  const cv::Point p = fixedPoint(center);
  const int ri = static_cast<int>(std::lround(r * kShiftScale));
  switch (style.shape) {
    case MarkerShape::kCircle:
      cv::circle(img, p, ri, c, cv::FILLED, cv::LINE_AA, kShift);
      break;
    case MarkerShape::kSquare:
      cv::rectangle(img, p - cv::Point(ri, ri), p + cv::Point(ri, ri), c, cv::FILLED, cv::LINE_AA,
                    kShift);
      break;
    case MarkerShape::kTriangle: {
      const std::vector<cv::Point> tri = {p + cv::Point(0, -ri), p + cv::Point(ri, ri * 3 / 4),
                                          p + cv::Point(-ri, ri * 3 / 4)};
      cv::fillConvexPoly(img, tri, c, cv::LINE_AA, kShift);
      break;
    }
    case MarkerShape::kCross:
      drawSegment(img, center + cv::Point2d(-r, -r), center + cv::Point2d(r, r), c, 2);
      drawSegment(img, center + cv::Point2d(-r, r), center + cv::Point2d(r, -r), c, 2);
      break;
  }
}

}  // namespace agtrack::plot_detail
