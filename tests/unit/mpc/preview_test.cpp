#include "agtrack/mpc/preview.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace agtrack {
namespace {

TEST(PreviewConstantTwist, MatchesCircleReferenceExactly) {
  const CircleReference circle(Pose2(0.4, 0.1, 0.7), 0.3, 0.3);
  std::vector<ReferenceSample> predicted, truth;
  previewConstantTwist(circle.at(2.5), 0.05, 40, predicted);
  circle.preview(2.5, 0.05, 40, truth);
  ASSERT_EQ(predicted.size(), 40u);
  for (size_t j = 0; j < truth.size(); ++j) {
    EXPECT_NEAR(predicted[j].t, truth[j].t, 1e-12);
    EXPECT_LT((predicted[j].pose() - truth[j].pose()).norm(), 1e-9) << "sample " << j;
    EXPECT_TRUE(predicted[j].twist().isApprox(truth[j].twist(), 1e-12));
  }
}

TEST(PreviewConstantTwist, StraightLineWhenTurnRateIsZero) {
  ReferenceSample now;
  now.t = 1.0;
  now.theta = 0.5;
  now.v = 2.0;
  std::vector<ReferenceSample> out(3);
  const ReferenceSample* data = out.data();
  previewConstantTwist(now, 0.1, 3, out);
  EXPECT_EQ(out.data(), data);  // reused buffer: no reallocation
  EXPECT_NEAR(out[2].x, 0.6 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(out[2].y, 0.6 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(out[2].theta, 0.5, 1e-12);
  EXPECT_NEAR(out[2].t, 1.3, 1e-12);
}

}  // namespace
}  // namespace agtrack
