// 3-D box of a panel: floor grid, the two back panes with their grids, a vertical z axis and
// tick/axis labels along the front edges, matplotlib-style.

#include <algorithm>
#include <cmath>

#include "agtrack/plot/ticks.hpp"
#include "box3d.hpp"
#include "canvas.hpp"
#include "panel.hpp"

namespace agtrack::plot_detail {
namespace {

constexpr Color kGridColor{222, 222, 222};
constexpr Color kEdgeColor{120, 120, 120};
constexpr Color kTextColor{40, 40, 40};
constexpr double kLabelGap = 6.0;  // px between an edge, its tick labels and its title

struct BoxView {
  const Box3d& box;
  const PanelGeometry& g;
  // Image (not plot-area) pixel of a data point.
  cv::Point2d px(double x, double y, double z) const {
    const Eigen::Vector2d q = box.project(x, y, z);
    return g.toPixel(q.x(), q.y()) + cv::Point2d(g.plot.x, g.plot.y);
  }
  void line(cv::Mat& img, const std::array<double, 3>& a, const std::array<double, 3>& b,
            const Color& c) const {
    drawPolyline(img, {px(a[0], a[1], a[2]), px(b[0], b[1], b[2])}, c, 1.0, false);
  }
};

// Tick labels of different axes meet at the box corners; the first one placed wins and later
// overlapping ones are dropped rather than drawn over each other.
class LabelPlacer {
 public:
  explicit LabelPlacer(cv::Mat& img) : img_(img) {}
  void place(const std::string& text, cv::Point2d center, const Font& font) {
    const cv::Size s = textSize(text, font);
    const cv::Rect2d r(center.x - s.width / 2.0 - 2, center.y - s.height / 2.0 - 1, s.width + 4,
                       s.height + 2);
    for (const auto& other : placed_) {
      if ((r & other).area() > 0) return;
    }
    placed_.push_back(r);
    drawText(img_, text, center, font, kTextColor, HAlign::kCenter, VAlign::kCenter);
  }

 private:
  cv::Mat& img_;
  std::vector<cv::Rect2d> placed_;
};

cv::Point2d unit(cv::Point2d v) {
  const double n = std::hypot(v.x, v.y);
  return n > 0 ? v / n : cv::Point2d(0, 1);
}

// Half the extent of a text box along the unit direction u.
double halfExtent(cv::Size s, cv::Point2d u) {
  return 0.5 * (std::abs(u.x) * s.width + std::abs(u.y) * s.height);
}

// Tick labels and the axis title along the floor edge of `axis` (0 = x, 1 = y) at the fixed
// coordinate `other` of the other horizontal axis, pushed outwards from the floor centre.
void labelFloorEdge(const BoxView& v, LabelPlacer& placer, int axis, double other,
                    const std::string& title) {
  const Box3d& b = v.box;
  const double z = b.lo[2];
  auto at = [&](double t) { return axis == 0 ? v.px(t, other, z) : v.px(other, t, z); };
  const cv::Point2d center = v.px(0.5 * (b.lo[0] + b.hi[0]), 0.5 * (b.lo[1] + b.hi[1]), z);
  const double mid = 0.5 * (b.lo[axis] + b.hi[axis]);
  const cv::Point2d out = unit(at(mid) - center);
  double widest = 0.0;
  for (const double t : b.ticks[axis]) {
    const std::string label = formatTick(t, b.step[axis]);
    const double half = halfExtent(textSize(label, kTickFont), out);
    widest = std::max(widest, 2.0 * half);
    placer.place(label, at(t) + out * (kLabelGap + half), kTickFont);
  }
  const double title_half = halfExtent(textSize(title, kLabelFont), out);
  placer.place(title, at(mid) + out * (2.0 * kLabelGap + widest + title_half), kLabelFont);
}

// Horizontal coordinates of the back (far from the viewer) and front sides of the box.
struct Sides {
  double xb, xf, yb, yf;
};

Sides sidesFor(const Box3d& b) {
  // The viewer sits towards (cos az, sin az); the back corner is the one farthest from it.
  const double ca = std::cos(b.azimuth), sa = std::sin(b.azimuth);
  return {ca > 0 ? b.lo[0] : b.hi[0], ca > 0 ? b.hi[0] : b.lo[0], sa > 0 ? b.lo[1] : b.hi[1],
          sa > 0 ? b.hi[1] : b.lo[1]};
}

// Floor grid, grids on the two back panes, and the floor outline.
void drawPanes(const BoxView& v, const Sides& s, cv::Mat& img) {
  const Box3d& b = v.box;
  const double z0 = b.lo[2], z1 = b.hi[2];
  for (const double x : b.ticks[0]) {
    v.line(img, {x, b.lo[1], z0}, {x, b.hi[1], z0}, kGridColor);
    v.line(img, {x, s.yb, z0}, {x, s.yb, z1}, kGridColor);
  }
  for (const double y : b.ticks[1]) {
    v.line(img, {b.lo[0], y, z0}, {b.hi[0], y, z0}, kGridColor);
    v.line(img, {s.xb, y, z0}, {s.xb, y, z1}, kGridColor);
  }
  for (const double z : b.ticks[2]) {
    v.line(img, {b.lo[0], s.yb, z}, {b.hi[0], s.yb, z}, kGridColor);
    v.line(img, {s.xb, b.lo[1], z}, {s.xb, b.hi[1], z}, kGridColor);
  }
  v.line(img, {b.lo[0], b.lo[1], z0}, {b.hi[0], b.lo[1], z0}, kEdgeColor);
  v.line(img, {b.lo[0], b.hi[1], z0}, {b.hi[0], b.hi[1], z0}, kEdgeColor);
  v.line(img, {b.lo[0], b.lo[1], z0}, {b.lo[0], b.hi[1], z0}, kEdgeColor);
  v.line(img, {b.hi[0], b.lo[1], z0}, {b.hi[0], b.hi[1], z0}, kEdgeColor);
}

// The z axis stands on the side corner that is leftmost on screen, labels to its left, so it
// never runs through the middle of the data.
void drawZAxis(const BoxView& v, const Sides& s, const std::string& title, LabelPlacer& placer,
               cv::Mat& img) {
  const Box3d& b = v.box;
  const double z0 = b.lo[2], z1 = b.hi[2];
  const double xs = v.px(s.xb, s.yf, z0).x < v.px(s.xf, s.yb, z0).x ? s.xb : s.xf;
  const double ys = xs == s.xb ? s.yf : s.yb;
  v.line(img, {xs, ys, z0}, {xs, ys, z1}, kEdgeColor);
  int widest = 0;
  for (const double z : b.ticks[2]) {
    const cv::Point2d p = v.px(xs, ys, z);
    drawPolyline(img, {p, p + cv::Point2d(-kTickLength, 0)}, kEdgeColor, 1.0, false);
    const std::string label = formatTick(z, b.step[2]);
    const int w = textSize(label, kTickFont).width;
    widest = std::max(widest, w);
    placer.place(label, p + cv::Point2d(-kTickLength - kLabelGap - w / 2.0, 0), kTickFont);
  }
  const double title_h = textSize(title, kLabelFont).height;
  const cv::Point2d mid = v.px(xs, ys, 0.5 * (z0 + z1));
  drawVerticalText(img, title,
                   mid + cv::Point2d(-kTickLength - 2 * kLabelGap - widest - title_h / 2.0, 0),
                   kLabelFont, kTextColor);
}

}  // namespace

void draw3dBox(const Axes& axes, const PanelGeometry& g, cv::Mat& img) {
  const Box3d b = computeBox(axes);
  const BoxView v{b, g};
  const View3d view = axes.view3d().value_or(View3d{});
  const Sides s = sidesFor(b);
  drawPanes(v, s, img);
  // z labels first: where labels of two axes meet at a corner, the altitude label is kept.
  LabelPlacer placer(img);
  drawZAxis(v, s, view.z_label, placer, img);
  labelFloorEdge(v, placer, 0, s.yf, view.x_label);
  labelFloorEdge(v, placer, 1, s.xf, view.y_label);
}

}  // namespace agtrack::plot_detail
