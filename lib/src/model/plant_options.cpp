#include "agtrack/model/plant_options.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace agtrack {

namespace {

void requireFinite(double x, const char* name) {
  if (!std::isfinite(x))
    throw std::invalid_argument(std::string("robot.") + name + " must be finite");
}

}  // namespace

void PlantOptions::validate() const {
  for (int i = 0; i < 3; ++i) requireFinite(initial_pose(i), "x0/y0/theta0_deg");
  if (!(v_max > 0) || !(w_max > 0)) {
    throw std::invalid_argument("robot.v_max and robot.w_max must be > 0");
  }
  if (delay_s < 0 || lag_tau_s < 0) {
    throw std::invalid_argument("robot.delay_s and robot.lag_tau_s must be >= 0");
  }
  if (xy_std_m_per_sqrt_s < 0 || phi_std_rad_per_sqrt_s < 0) {
    throw std::invalid_argument("robot noise standard deviations must be >= 0");
  }
}

}  // namespace agtrack
