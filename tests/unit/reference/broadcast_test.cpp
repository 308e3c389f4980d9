#include "agtrack/reference/broadcast.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace agtrack {
namespace {

TEST(ReferenceLink, IdealLinkIsTheTruth) {
  const CircleReference circle({0, 0, 0}, 0.3, 0.2);
  const ReferenceLink link(circle, {});
  EXPECT_TRUE(link.ideal());
  EXPECT_EQ(link.received(3.21).x, circle.at(3.21).x);
  EXPECT_EQ(link.messageTime(3.21), 3.21);
}

TEST(ReferenceLink, HonoursRateAndLatency) {
  const CircleReference circle({0, 0, 0}, 0.3, 0.2);
  BroadcastOptions o;
  o.rate_hz = 10.0;
  o.latency_s = 0.05;
  o.extrapolate = false;
  const ReferenceLink link(circle, o);
  // At t = 1.23 the newest message that arrived was sent at 1.1 (1.2 arrives at 1.25).
  EXPECT_NEAR(link.messageTime(1.23), 1.1, 1e-12);
  EXPECT_NEAR(link.messageTime(1.25), 1.2, 1e-12);
  EXPECT_NEAR(link.received(1.23).x, circle.at(1.1).x, 1e-15);
  EXPECT_EQ(link.messageTime(0.01), 0.0);  // before the first arrival: the first message
  // Age is bounded by latency + one period.
  for (double t = 0.2; t < 5; t += 0.013) {
    const double age = t - link.messageTime(t);
    EXPECT_GE(age, 0.05 - 1e-9);
    EXPECT_LE(age, 0.15 + 1e-9);
  }
}

TEST(ReferenceLink, ExtrapolationRecoversAConstantTwistPathExactly) {
  const CircleReference circle({1, 2, 0.3}, 0.3, 0.2);
  BroadcastOptions o;
  o.rate_hz = 5.0;
  o.latency_s = 0.1;
  const ReferenceLink link(circle, o);
  const ReferenceSample r = link.received(2.37), truth = circle.at(2.37);
  EXPECT_NEAR(r.x, truth.x, 1e-12);
  EXPECT_NEAR(r.y, truth.y, 1e-12);
  EXPECT_NEAR(wrapAngle(r.theta - truth.theta), 0.0, 1e-12);
}

TEST(ReferenceLink, RejectsNegativeSettings) {
  const LineReference line({0, 0, 0}, 1.0);
  BroadcastOptions o;
  o.latency_s = -1;
  EXPECT_THROW(ReferenceLink(line, o), std::invalid_argument);
}

}  // namespace
}  // namespace agtrack
