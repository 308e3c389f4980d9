#pragma once
// Parallel (orthographic) view projection for 3-D plots such as a UAV flying above the ground
// path of a UGV. Parallel rather than perspective so that distances stay comparable across the
// figure and the floor grid stays a grid.

#include <Eigen/Core>
#include <string>

namespace agtrack {

/// Projects (x, y, z) to 2-D figure coordinates (right, up) for a viewer at `azimuth_rad`
/// around the z axis (measured from +x towards +y, like matplotlib's azim) looking down at
/// `elevation_rad` above the x-y plane. azimuth -pi/2 with elevation pi/2 is the plain top view
/// (x right, y up); elevation 0 shows z pointing straight up. Lengths along the screen axes are
/// preserved exactly, so equal-aspect axes keep metric proportions.
Eigen::Vector2d obliqueProject(double x, double y, double z, double azimuth_rad,
                               double elevation_rad);

/// Options of a 3-D view (see Axes::set3dView).
struct View3d {
  double azimuth_rad = -1.0471975511965976;   ///< -60 deg, matplotlib's default azimuth
  double elevation_rad = 0.5235987755982988;  ///< 30 deg
  /// Factor applied to z before projecting, so low altitudes over a long ground path stay
  /// visible. 0 picks it automatically: the z extent is drawn as 40 % of the larger horizontal
  /// extent. Tick labels always show true z values.
  double z_scale = 0.0;
  std::string x_label = "x [m]";
  std::string y_label = "y [m]";
  std::string z_label = "z [m]";
};

}  // namespace agtrack
