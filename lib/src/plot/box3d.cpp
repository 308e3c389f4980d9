#include "box3d.hpp"

#include <algorithm>
#include <cmath>

#include "agtrack/plot/ticks.hpp"
#include "sample.hpp"

namespace agtrack::plot_detail {
namespace {

constexpr int kMaxTicks3d = 6;
// Automatic z scale: the box is this tall relative to its larger horizontal side.
constexpr double kAutoZHeight = 0.4;

void extend(std::pair<double, double>& range, double v) {
  range.first = std::min(range.first, v);
  range.second = std::max(range.second, v);
}

}  // namespace

Eigen::Vector2d Box3d::project(double x, double y, double z) const {
  return obliqueProject(x, y, (z - lo[2]) * z_scale, azimuth, elevation);
}

Box3d computeBox(const Axes& axes) {
  Box3d box;
  const View3d view = axes.view3d().value_or(View3d{});
  box.azimuth = view.azimuth_rad;
  box.elevation = view.elevation_rad;
  std::array<std::pair<double, double>, 3> ranges;
  ranges.fill(dataRange({}));
  for (const Series& s : axes.series()) {
    if (s.kind != Series::Kind::kLine && s.kind != Series::Kind::kScatter) continue;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      // Only samples that are drawn count, as in the 2-D panels.
      if (!drawnSample(s, i, false)) continue;
      extend(ranges[0], s.x[i]);
      extend(ranges[1], s.y[i]);
      if (!s.z.empty()) extend(ranges[2], s.z[i]);
    }
  }
  if (!(ranges[2].first <= ranges[2].second)) ranges[2] = {0.0, 0.0};
  for (int axis = 0; axis < 3; ++axis) {
    // Zero padding, then snap outwards to the tick grid so box edges coincide with ticks.
    const auto [lo, hi] = axisRange(ranges[axis].first, ranges[axis].second, 0.0);
    const double step = niceStep(lo, hi, kMaxTicks3d);
    box.step[axis] = step;
    box.lo[axis] = std::floor(lo / step + 1e-9) * step;
    box.hi[axis] = std::ceil(hi / step - 1e-9) * step;
    const long long n = std::llround((box.hi[axis] - box.lo[axis]) / step);
    const double k0 = std::round(box.lo[axis] / step);
    for (long long k = 0; k <= n; ++k) box.ticks[axis].push_back((k0 + k) * step);
  }
  const double horizontal = std::max(box.hi[0] - box.lo[0], box.hi[1] - box.lo[1]);
  const double vertical = box.hi[2] - box.lo[2];
  box.z_scale = view.z_scale > 0.0 ? view.z_scale : kAutoZHeight * horizontal / vertical;
  return box;
}

}  // namespace agtrack::plot_detail
