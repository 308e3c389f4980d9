#include "agtrack/control/kanayama.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace agtrack {
namespace {

ControlContext contextAt(const Pose2& pose, const ReferenceSample& reference) {
  ControlContext c;
  c.pose = pose;
  c.reference = reference;
  return c;
}

ReferenceSample sample(double x, double y, double theta, double v, double w) {
  ReferenceSample r;
  r.x = x;
  r.y = y;
  r.theta = theta;
  r.v = v;
  r.w = w;
  return r;
}

TEST(KanayamaController, ZeroErrorGivesTheFeedforward) {
  KanayamaController k(KanayamaGains{});
  ControlDiagnostics d;
  const Twist2 u =
      k.compute(contextAt(Pose2(1.0, -2.0, 0.7), sample(1.0, -2.0, 0.7, 0.3, -0.2)), d);
  EXPECT_EQ(u, Twist2(0.3, -0.2));
  EXPECT_EQ(d.u_feedback, u);
}

TEST(KanayamaController, ErrorIsTakenInTheRobotFrame) {
  // Robot at (1, 2) facing +y: a reference 0.1 m further along +y is 0.1 m ahead (e_x), one
  // 0.1 m towards -x is 0.1 m to its left (e_y).
  const KanayamaGains g{2.0, 60.0, 6.0};
  KanayamaController k(g);
  ControlDiagnostics d;
  const Pose2 robot(1.0, 2.0, kPi / 2);
  const Twist2 ahead = k.compute(contextAt(robot, sample(1.0, 2.1, kPi / 2, 0.4, 0.1)), d);
  EXPECT_NEAR(ahead(0), 0.4 + 2.0 * 0.1, 1e-12);  // v_r + kx e_x
  EXPECT_NEAR(ahead(1), 0.1, 1e-12);
  const Twist2 left = k.compute(contextAt(robot, sample(0.9, 2.0, kPi / 2, 0.4, 0.1)), d);
  EXPECT_NEAR(left(0), 0.4, 1e-12);
  EXPECT_NEAR(left(1), 0.1 + 0.4 * 60.0 * 0.1, 1e-12);  // w_r + v_r ky e_y: turns left
}

TEST(KanayamaController, HeadingErrorIsWrappedAndEntersThroughItsSineAndCosine) {
  // theta_r - theta = -3 - 3 = -6 rad, i.e. 2 pi - 6 = 0.2832 rad after wrapping.
  const KanayamaGains g{1.5, 40.0, 5.0};
  KanayamaController k(g);
  ControlDiagnostics d;
  const Twist2 u = k.compute(contextAt(Pose2(0.0, 0.0, 3.0), sample(0.0, 0.0, -3.0, 0.5, 0.2)), d);
  const double e = 2 * kPi - 6.0;
  EXPECT_NEAR(u(0), 0.5 * std::cos(e), 1e-12);
  EXPECT_NEAR(u(1), 0.2 + 0.5 * 5.0 * std::sin(e), 1e-12);
  EXPECT_GT(u(1), 0.2);  // turns towards the reference heading, the short way round
}

TEST(KanayamaController, AllTermsTogetherMatchTheHandComputedLaw) {
  // Robot at the origin facing 30 deg; reference at (0.2, 0.1), heading 45 deg.
  KanayamaController k(KanayamaGains{});  // kx 2, ky 60, ktheta 6
  ControlDiagnostics d;
  const double th = kPi / 6;
  const Twist2 u = k.compute(contextAt(Pose2(0, 0, th), sample(0.2, 0.1, kPi / 4, 0.3, 0.05)), d);
  // e_x = 0.2 cos 30 + 0.1 sin 30 = 0.223205, e_y = -0.2 sin 30 + 0.1 cos 30 = -0.013397,
  // e_th = 15 deg = 0.261799 rad.
  EXPECT_NEAR(u(0), 0.3 * std::cos(kPi / 12) + 2.0 * 0.2232050808, 1e-9);
  EXPECT_NEAR(u(1), 0.05 + 0.3 * (60.0 * -0.0133974596 + 6.0 * std::sin(kPi / 12)), 1e-9);
  EXPECT_NEAR(u(0), 0.7361879, 1e-6);
  EXPECT_NEAR(u(1), 0.2747200, 1e-6);
}

}  // namespace
}  // namespace agtrack
