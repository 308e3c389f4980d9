#pragma once
// Helpers shared by the plot tests: temporary paths and pixel statistics of rendered PNGs.

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "agtrack/plot/color.hpp"

namespace agtrack::plot_test {

/// Fresh directory under the gtest temp dir, named after the running test.
inline std::filesystem::path freshDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::path(::testing::TempDir()) /
                   (std::string("agtrack_plot_") + info->test_suite_name() + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Mask of pixels within `tolerance` (per channel) of `c`; the image is BGR as OpenCV loads it.
inline cv::Mat colorMask(const cv::Mat& bgr, const Color& c, int tolerance = 40) {
  cv::Mat mask;
  cv::inRange(bgr, cv::Scalar(c.b - tolerance, c.g - tolerance, c.r - tolerance),
              cv::Scalar(c.b + tolerance, c.g + tolerance, c.r + tolerance), mask);
  return mask;
}

inline int countColor(const cv::Mat& bgr, const Color& c, int tolerance = 40) {
  return cv::countNonZero(colorMask(bgr, c, tolerance));
}

/// Fraction of pixels that are not pure white.
inline double nonWhiteFraction(const cv::Mat& bgr) {
  cv::Mat white;
  cv::inRange(bgr, cv::Scalar(255, 255, 255), cv::Scalar(255, 255, 255), white);
  return 1.0 - static_cast<double>(cv::countNonZero(white)) / static_cast<double>(bgr.total());
}

}  // namespace agtrack::plot_test
