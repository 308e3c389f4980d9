#include "agtrack/observer/harmonic_observer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "agtrack/model/unicycle.hpp"
#include "dare.hpp"
#include "test_util.hpp"

namespace agtrack {
namespace {

constexpr double kT = 0.02;

template <typename F>
std::string invalidArgumentMessage(F&& f) {
  return test::errorMessage<std::invalid_argument>(std::forward<F>(f));
}

// Three well separated harmonics (1, 3.5 and 7 rad/s; the last one decaying).
Exosystem threeHarmonics() {
  return Exosystem({harmonicFromFrequency(1.0, 0.0, kT, {1.0, 0.0}, {0.5, 0.0}),
                    harmonicFromFrequency(3.5, 0.0, kT, {0.3, 0.6}, {0.0, 0.4}),
                    harmonicFromFrequency(7.0, 0.2, kT, {0.5, -0.5}, {0.3, 0.3})});
}

double spectralRadiusOf(const Eigen::MatrixXd& A) { return A.eigenvalues().cwiseAbs().maxCoeff(); }

TEST(ObserverOptions, DefaultsAreValid) { EXPECT_NO_THROW(ObserverOptions{}.validate()); }

TEST(ObserverOptions, ValidateNamesTheOptionValueAndRule) {
  ObserverOptions o;
  o.process_std = -1.0;
  EXPECT_EQ(invalidArgumentMessage([&] { o.validate(); }),
            "observer.process_std = -1: must be finite and >= 0");
  o = {};
  o.measurement_std = 0.0;
  EXPECT_EQ(invalidArgumentMessage([&] { o.validate(); }),
            "observer.measurement_std = 0: must be finite and > 0");
  o = {};
  o.initial_std = std::nan("");
  EXPECT_NE(invalidArgumentMessage([&] { o.validate(); }).find("observer.initial_std = nan"),
            std::string::npos);
  o = {};
  o.pole_radius = 1.0;
  EXPECT_EQ(invalidArgumentMessage([&] { o.validate(); }),
            "observer.pole_radius = 1: must be in (0, 1): the estimation error decays like "
            "pole_radius^k");
  o.pole_radius = 0.0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  ObserverOptions bad_gain;
  bad_gain.gain = static_cast<ObserverOptions::Gain>(7);
  EXPECT_EQ(invalidArgumentMessage([&] { bad_gain.validate(); }),
            "observer.gain = 7: must be kalman or fixed");
  // The constructor validates too.
  EXPECT_THROW(HarmonicObserver(threeHarmonics(), 2, o), std::invalid_argument);
  EXPECT_NE(
      invalidArgumentMessage([] { HarmonicObserver(threeHarmonics(), 0); }).find("output_dim"),
      std::string::npos);
}

TEST(CheckObservable, AcceptsPaperBlocksAndSeparatedHarmonics) {
  EXPECT_NO_THROW(checkObservable(Exosystem(paperDisturbanceBlocks({0.1, 0.0})), kT));
  EXPECT_NO_THROW(checkObservable(threeHarmonics()));
  EXPECT_NO_THROW(checkObservable(Exosystem({})));
}

TEST(CheckObservable, RefusesZeroOutputRowNamingTheBlock) {
  auto blocks = paperDisturbanceBlocks({0.1, 0.0});
  blocks[3].M.setZero();
  const std::string msg = invalidArgumentMessage([&] { checkObservable(Exosystem(blocks)); });
  EXPECT_EQ(msg.rfind("disturbance.block 4: M = [0, 0]", 0), 0u) << msg;
  EXPECT_THROW(HarmonicObserver(Exosystem(blocks), 2), std::invalid_argument);
}

TEST(CheckObservable, RefusesDuplicateFrequencyNamingBothBlocks) {
  std::vector<HarmonicBlock> blocks;
  for (double omega : {3.0, 1.0, 5.0, 1.0}) {
    blocks.push_back(harmonicFromFrequency(omega, 0.0, kT, {1.0, 0.0}, {1.0, 0.0}));
  }
  const std::string msg = invalidArgumentMessage([&] { checkObservable(Exosystem(blocks), kT); });
  EXPECT_EQ(msg.rfind("disturbance blocks 2 and 4 have the same frequency 1 rad/s and decay", 0),
            0u)
      << msg;
  EXPECT_NE(msg.find("the observer cannot separate them"), std::string::npos) << msg;
  // Same frequency but a different decay is a different mode: separable.
  blocks[3] = harmonicFromFrequency(1.0, 0.5, kT, {1.0, 0.0}, {1.0, 0.0});
  EXPECT_NO_THROW(checkObservable(Exosystem(blocks), kT));
}

TEST(CheckObservable, RealEigenvalueBlockNeedsOutputAlongBothEigenvectors) {
  HarmonicBlock b;
  b.Z << 0.9, 0.0, 0.0, 0.5;  // two pure decays
  b.M << 1.0, 1.0;
  EXPECT_NO_THROW(checkObservable(Exosystem({b})));
  b.M << 1.0, 0.0;  // the 0.5 mode never reaches d
  const std::string msg = invalidArgumentMessage([&] { checkObservable(Exosystem({b})); });
  EXPECT_EQ(msg.rfind("disturbance.block 1: the mode with angle 0 rad/step and modulus 0.5", 0), 0u)
      << msg;
  b.Z = 0.9 * Eigen::Matrix2d::Identity();  // a repeated eigenvalue is never observable from d
  b.M << 1.0, 1.0;
  EXPECT_THROW(checkObservable(Exosystem({b})), std::invalid_argument);
}

// Relative per-step gain change over the last `window` of `steps` updates with H(k) from `H_of`.
template <typename HFun>
double meanRelativeGainChange(const Exosystem& model, int m, HFun H_of, int steps, int window) {
  Exosystem exo = model;
  HarmonicObserver obs(exo, m);
  Eigen::MatrixXd previous;
  double sum = 0.0;
  for (int k = 0; k < steps; ++k) {
    const Eigen::VectorXd H = H_of(k);
    obs.update(H * exo.output(), H);
    exo.step();
    if (k >= steps - window) sum += (obs.gain() - previous).norm() / obs.gainNorm();
    previous = obs.gain();
  }
  return sum / window;
}

TEST(HarmonicObserver, KalmanEstimateOfEachHarmonicConvergesWithExactModel) {
  Exosystem exo = threeHarmonics();
  HarmonicObserver obs(exo, 2);
  const Eigen::Vector2d H(kT, 0.5 * kT);
  for (int k = 0; k < 500; ++k) {
    obs.update(H * exo.output(), H);  // y = H M zeta, no noise
    exo.step();
  }
  // After the update the observer predicts step k + 1, where exo now is.
  for (int i = 0; i < exo.numBlocks(); ++i) {
    const HarmonicBlock& b = exo.blocks()[i];
    const double zeta_error = (exo.state() - obs.stateEstimate()).segment<2>(2 * i).norm();
    EXPECT_LT(zeta_error, 1e-3 * b.zeta0.norm()) << "harmonic " << i;
    EXPECT_LT(std::abs(exo.harmonicOutput(i) - obs.harmonicEstimate(i)),
              1e-3 * b.M.norm() * b.zeta0.norm())
        << "harmonic " << i;
  }
  EXPECT_NEAR(obs.estimate(), exo.output(), 1e-3 * std::abs(exo.output()) + 1e-9);
}

TEST(HarmonicObserver, KalmanGainConvergesForConstantH) {
  const Exosystem exo = threeHarmonics();
  const Eigen::Vector3d H(kT, -0.3 * kT, kT);
  EXPECT_LT(meanRelativeGainChange(
                exo, 3, [&](int) { return H; }, 3000, 100),
            1e-9);
  // The converged gain makes the error dynamics (eq. 19) strictly stable.
  Exosystem plant = exo;
  HarmonicObserver obs(plant, 3);
  for (int k = 0; k < 3000; ++k) obs.update(H * plant.output(), H);
  const Eigen::MatrixXd closed = exo.Z() - obs.gain() * H * exo.M();
  EXPECT_LT(spectralRadiusOf(closed), 1.0 - 1e-3);
}

TEST(HarmonicObserver, KalmanGainKeepsVaryingWhenHRotates) {
  const Exosystem exo = threeHarmonics();
  auto unicycle_H = [](int k) {  // velocity channel, heading turning at 0.5 rad/s
    const double th = 0.5 * k * kT;
    return Eigen::Vector3d(kT * std::cos(th), kT * std::sin(th), kT);
  };
  auto polar_H = [](int k) {  // polar model, alpha swinging
    const double alpha = 0.8 * std::sin(0.3 * k * kT);
    return Eigen::Vector2d(-kT * std::cos(alpha), kT);
  };
  const double unicycle_change = meanRelativeGainChange(exo, 3, unicycle_H, 3000, 500);
  const double polar_change = meanRelativeGainChange(exo, 2, polar_H, 3000, 500);
  EXPECT_GT(unicycle_change, 1e-3);
  EXPECT_GT(polar_change, 1e-4);
  std::cout << "relative gain change per step: unicycle " << unicycle_change << ", polar "
            << polar_change << "\n";
}

TEST(HarmonicObserver, SteadyKalmanGainIsTheRiccatiSolutionsGain) {
  // For constant H the recursion's P(k) converges to the stabilising DARE solution X of
  // (Z, C = H M, Q = q^2 I, R = r^2 I), and L(k) to Z X C' (C X C' + R)^-1; X is solved here by
  // doubling, not by the observer's recursion.
  const Exosystem exo = threeHarmonics();
  ObserverOptions o;
  o.process_std = 2e-3;
  o.measurement_std = 5e-4;
  HarmonicObserver obs(exo, 3, o);
  const Eigen::Vector3d H(kT, -0.3 * kT, kT);
  for (int k = 0; k < 3000; ++k) obs.update(Eigen::Vector3d::Zero(), H);
  const int n = exo.size();
  const Eigen::MatrixXd C = H * exo.M();
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(n, n) * o.process_std * o.process_std;
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(3, 3) * o.measurement_std * o.measurement_std;
  const Eigen::MatrixXd X = test::solveFilterDare(exo.Z(), C, Q, R);
  ASSERT_LT(test::filterDareResidual(X, exo.Z(), C, Q, R), 1e-10);
  const Eigen::MatrixXd S = C * X * C.transpose() + R;
  const Eigen::MatrixXd L_dare = exo.Z() * X * C.transpose() * S.inverse();
  const double p_error = (obs.covariance() - X).norm() / X.norm();
  const double l_error = (obs.gain() - L_dare).norm() / L_dare.norm();
  std::cout << "observer vs DARE: covariance " << p_error << ", gain " << l_error
            << " (relative)\n";
  EXPECT_LT(p_error, 3e-14);  // measured 5.4e-15
  EXPECT_LT(l_error, 2e-14);  // measured 3.8e-15
  // Its error dynamics Z - L C are those of the DARE gain: strictly stable.
  EXPECT_LT(spectralRadiusOf(exo.Z() - L_dare * C), 1.0 - 1e-3);
}

// eig(Z - L H M) must sit at radius r with the angles of eig(Z) (the poles move radially).
void expectPolesAtRadius(const Exosystem& exo, double r, double tolerance) {
  ObserverOptions o;
  o.gain = ObserverOptions::Gain::kFixed;
  o.pole_radius = r;
  HarmonicObserver obs(exo, 3, o);
  const Eigen::Vector3d H(kT * std::cos(0.3), kT * std::sin(0.3), kT);
  obs.update(Eigen::Vector3d::Zero(), H);  // the first update designs the gain for this H
  const Eigen::VectorXcd poles = (exo.Z() - obs.gain() * H * exo.M()).eigenvalues();
  std::vector<double> got, want;
  for (int i = 0; i < poles.size(); ++i) {
    EXPECT_NEAR(std::abs(poles(i)), r, tolerance) << "pole " << poles(i);
    got.push_back(std::arg(poles(i)));
  }
  for (const HarmonicBlock& b : exo.blocks()) {
    for (const auto lambda : blockEigenvalues(b.Z)) want.push_back(std::arg(lambda));
  }
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tolerance);
}

TEST(HarmonicObserver, FixedGainPlacesPolesAtRequestedRadius) {
  expectPolesAtRadius(threeHarmonics(), 0.8, 1e-6);
  expectPolesAtRadius(threeHarmonics(), 0.95, 1e-6);
  // The paper's six blocks crowd near 1 (Z_1, Z_2 only 0.02 rad apart): r = 0.9 is accurate;
  // much faster poles need gains of 1e5..1e9 (see the report) and lose the placement.
  expectPolesAtRadius(Exosystem(paperDisturbanceBlocks({0.1, 0.0})), 0.9, 1e-6);
}

TEST(HarmonicObserver, FixedGainErrorDecaysAndGainIsHeld) {
  Exosystem exo = threeHarmonics();
  ObserverOptions o;
  o.gain = ObserverOptions::Gain::kFixed;
  o.pole_radius = 0.8;
  HarmonicObserver obs(exo, 2, o);
  const Eigen::Vector2d H(-kT * std::cos(0.4), kT);
  obs.update(H * exo.output(), H);
  exo.step();
  const Eigen::MatrixXd first_gain = obs.gain();
  const double initial_error = exo.state().norm();
  for (int k = 1; k < 400; ++k) {
    obs.update(H * exo.output(), H);
    exo.step();
  }
  EXPECT_TRUE((obs.gain() == first_gain));
  // 0.8^400 ~ 1e-39: whatever the transient growth, the error must be at rounding level.
  EXPECT_LT((exo.state() - obs.stateEstimate()).norm(), 1e-9 * initial_error);
  obs.reset();
  EXPECT_EQ(obs.stateEstimate().norm(), 0.0);
  EXPECT_TRUE((obs.gain() == first_gain));
}

TEST(HarmonicObserver, FixedGainRefusesPlacementThatRoundingDefeats) {
  // Six harmonics crowded near 1 moved to r = 0.5 need |l| ~ 1e8: the poles do not land.
  ObserverOptions o;
  o.gain = ObserverOptions::Gain::kFixed;
  o.pole_radius = 0.5;
  const std::string msg = invalidArgumentMessage([&] {
    HarmonicObserver(Exosystem(paperDisturbanceBlocks({0.1, 0.0})), 2, o);
  });
  EXPECT_EQ(msg.rfind("observer.pole_radius = 0.5: placing the 12 poles needs a gain of norm", 0),
            0u)
      << msg;
  // A radius that is reachable for the same blocks is accepted.
  o.pole_radius = 0.9;
  EXPECT_NO_THROW(HarmonicObserver(Exosystem(paperDisturbanceBlocks({0.1, 0.0})), 2, o));
}

TEST(HarmonicObserver, FixedGainRefusesZeroH) {
  ObserverOptions o;
  o.gain = ObserverOptions::Gain::kFixed;
  HarmonicObserver obs(threeHarmonics(), 2, o);
  EXPECT_NE(invalidArgumentMessage([&] {
              obs.designFixedGain(Eigen::Vector2d::Zero());
            }).find("H is zero"),
            std::string::npos);
}

TEST(HarmonicObserver, UpdateRefusesWrongDimensions) {
  HarmonicObserver obs(threeHarmonics(), 3);
  EXPECT_EQ(
      invalidArgumentMessage([&] { obs.update(Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones()); }),
      "HarmonicObserver: H must be 3 x 1 (output_dim x channels), got 2 x 1");
  EXPECT_EQ(
      invalidArgumentMessage([&] { obs.update(Eigen::Vector2d::Zero(), Eigen::Vector3d::Ones()); }),
      "HarmonicObserver::update: y must have 3 entries (output_dim), got 2");
  EXPECT_THROW(obs.harmonicEstimate(3), std::out_of_range);
}

TEST(HarmonicObserver, HarmonicEstimatesSumToEstimate) {
  Exosystem exo = threeHarmonics();
  HarmonicObserver obs(exo, 2);
  const Eigen::Vector2d H(kT, kT);
  for (int k = 0; k < 20; ++k) {
    obs.update(H * exo.output(), H);
    exo.step();
  }
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) sum += obs.harmonicEstimate(i);
  EXPECT_NE(obs.estimate(), 0.0);
  EXPECT_NEAR(sum, obs.estimate(), 1e-14);
}

TEST(HarmonicObserver, EmptyExosystemEstimatesZero) {
  HarmonicObserver obs(Exosystem({}), 3);
  obs.update(Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(kT, 0.0, kT));
  EXPECT_EQ(obs.size(), 0);
  EXPECT_EQ(obs.estimate(), 0.0);
  EXPECT_EQ(obs.gain().rows(), 0);
}

class VelocityChannel : public ::testing::TestWithParam<Integration> {};

TEST_P(VelocityChannel, TracksPaperDisturbanceWithSmallNoise) {
  // The paper's six blocks (sec. 4.1) at T = 0.02 s acting on the applied velocities,
  // u_applied = u + B_u d (DESIGN-NOTES sec. 3), robot driving a 0.6 m circle. With the exact arc
  // the innovation is only approximately B B_u d (the arc is nonlinear in w).
  Exosystem exo(paperDisturbanceBlocks({0.1, 0.0}));
  ObserverOptions o;
  o.measurement_std = 1e-5;  // 1e-5 m / rad per step, about 1 % of T d
  o.process_std = 1e-4;
  HarmonicObserver obs(exo, 3, o);
  const Twist2 u(0.3, 0.5);
  const Eigen::Vector2d B_u(1.0, 1.0);
  std::mt19937 rng(2022);
  std::normal_distribution<double> noise(0.0, 1e-5);
  Pose2 x = Pose2::Zero();
  double sq_error = 0.0, sq_d = 0.0;
  const int steps = 1500, transient = 250;  // 30 s, first 5 s discarded
  for (int k = 0; k < steps; ++k) {
    Eigen::Matrix<double, 3, 2> B;
    const Pose2 nominal = unicycleStep(x, u, kT, GetParam(), nullptr, &B);
    const Pose2 next = unicycleStep(x, u + B_u * exo.output(), kT, GetParam());
    const Eigen::Vector3d y = next - nominal + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    obs.update(y, B * B_u);
    exo.step();
    x = next;
    if (k >= transient) {
      sq_error += std::pow(exo.output() - obs.estimate(), 2);
      sq_d += std::pow(exo.output(), 2);
    }
  }
  const double ratio = std::sqrt(sq_error / sq_d);
  std::cout << "RMS(d - d_hat) / RMS(d) = " << ratio
            << ", RMS(d) = " << std::sqrt(sq_d / (steps - transient)) << "\n";
  EXPECT_LT(ratio, 0.1);
}

INSTANTIATE_TEST_SUITE_P(Integrations, VelocityChannel,
                         ::testing::Values(Integration::kEuler, Integration::kExactArc));

}  // namespace
}  // namespace agtrack
