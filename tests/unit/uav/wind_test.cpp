#include "agtrack/uav/wind.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "agtrack/model/types.hpp"

namespace agtrack {
namespace {

WindOptions twoHarmonics() {
  WindOptions o;
  o.harmonics.push_back({Eigen::Vector3d(0.5, 0.2, 0.0), 1.3, Eigen::Vector3d(0.0, 1.0, 0.0)});
  o.harmonics.push_back({Eigen::Vector3d(0.1, 0.0, 0.3), 4.0, Eigen::Vector3d(0.5, 0.0, -2.0)});
  return o;
}

TEST(QuadrotorWind, HarmonicForceIsSumOfSinesPerAxis) {
  const Wind wind(twoHarmonics(), 1);
  for (double t : {0.0, 0.7, 3.1, 12.5}) {
    const Eigen::Vector3d f = wind.harmonicForce(t);
    EXPECT_NEAR(f.x(), 0.5 * std::sin(1.3 * t) + 0.1 * std::sin(4.0 * t + 0.5), 1e-15);
    EXPECT_NEAR(f.y(), 0.2 * std::sin(1.3 * t + 1.0), 1e-15);
    EXPECT_NEAR(f.z(), 0.3 * std::sin(4.0 * t - 2.0), 1e-15);
  }
}

TEST(QuadrotorWind, NoWindGivesZeroForceAndIsInactive) {
  Wind wind(WindOptions{}, 3);
  EXPECT_FALSE(WindOptions{}.active());
  EXPECT_TRUE(twoHarmonics().active());
  EXPECT_EQ(wind.harmonicForce(1.0), Eigen::Vector3d::Zero());
  EXPECT_EQ(wind.drawNoise(), Eigen::Vector3d::Zero());
}

TEST(QuadrotorWind, NoiseIsIdenticalForSameSeedAndDiffersForAnother) {
  WindOptions o;
  o.noise_std_n = Eigen::Vector3d(0.3, 0.3, 0.1);
  Wind a(o, 11), b(o, 11), c(o, 12);
  bool all_equal = true, any_equal_other = false;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d na = a.drawNoise(), nb = b.drawNoise(), nc = c.drawNoise();
    all_equal = all_equal && na == nb;
    any_equal_other = any_equal_other || na == nc;
  }
  EXPECT_TRUE(all_equal);
  EXPECT_FALSE(any_equal_other);
}

TEST(QuadrotorWind, NoiseHasZeroMeanAndRequestedStandardDeviation) {
  WindOptions o;
  o.noise_std_n = Eigen::Vector3d(0.3, 0.0, 1.5);
  Wind wind(o, 5);
  const int n = 40000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum_sq = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d f = wind.drawNoise();
    sum += f;
    sum_sq += f.cwiseProduct(f);
  }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d std_dev = (sum_sq / n - mean.cwiseProduct(mean)).cwiseSqrt();
  // Standard error of the std estimate is sigma / sqrt(2 n) = 0.35 %; allow ~6 of them.
  EXPECT_NEAR(std_dev.x(), 0.3, 0.02 * 0.3);
  EXPECT_EQ(std_dev.y(), 0.0);
  EXPECT_NEAR(std_dev.z(), 1.5, 0.02 * 1.5);
  EXPECT_NEAR(mean.x(), 0.0, 5.0 * 0.3 / std::sqrt(n));
  EXPECT_NEAR(mean.z(), 0.0, 5.0 * 1.5 / std::sqrt(n));
}

TEST(QuadrotorWind, InvalidOptionsThrowNamingThem) {
  const auto message = [](const WindOptions& o) -> std::string {
    try {
      Wind w(o, 1);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  WindOptions o;
  o.noise_std_n.y() = -0.1;
  EXPECT_EQ(message(o), "wind.noise_std_n = (0, -0.1, 0): every component must be finite and >= 0");
  o = twoHarmonics();
  o.harmonics[1].omega_rad_s = -1.0;
  EXPECT_EQ(message(o), "wind.harmonics[1].omega_rad_s = -1: must be finite and >= 0");
  o = twoHarmonics();
  o.harmonics[0].amplitude_n.x() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(message(o), "wind.harmonics[0].amplitude_n = (inf, 0.2, 0): must be finite");
}

}  // namespace
}  // namespace agtrack
