#include "agtrack/reference/reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "agtrack/model/unicycle.hpp"

namespace agtrack {
namespace {

// Checks eq. 2 on a reference: finite differences of the positions equal v (cos, sin) theta, and
// of the heading equal w. Returns the worst residual.
double eq2Residual(const Reference& ref, double t_end) {
  double worst = 0.0;
  const double h = 1e-5;
  for (double t = 0.01; t < t_end; t += 0.173) {
    const ReferenceSample s = ref.at(t), p = ref.at(t + h), m = ref.at(t - h);
    const double dx = (p.x - m.x) / (2 * h), dy = (p.y - m.y) / (2 * h);
    const double dth = wrapAngle(p.theta - m.theta) / (2 * h);
    worst = std::max(worst, std::abs(dx - s.v * std::cos(s.theta)));
    worst = std::max(worst, std::abs(dy - s.v * std::sin(s.theta)));
    worst = std::max(worst, std::abs(dth - s.w));
  }
  return worst;
}

TEST(Reference, EveryGeneratorSatisfiesEquation2) {
  const CircleReference circle({0, 0, 0}, 0.08, 0.1);
  const LineReference line({1, 2, 0.5}, 0.3);
  const LemniscateReference lemniscate({0, 0}, 1.0, 40.0, 0.3);
  const SCurveReference s_curve({0, 0, 0.2}, 0.3, 0.1, 20.0, 0.5, 4.0);
  EXPECT_LT(eq2Residual(circle, 60), 1e-6);
  EXPECT_LT(eq2Residual(line, 60), 1e-6);
  EXPECT_LT(eq2Residual(lemniscate, 60), 1e-5);
  EXPECT_LT(eq2Residual(s_curve, 60), 1e-5);
}

TEST(Reference, CircleHasRadiusVOverW) {
  const CircleReference circle({0, 0, 0}, 0.08, 0.1);
  for (double t = 0; t < 70; t += 1.3) {
    const ReferenceSample s = circle.at(t);
    EXPECT_NEAR(std::hypot(s.x, s.y - 0.8), 0.8, 1e-12);
  }
  const ReferenceSample s0 = circle.at(0.0);
  EXPECT_DOUBLE_EQ(s0.x, 0.0);
  EXPECT_DOUBLE_EQ(s0.y, 0.0);
}

TEST(Reference, IntegratingTheTwistReproducesTheCircle) {
  const CircleReference circle({0.5, -0.2, 1.0}, 0.3, -0.4);
  Pose2 x = circle.at(0).pose();
  for (int k = 0; k < 1000; ++k) {
    x = unicycleStep(x, circle.at(k * 0.01).twist(), 0.01, Integration::kExactArc);
  }
  const ReferenceSample s = circle.at(10.0);
  EXPECT_NEAR(x(0), s.x, 1e-9);
  EXPECT_NEAR(x(1), s.y, 1e-9);
  EXPECT_NEAR(wrapAngle(x(2) - s.theta), 0.0, 1e-9);
}

TEST(Reference, LemniscateCrossesItsCentreAndHasPositiveSpeed) {
  const LemniscateReference lemniscate({1, 2}, 1.5, 30.0, 0.0);
  const ReferenceSample s = lemniscate.at(15.0);  // half period: back at the centre
  EXPECT_NEAR(s.x, 1.0, 1e-9);
  EXPECT_NEAR(s.y, 2.0, 1e-9);
  for (double t = 0; t < 30; t += 0.1) EXPECT_GT(lemniscate.at(t).v, 0.0);
}

TEST(Reference, SCurveSpeedVariesAroundItsMean) {
  const SCurveReference s_curve({0, 0, 0}, 0.3, 0.1, 20.0, 0.0, 4.0);  // flat: speed = ds/dt
  EXPECT_NEAR(s_curve.at(5.0).v, 0.4, 1e-12);
  EXPECT_NEAR(s_curve.at(15.0).v, 0.2, 1e-12);
}

TEST(Reference, PreviewSamplesTheFutureAndReusesTheBuffer) {
  const LineReference line({0, 0, 0}, 1.0);
  std::vector<ReferenceSample> buffer;
  line.preview(2.0, 0.1, 5, buffer);
  ASSERT_EQ(buffer.size(), 5u);
  EXPECT_NEAR(buffer[0].t, 2.1, 1e-12);
  EXPECT_NEAR(buffer[4].x, 2.5, 1e-12);
  const auto* data = buffer.data();
  line.preview(3.0, 0.1, 5, buffer);
  EXPECT_EQ(buffer.data(), data);
}

}  // namespace
}  // namespace agtrack
