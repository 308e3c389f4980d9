#include "agtrack/reference/broadcast.hpp"

#include <cmath>
#include <stdexcept>

#include "agtrack/model/unicycle.hpp"

namespace agtrack {

ReferenceSample extrapolateConstantTwist(const ReferenceSample& s, double dt) {
  const Pose2 p = unicycleStep(s.pose(), s.twist(), dt, Integration::kExactArc);
  ReferenceSample out = s;
  out.t = s.t + dt;
  out.x = p(0);
  out.y = p(1);
  out.theta = wrapAngle(p(2));
  return out;
}

ReferenceLink::ReferenceLink(const Reference& truth, const BroadcastOptions& options)
    : truth_(truth), options_(options) {
  if (options_.rate_hz < 0 || options_.latency_s < 0) {
    throw std::invalid_argument("reference.broadcast_rate_hz and broadcast_latency_s must be >= 0");
  }
}

double ReferenceLink::messageTime(double t) const {
  const double arrived = t - options_.latency_s;
  if (arrived <= 0.0) return 0.0;
  if (options_.rate_hz <= 0.0) return arrived;
  // Small epsilon: a message sent exactly at the current instant counts as sent.
  return std::floor(arrived * options_.rate_hz + 1e-9) / options_.rate_hz;
}

ReferenceSample ReferenceLink::received(double t) const {
  if (ideal()) return truth_.at(t);
  const double ts = messageTime(t);
  const ReferenceSample msg = truth_.at(ts);
  return options_.extrapolate ? extrapolateConstantTwist(msg, t - ts) : msg;
}

}  // namespace agtrack
