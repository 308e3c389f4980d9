#include "agtrack/reference/sampled_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "agtrack/model/unicycle.hpp"

namespace agtrack {
namespace {

std::vector<TimedPosition> sampleCircle(double dt, double duration, double jitter_s,
                                        unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-jitter_s, jitter_s);
  const CircleReference circle({0, 0, 0}, 0.5, 0.25);
  std::vector<TimedPosition> out;
  for (double t = 0; t <= duration; t += dt) {
    const double tj = t == 0 ? 0 : t + jitter(rng);
    const ReferenceSample s = circle.at(tj);
    out.push_back({tj + 100.0, s.x, s.y, 1.5});
  }
  return out;
}

TEST(SampledReference, ReintegratingTheTwistReproducesThePath) {
  const SampledReference ref(sampleCircle(0.1, 30, 0.02, 1), {}, "circle samples");
  Pose2 x = ref.at(0).pose();
  const double dt = 0.005;
  for (double t = 0; t < 20; t += dt)
    x = unicycleStep(x, ref.at(t).twist(), dt, Integration::kExactArc);
  const ReferenceSample end = ref.at(20.0);
  EXPECT_LT(std::hypot(x(0) - end.x, x(1) - end.y), 0.02);
}

TEST(SampledReference, RecoversSpeedTurnRateAndRemapsTimeToZero) {
  const SampledReference ref(sampleCircle(0.05, 20, 0.0, 2), {}, "circle");
  const ReferenceSample s = ref.at(10.0);
  EXPECT_NEAR(s.v, 0.5, 2e-3);
  EXPECT_NEAR(s.w, 0.25, 5e-3);
  EXPECT_NEAR(s.z, 1.5, 1e-12);
  EXPECT_NEAR(ref.duration(), 20.0, 0.06);
}

TEST(SampledReference, HoldsTheHeadingWhileStopped) {
  std::vector<TimedPosition> p = {{0, 0, 0, 0}, {1, 1, 1, 0}, {2, 2, 2, 0},
                                  {3, 2, 2, 0}, {4, 2, 2, 0}, {5, 2, 2, 0}};
  const SampledReference ref(p, {}, "stop");
  const ReferenceSample s = ref.at(4.5);
  EXPECT_NEAR(s.v, 0.0, 1e-12);
  EXPECT_NEAR(s.theta, std::atan2(1.0, 1.0), 1e-9);
  EXPECT_EQ(s.w, 0.0);
}

TEST(SampledReference, RetimingScalesSpeedAndDuration) {
  SampledReference ref(sampleCircle(0.05, 20, 0.0, 3), {}, "circle");
  ref.retime(2.0);
  EXPECT_NEAR(ref.at(20.0).v, 0.25, 1e-3);
  EXPECT_NEAR(ref.duration(), 40.0, 0.2);
  EXPECT_THROW(ref.retime(0.5), std::invalid_argument);
}

TEST(SampledReference, FeasibilityReportsWhatExceedsTheLimits) {
  const SampledReference ref(sampleCircle(0.05, 20, 0.0, 4), {}, "circle");
  EXPECT_TRUE(ref.checkFeasibility(0.7, 3.0, 1.0, 0.02).feasible());
  const FeasibilityReport r = ref.checkFeasibility(0.4, 3.0, 1.0, 0.02);
  EXPECT_FALSE(r.feasible());
  EXPECT_GT(r.speed_violations, 900);
  EXPECT_NEAR(r.peak_speed, 0.5, 5e-3);
  EXPECT_NE(r.summary().find("over v_max"), std::string::npos);
}

TEST(SampledReference, SmoothingReducesNoiseWithoutLag) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.005);
  std::vector<TimedPosition> clean, noisy;
  for (int k = 0; k <= 400; ++k) {
    const double t = 0.05 * k;
    clean.push_back({t, 0.3 * t, 0.0, 0.0});
    noisy.push_back({t, 0.3 * t + noise(rng), noise(rng), 0.0});
  }
  SampledReferenceOptions o;
  o.smoothing_s = 0.3;
  const SampledReference raw(noisy, {}, "noisy"), smooth(noisy, o, "smoothed");
  double e_raw = 0, e_smooth = 0;
  for (double t = 2; t < 18; t += 0.01) {
    e_raw += std::pow(raw.at(t).v - 0.3, 2);
    e_smooth += std::pow(smooth.at(t).v - 0.3, 2);
    EXPECT_NEAR(smooth.at(t).x, 0.3 * t, 5e-3);  // no lag on a ramp
  }
  EXPECT_LT(e_smooth, 0.1 * e_raw);
}

TEST(SampledReference, RejectsTooFewOrUnorderedSamples) {
  EXPECT_THROW(SampledReference({{0, 0, 0, 0}}, {}, "one"), std::invalid_argument);
  EXPECT_THROW(SampledReference({{1, 0, 0, 0}, {0, 1, 0, 0}}, {}, "back"), std::invalid_argument);
}

}  // namespace
}  // namespace agtrack

namespace agtrack {
namespace {

TEST(SampledReference, ProjectionOfAnAnalyticFlightIsTheAnalyticGroundPath) {
  // A helix: the circle of the paper's target in x, y while the altitude climbs and oscillates.
  const CircleReference ground({0, 0, 0}, 0.3, 0.25);
  std::vector<TimedPosition> flight;
  for (double t = 0; t <= 40.0 + 1e-9; t += 0.02) {
    const ReferenceSample g = ground.at(t);
    flight.push_back({t, g.x, g.y, 1.5 + 0.2 * std::sin(0.7 * t)});
  }
  const SampledReference ref(flight, {}, "helix");
  for (double t = 1.0; t < 39.0; t += 0.37) {
    const ReferenceSample s = ref.at(t), g = ground.at(t);
    EXPECT_NEAR(s.x, g.x, 1e-6);
    EXPECT_NEAR(s.y, g.y, 1e-6);
    EXPECT_NEAR(wrapAngle(s.theta - g.theta), 0.0, 1e-4);
    EXPECT_NEAR(s.v, 0.3, 1e-4);
    EXPECT_NEAR(s.w, 0.25, 1e-3);
    EXPECT_NEAR(s.z, 1.5 + 0.2 * std::sin(0.7 * t), 1e-5);
  }
}

}  // namespace
}  // namespace agtrack
