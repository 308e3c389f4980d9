// The observer's answers to a world its model does not describe exactly: the bias mode, the
// frequency estimator and the forecast over a horizon, each against a known solution.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "agtrack/disturbance/plant_disturbance.hpp"
#include "agtrack/observer/harmonic_observer.hpp"
#include "test_util.hpp"

namespace agtrack {
namespace {

constexpr double kT = 0.02;

// The unicycle's input matrix over one step at heading theta (3 x 2): what H(k) looks like in
// the closed loop (velocity channel, bias_state).
Eigen::Matrix<double, 3, 2> inputMatrix(double theta) {
  Eigen::Matrix<double, 3, 2> B;
  B << kT * std::cos(theta), 0.0, kT * std::sin(theta), 0.0, 0.0, kT;
  return B;
}

TEST(ObserverBias, RemovesAConstantExactly) {
  const Exosystem exo({harmonicFromFrequency(1.0, 0.0, kT, {1.0, 0.0}, {0.03, 0.0}),
                       harmonicFromFrequency(2.0, 0.0, kT, {1.0, 0.0}, {0.0, 0.05})});
  ObserverOptions o;
  o.bias_state = true;
  o.bias_process_std = 1e-4;  // a slow random walk: the exact model, barely relaxed
  o.direction = {1.0, 1.0};
  HarmonicObserver obs(exo, 3, o);
  ASSERT_EQ(obs.channels(), 2);
  Exosystem truth = exo;
  const Eigen::Vector2d bias(0.02, -0.015);
  double last_error = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const Eigen::Vector2d delta = o.direction * truth.output() + bias;
    // delta_hat(k) is the prediction made at k - 1: compare before the update.
    last_error = (obs.channelEstimate() - delta).norm();
    const Eigen::Matrix<double, 3, 2> H = inputMatrix(0.1 * k * kT);
    const Eigen::Vector3d y = H * delta;
    obs.update(y, H);
    truth.step();
  }
  // The model is exact, so the errors decay geometrically (measured: 1.2e-8 and 6.6e-9 at 60 s,
  // against 0.02 and 0.06 at the start).
  EXPECT_LT((obs.biasEstimate() - bias).norm(), 1e-7);
  EXPECT_LT(last_error, 5e-8);
}

TEST(ObserverBias, NeedsTheKalmanGainAndRefusesAConstantBlock) {
  ObserverOptions o;
  o.bias_state = true;
  o.gain = ObserverOptions::Gain::kFixed;
  test::expectThrowWith<std::invalid_argument>([&] { o.validate(); },
                                               {"observer.bias_state", "needs gain = kalman"});
  o.gain = ObserverOptions::Gain::kKalman;
  HarmonicBlock constant;
  constant.Z << 1.0, 0.0, 0.0, 0.5;
  constant.M << 1.0, 1.0;
  test::expectThrowWith<std::invalid_argument>(
      [&] { HarmonicObserver(Exosystem({constant}), 3, o); },
      {"observer.bias_state", "block 1", "eigenvalue at 1"});
}

// A sinusoid 5 % faster than the observer's nominal frequency, seen through a scalar output.
double estimatedRatio(double true_ratio, int steps, double* amplitude_error = nullptr) {
  const double omega0 = 2.0;
  const Exosystem model({harmonicFromFrequency(omega0, 0.0, kT, {1.0, 0.0}, {0.0, 0.0})});
  ObserverOptions o;
  o.adapt_frequency = true;
  HarmonicObserver obs(model, 1, o);
  Exosystem truth({harmonicFromFrequency(omega0 * true_ratio, 0.0, kT, {1.0, 0.0}, {0.05, 0.0})});
  const Eigen::Matrix<double, 1, 1> H = Eigen::Matrix<double, 1, 1>::Constant(kT);
  for (int k = 0; k < steps; ++k) {
    if (amplitude_error) *amplitude_error = std::abs(obs.estimate() - truth.output());
    const Eigen::Matrix<double, 1, 1> y = H * truth.output();
    obs.update(y, H);
    truth.step();
  }
  return obs.blockAngle(0) / (omega0 * kT);
}

TEST(ObserverFrequency, ConvergesOnASyntheticSinusoid) {
  // Measured after 30 s: relative frequency errors 1.5e-4, 1.4e-4, 5.5e-4 and amplitude errors
  // 1.1e-5, 6.1e-6, 1.6e-5 (of 0.05).
  for (const auto& [ratio, tolerance] : {std::pair{0.95, 1e-3}, {1.05, 1e-3}, {1.2, 3e-3}}) {
    double error = 0.0;
    const double got = estimatedRatio(ratio, 1500, &error);
    EXPECT_NEAR(got / ratio, 1.0, tolerance) << "true ratio " << ratio;
    EXPECT_LT(error, 1e-4) << "true ratio " << ratio;
  }
}

TEST(ObserverFrequency, StaysInsideItsBand) {
  // The truth is 50 % faster than nominal, the band ends at 30 %.
  EXPECT_DOUBLE_EQ(estimatedRatio(1.5, 1500), 1.3);
}

TEST(ObserverFrequency, BandMustContainTheNominal) {
  ObserverOptions o;
  o.adapt_frequency = true;
  o.frequency_min_ratio = 1.1;
  test::expectThrowWith<std::invalid_argument>(
      [&] { o.validate(); }, {"observer.frequency_band", "must contain the nominal"});
  o.frequency_min_ratio = 0.9;
  o.frequency_max_ratio = 0.95;
  test::expectThrowWith<std::invalid_argument>(
      [&] { o.validate(); }, {"observer.frequency_band", "must contain the nominal"});
}

TEST(ObserverFrequency, NonRotationBlocksAreAdaptedInTheirJordanBasis) {
  // Z similar to a rotation but not of the form [a -b; b a]: the estimate of d must not care.
  Eigen::Matrix2d T;
  T << 2.0, 0.5, -0.3, 1.0;
  HarmonicBlock b = harmonicFromFrequency(2.0, 0.0, kT, {1.0, 0.5}, {0.05, 0.0});
  b.Z = T * b.Z * T.inverse();
  b.M = b.M * T.inverse();
  ObserverOptions o;
  o.adapt_frequency = true;
  HarmonicObserver obs(Exosystem({b}), 1, o);
  Exosystem truth({scaleBlockFrequency(b, 1.05)});
  const Eigen::Matrix<double, 1, 1> H = Eigen::Matrix<double, 1, 1>::Constant(kT);
  for (int k = 0; k < 1500; ++k) {
    const Eigen::Matrix<double, 1, 1> y = H * truth.output();
    obs.update(y, H);
    truth.step();
  }
  // Measured: 2.8e-5 relative frequency error, 1.2e-5 amplitude error.
  EXPECT_NEAR(obs.blockAngle(0) / (2.0 * kT), 1.05, 3e-4);
  EXPECT_LT(std::abs(obs.estimate() - truth.output()), 1e-4);
}

TEST(ObserverForecast, MatchesTheClosedForm) {
  const double omega = 1.7, decay = 0.3;
  const Exosystem model({harmonicFromFrequency(omega, decay, kT, {0.8, -0.4}, {0.0, 0.0})});
  ObserverOptions o;
  o.bias_state = true;
  o.direction = {1.0, 0.5};
  HarmonicObserver obs(model, 3, o);
  // Drive the estimate somewhere non-trivial with a few updates.
  for (int k = 0; k < 50; ++k) {
    const Eigen::Matrix<double, 3, 2> H = inputMatrix(0.3 * k);
    obs.update(Eigen::Vector3d(1e-3, -2e-3, 5e-4 * k), H);
  }
  const Eigen::Vector2d zeta = obs.stateEstimate().head<2>();
  const Eigen::Vector2d bias = obs.biasEstimate();
  const int n = 7, p = 3;
  Eigen::Matrix2Xd forecast;
  obs.channelForecast(n, p, forecast);
  ASSERT_EQ(forecast.cols(), n);
  for (int j = 0; j < n; ++j) {
    const double t = j * p * kT, c = std::cos(omega * t), s = std::sin(omega * t);
    const Eigen::Vector2d z = std::exp(-decay * t) *
                              Eigen::Vector2d(c * zeta(0) - s * zeta(1), s * zeta(0) + c * zeta(1));
    const double d = 0.8 * z(0) - 0.4 * z(1);
    const Eigen::Vector2d expected = o.direction * d + bias;
    EXPECT_NEAR((forecast.col(j) - expected).norm(), 0.0, 1e-14) << "j = " << j;
  }
  EXPECT_NEAR((forecast.col(0) - obs.channelEstimate()).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace agtrack
