#pragma once
// What the AMR receives of the UAV's state: broadcast at a finite rate with latency (sec. 2.1:
// the UAV transfers its trajectory to the AMR).

#include "agtrack/reference/reference.hpp"

namespace agtrack {

/// Predicts a reference state `dt` seconds ahead with eq. 2 at constant (v, w) (exact arc).
ReferenceSample extrapolateConstantTwist(const ReferenceSample& s, double dt);

struct BroadcastOptions {
  double rate_hz = 0.0;     ///< messages per second; 0 = the AMR sees the reference every step
  double latency_s = 0.0;   ///< age of a message when it arrives [s]
  bool extrapolate = true;  ///< predict the received state forward to the current time (eq. 2)
};

/// The reference as received: at time t the AMR holds the newest message that has arrived, i.e.
/// the state sent at t_s = floor((t - latency) rate) / rate, optionally extrapolated to t.
class ReferenceLink {
 public:
  ReferenceLink(const Reference& truth, const BroadcastOptions& options);
  /// Time stamp of the newest message available at t (t itself when the link is ideal);
  /// before the first message arrives, the first message (t_s = 0).
  double messageTime(double t) const;
  ReferenceSample received(double t) const;
  bool ideal() const { return options_.rate_hz <= 0.0 && options_.latency_s <= 0.0; }

 private:
  const Reference& truth_;
  BroadcastOptions options_;
};

}  // namespace agtrack
