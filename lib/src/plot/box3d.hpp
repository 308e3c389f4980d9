#pragma once
// Private: the axis box of a 3-D panel and the projection of data into it.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "agtrack/plot/axes.hpp"

namespace agtrack::plot_detail {

struct Box3d {
  std::array<double, 3> lo{0, 0, 0}, hi{1, 1, 1};
  std::array<std::vector<double>, 3> ticks;
  std::array<double, 3> step{0.2, 0.2, 0.2};
  double z_scale = 1.0;
  double azimuth = 0.0, elevation = 0.0;

  /// Figure-plane coordinates of a data point (z scaled about the floor).
  Eigen::Vector2d project(double x, double y, double z) const;
  /// Value of series `s` sample `i` on axis 2, or the floor for 2-D series.
  double zOf(const Series& s, std::size_t i) const { return s.z.empty() ? lo[2] : s.z[i]; }
};

/// Box snapped outwards to nice ticks around all finite 3-D samples of `axes`.
Box3d computeBox(const Axes& axes);

}  // namespace agtrack::plot_detail
