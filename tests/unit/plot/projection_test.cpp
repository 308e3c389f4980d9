#include "agtrack/plot/projection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "agtrack/model/types.hpp"
#include "agtrack/plot/figure.hpp"
#include "unit/plot/plot_test_util.hpp"

namespace agtrack {
namespace {

TEST(PlotProjection, TopViewIsThePlainXyPlane) {
  const Eigen::Vector2d p = obliqueProject(3.0, -2.0, 7.0, -kPi / 2, kPi / 2);
  EXPECT_NEAR(p.x(), 3.0, 1e-12);
  EXPECT_NEAR(p.y(), -2.0, 1e-12);  // altitude does not show from straight above
}

TEST(PlotProjection, ZeroElevationShowsAltitudeStraightUp) {
  const Eigen::Vector2d p = obliqueProject(3.0, -2.0, 7.0, -kPi / 2, 0.0);
  EXPECT_NEAR(p.x(), 3.0, 1e-12);
  EXPECT_NEAR(p.y(), 7.0, 1e-12);
  const Eigen::Vector2d up = obliqueProject(0, 0, 1, 0.7, 0.4);
  EXPECT_NEAR(up.x(), 0.0, 1e-12);
  EXPECT_NEAR(up.y(), std::cos(0.4), 1e-12);
}

TEST(PlotProjection, IsLinearAndNeverStretchesLengths) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-10, 10), ang(-kPi, kPi), el(0, kPi / 2);
  for (int trial = 0; trial < 200; ++trial) {
    const double az = ang(rng), e = el(rng);
    const Eigen::Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    const Eigen::Vector2d pa = obliqueProject(a.x(), a.y(), a.z(), az, e);
    const Eigen::Vector2d pb = obliqueProject(b.x(), b.y(), b.z(), az, e);
    const Eigen::Vector3d s = a + 2.0 * b;
    const Eigen::Vector2d ps = obliqueProject(s.x(), s.y(), s.z(), az, e);
    EXPECT_LT((ps - (pa + 2.0 * pb)).norm(), 1e-9);
    EXPECT_LE(pa.norm(), a.norm() + 1e-9);  // orthographic: a projection, never a stretch
    // The horizontal direction perpendicular to the view keeps its full length.
    const Eigen::Vector2d side = obliqueProject(-std::sin(az), std::cos(az), 0.0, az, e);
    EXPECT_NEAR(side.norm(), 1.0, 1e-12);
  }
}

TEST(PlotProjection, ThreeDPanelDrawsBothPathsInsideThePanel) {
  Figure figure(1, 2, 1400, 600);
  Axes& axes = figure.axes(0, 0);
  axes.setTitle("UAV above the ground path");
  axes.set3dView(View3d{});
  std::vector<double> x, y, z, ground;
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.05 * i;
    x.push_back(std::cos(t) * 5);
    y.push_back(std::sin(t) * 3);
    z.push_back(2.0 + 0.5 * t);
  }
  const Color uav{230, 0, 0}, ugv{0, 0, 230};
  axes.addLine(x, y, {ugv, 2.0, false});  // unlabelled: no legend samples
  axes.addLine3d(x, y, z, {uav, 2.0, false});
  const auto path = plot_test::freshDir() / "uav.png";
  figure.savePng(path.string());
  const cv::Mat img = cv::imread(path.string());
  ASSERT_FALSE(img.empty());
  const cv::Mat uav_mask = plot_test::colorMask(img, uav),
                ugv_mask = plot_test::colorMask(img, ugv);
  EXPECT_GT(cv::countNonZero(uav_mask), 500);
  EXPECT_GT(cv::countNonZero(ugv_mask), 500);
  const cv::Rect left_half(0, 0, 700, 600);
  EXPECT_EQ(cv::countNonZero(uav_mask(left_half)), cv::countNonZero(uav_mask));
  // The flight is drawn above its ground path: its pixels sit higher on average.
  const double uav_row = cv::moments(uav_mask, true).m01 / cv::moments(uav_mask, true).m00;
  const double ugv_row = cv::moments(ugv_mask, true).m01 / cv::moments(ugv_mask, true).m00;
  EXPECT_LT(uav_row, ugv_row - 20.0);
}

TEST(PlotProjection, ThreeDPanelsWithDegenerateDataStillDrawTheirBox) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  Figure figure(1, 3, 1200, 400);
  for (int c = 0; c < 3; ++c) figure.axes(0, c).set3dView(View3d{});
  figure.axes(0, 0).addLine3d({}, {}, {}, {}, "empty");
  figure.axes(0, 1).addLine3d({0, 1, 2}, {0, 1, 0}, {5, 5, 5}, {}, "constant altitude");
  figure.axes(0, 2).addLine3d({0, kNaN, 2}, {0, 1, kNaN}, {1, 2, 3}, {}, "NaN");
  const auto path = plot_test::freshDir() / "degenerate3d.png";
  ASSERT_NO_THROW(figure.savePng(path.string()));
  const cv::Mat img = cv::imread(path.string());
  ASSERT_EQ(img.size(), cv::Size(1200, 400));
  for (int c = 0; c < 3; ++c) {
    // Each third holds a box: grid, edges and labels put real ink on the page.
    EXPECT_GT(plot_test::nonWhiteFraction(img(cv::Rect(c * 400, 0, 400, 400))), 0.01) << c;
  }
}

}  // namespace
}  // namespace agtrack
