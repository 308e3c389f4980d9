#pragma once
// Kanayama's tracking law (Kanayama et al., ICRA 1990): the classic baseline.

#include "agtrack/control/controller.hpp"

namespace agtrack {

struct KanayamaGains {
  double kx = 2.0;      ///< [1/s]
  double ky = 60.0;     ///< [1/m^2]
  double ktheta = 6.0;  ///< [1/m]
};

/// v = v_r cos(e_th) + kx e_x,  w = w_r + v_r (ky e_y + kth sin(e_th)), with the error of the
/// reference seen from the robot frame (e_x ahead, e_y to the left, e_th = theta_r - theta).
class KanayamaController final : public Controller {
 public:
  explicit KanayamaController(const KanayamaGains& gains) : gains_(gains) {}
  Twist2 compute(const ControlContext& context, ControlDiagnostics& diagnostics) override;
  std::string name() const override { return "kanayama"; }

 private:
  KanayamaGains gains_;
};

}  // namespace agtrack
