#include "agtrack/mpc/preview.hpp"

#include "agtrack/model/unicycle.hpp"

namespace agtrack {

void previewConstantTwist(const ReferenceSample& now, double dt, int n,
                          std::vector<ReferenceSample>& out) {
  if (static_cast<int>(out.size()) != n) out.resize(static_cast<size_t>(n));
  const Pose2 start = now.pose();
  const Twist2 twist = now.twist();
  for (int j = 0; j < n; ++j) {
    // One exact arc from the start per sample: no accumulation of rounding over the horizon.
    const double tau = (j + 1) * dt;
    const Pose2 p = unicycleStep(start, twist, tau, Integration::kExactArc);
    ReferenceSample& s = out[static_cast<size_t>(j)];
    s = now;
    s.t = now.t + tau;
    s.x = p(0);
    s.y = p(1);
    s.theta = p(2);
  }
}

}  // namespace agtrack
