#include "agtrack/plot/projection.hpp"

#include <cmath>

namespace agtrack {

Eigen::Vector2d obliqueProject(double x, double y, double z, double azimuth_rad,
                               double elevation_rad) {
  // Screen axes are orthonormal: right lies in the ground plane perpendicular to the viewing
  // azimuth; up is tilted back by the elevation.
  const double ca = std::cos(azimuth_rad), sa = std::sin(azimuth_rad);
  const double ce = std::cos(elevation_rad), se = std::sin(elevation_rad);
  const Eigen::Vector3d p(x, y, z);
  const Eigen::Vector3d right(-sa, ca, 0.0);
  const Eigen::Vector3d up(-ca * se, -sa * se, ce);
  return {p.dot(right), p.dot(up)};
}

}  // namespace agtrack
