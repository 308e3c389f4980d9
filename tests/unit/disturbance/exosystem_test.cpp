#include "agtrack/disturbance/exosystem.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "test_util.hpp"

namespace agtrack {
namespace {

Eigen::Matrix2d rotation(double angle) {
  Eigen::Matrix2d R;
  R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return R;
}

template <typename F>
std::string invalidArgumentMessage(F&& f) {
  return test::errorMessage<std::invalid_argument>(std::forward<F>(f));
}

TEST(Exosystem, PureRotationBlockMatchesClosedForm) {
  const double omega = 1.7, T = 0.02;
  HarmonicBlock b;
  b.Z = rotation(omega * T);
  b.M << 0.3, -0.7;
  b.zeta0 << 0.5, 0.25;
  Exosystem exo({b});
  for (int k = 0; k <= 1000; ++k) {
    const Eigen::Vector2d expected = rotation(k * omega * T) * b.zeta0;
    ASSERT_LT((exo.state() - expected).norm(), 1e-12) << "step " << k;
    ASSERT_NEAR(exo.output(), b.M.dot(expected), 1e-12) << "step " << k;
    exo.step();
  }
}

TEST(Exosystem, HarmonicFromFrequencyWithDecayMatchesClosedForm) {
  const double omega = 3.0, decay = 0.5, T = 0.01;
  const HarmonicBlock b = harmonicFromFrequency(omega, decay, T, {1.0, 2.0}, {1.0, -1.0});
  EXPECT_NEAR(spectralRadius(b.Z), std::exp(-decay * T), 1e-15);
  Exosystem exo({b});
  for (int k = 0; k <= 400; ++k) {
    const double t = k * T;
    const Eigen::Vector2d expected = std::exp(-decay * t) * rotation(omega * t) * b.zeta0;
    ASSERT_LT((exo.state() - expected).norm(), 1e-12) << "step " << k;
    exo.step();
  }
  // After 4 s the envelope is exp(-2) of the start.
  EXPECT_NEAR(exo.state().norm() / b.zeta0.norm(), std::exp(-decay * 4.01), 1e-12);
}

TEST(Exosystem, StackedMatricesAreBlockDiagonalAndOutputIsSumOfHarmonics) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<HarmonicBlock> blocks;
  for (int i = 0; i < 3; ++i) {
    blocks.push_back(
        harmonicFromFrequency(1.0 + 2.0 * i, 0.1 * i, 0.02, {u(rng), u(rng)}, {u(rng), u(rng)}));
  }
  Exosystem exo(blocks);
  ASSERT_EQ(exo.size(), 6);
  ASSERT_EQ(exo.numBlocks(), 3);
  Eigen::VectorXd zeta = exo.state();
  for (int k = 0; k < 50; ++k) {
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) sum += exo.harmonicOutput(i);
    ASSERT_NEAR(exo.output(), sum, 1e-14);
    ASSERT_NEAR(exo.output(), exo.M().dot(zeta), 1e-14);
    exo.step();
    zeta = exo.Z() * zeta;  // the dense block-diagonal form evolves identically
    ASSERT_LT((exo.state() - zeta).norm(), 1e-14);
  }
  EXPECT_TRUE((exo.Z().block<2, 2>(0, 2).isZero(0.0)));
  EXPECT_TRUE((exo.Z().block<2, 2>(4, 4) == blocks[2].Z));
  exo.reset();
  EXPECT_TRUE((exo.state().segment<2>(2) == blocks[1].zeta0));
}

TEST(Exosystem, EmptyBlockListIsZeroDisturbance) {
  Exosystem exo({});
  EXPECT_EQ(exo.size(), 0);
  exo.step();
  EXPECT_EQ(exo.output(), 0.0);
}

TEST(Exosystem, PaperBlocksHaveThePrintedValuesAndAreAccepted) {
  const auto blocks = paperDisturbanceBlocks({0.1, 0.0});
  ASSERT_EQ(blocks.size(), 6u);
  EXPECT_EQ(blocks[0].Z(0, 0), 0.9998);
  EXPECT_EQ(blocks[0].Z(0, 1), -0.02);
  EXPECT_EQ(blocks[5].Z(1, 0), 0.24);
  EXPECT_TRUE((blocks[4].M == Eigen::RowVector2d(1.6, 0.6)));
  // radius^2 = a^2 + b^2: Z_1 1.00000004, Z_2 1.00000064: both a hair outside the unit circle.
  const double expected[6] = {std::sqrt(1.00000004), std::sqrt(1.00000064), std::sqrt(0.9668),
                              std::sqrt(0.8608),     std::sqrt(0.8),        std::sqrt(0.73)};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(spectralRadius(blocks[i].Z), expected[i], 1e-14) << "block " << i + 1;
  }
  EXPECT_GT(spectralRadius(blocks[0].Z), 1.0);
  EXPECT_LT(spectralRadius(blocks[1].Z) - 1.0, kSpectralRadiusTolerance);
  EXPECT_NO_THROW(Exosystem{blocks});
  // Frequencies at T = 0.02 s: arg(lambda) / T.
  const double T = 0.02;
  EXPECT_NEAR(std::arg(blockEigenvalues(blocks[0].Z)[1]) / T, 1.0001, 1e-4);
  EXPECT_NEAR(std::arg(blockEigenvalues(blocks[1].Z)[1]) / T, 2.0005, 1e-4);
}

TEST(Exosystem, UnstableBlockIsRefusedWithMessageUnlessAllowed) {
  std::vector<HarmonicBlock> blocks = paperDisturbanceBlocks({1.0, 0.0});
  blocks[2].Z = 1.02 * rotation(0.1);
  const std::string msg = invalidArgumentMessage([&] { Exosystem exo(blocks); });
  EXPECT_EQ(msg,
            "disturbance.block 3: spectral radius 1.02 > 1 (grows without bound); set "
            "allow_unstable = true to accept");
  Exosystem allowed(blocks, /*allow_unstable=*/true);
  for (int k = 0; k < 100; ++k) allowed.step();
  EXPECT_NEAR(allowed.state().segment<2>(4).norm(), std::pow(1.02, 100), 1e-9);
}

TEST(Exosystem, RadiusJustAboveToleranceIsRefused) {
  HarmonicBlock b;
  b.Z = (1.0 + 2.0 * kSpectralRadiusTolerance) * rotation(0.3);
  b.M << 1.0, 0.0;
  EXPECT_NE(invalidArgumentMessage([&] { Exosystem exo({b}); }).find("spectral radius"),
            std::string::npos);
}

TEST(Exosystem, NonFiniteBlockIsRefused) {
  HarmonicBlock b;
  b.M << std::nan(""), 1.0;
  EXPECT_EQ(invalidArgumentMessage([&] {
              Exosystem exo({HarmonicBlock{}, b});
            }),
            "disturbance.block 2: Z, M and zeta0 must be finite");
}

TEST(Exosystem, BlockEigenvaluesAreTheDiagonalWhenBlockIsDiagonal) {
  HarmonicBlock b;
  b.Z << 0.9, 0.0, 0.0, 0.5;
  b.zeta0 << 1.0, 1.0;
  const auto lambda = blockEigenvalues(b.Z);
  EXPECT_DOUBLE_EQ(lambda[0].real(), 0.5);
  EXPECT_DOUBLE_EQ(lambda[1].real(), 0.9);
  EXPECT_EQ(lambda[0].imag(), 0.0);
  EXPECT_DOUBLE_EQ(spectralRadius(b.Z), 0.9);
}

TEST(Exosystem, HarmonicFromFrequencyRejectsBadSamplePeriod) {
  EXPECT_NE(invalidArgumentMessage([] {
              harmonicFromFrequency(1.0, 0.0, 0.0, {1, 0}, {1, 0});
            }).find("sample period T"),
            std::string::npos);
  EXPECT_THROW(Exosystem({}).harmonicOutput(0), std::out_of_range);
}

}  // namespace
}  // namespace agtrack
