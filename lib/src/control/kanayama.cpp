#include "agtrack/control/kanayama.hpp"

#include <cmath>

namespace agtrack {

Twist2 KanayamaController::compute(const ControlContext& context, ControlDiagnostics& diagnostics) {
  const Pose2& p = context.pose;
  const ReferenceSample& r = context.reference;
  const double c = std::cos(p(2)), s = std::sin(p(2));
  const double dx = r.x - p(0), dy = r.y - p(1);
  const double ex = c * dx + s * dy, ey = -s * dx + c * dy;
  const double eth = wrapAngle(r.theta - p(2));
  const Twist2 u{r.v * std::cos(eth) + gains_.kx * ex,
                 r.w + r.v * (gains_.ky * ey + gains_.ktheta * std::sin(eth))};
  diagnostics.u_feedback = u;
  return u;
}

}  // namespace agtrack
