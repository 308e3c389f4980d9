#pragma once
// Where a disturbance enters the robot's motion (shared by the plant and the controller's
// belief about it).

namespace agtrack {

enum class DisturbanceChannel {
  kVelocity,    ///< applied (v, w) = u + B_u d (wheel slip, terrain)
  kErrorState,  ///< paper eq. 7: e and theta_e each change by d (the pose is moved)
};

}  // namespace agtrack
