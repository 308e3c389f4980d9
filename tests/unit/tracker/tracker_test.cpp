#include "agtrack/tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>

#include "agtrack/io/config.hpp"
#include "agtrack/model/unicycle.hpp"
#include "agtrack/sim/scenario.hpp"
#include "test_util.hpp"

namespace agtrack {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A short run of the shipped default (MPC + observer), with the disturbance off: the plant below
// is the ideal unicycle.
Config shortDefault(double duration_s) {
  Config c = Config::embeddedDefault();
  c.set("simulation.duration_s=" + std::to_string(duration_s));
  c.set("disturbance.enabled=false");
  c.set("metrics.steady_state_start_s=0");
  return c;
}

// Tracks the default circle for `steps` periods on an exact unicycle; returns the final
// position error.
double trackCircle(Tracker& tracker, int steps, Twist2* first_command = nullptr) {
  const CircleReference circle(Pose2(0, 0, 0), 0.08, 0.1);
  Pose2 pose(0.4, 0.1, 0.0);
  TrackerInput in;
  for (int k = 0; k < steps; ++k) {
    in.t = k * tracker.period();
    in.pose = pose;
    in.target = circle.at(in.t);
    const TrackerOutput out = tracker.step(in);
    EXPECT_EQ(out.status, TrackerStatus::kOk) << "step " << k;
    if (k == 0 && first_command) *first_command = out.command;
    pose = unicycleStep(pose, out.command, tracker.period(), Integration::kExactArc);
    in.applied = out.command;
  }
  const ReferenceSample r = circle.at(steps * tracker.period());
  return std::hypot(pose(0) - r.x, pose(1) - r.y);
}

TEST(Tracker, TracksACircleFromTheDefaultConfig) {
  Tracker tracker(shortDefault(10));
  EXPECT_DOUBLE_EQ(tracker.period(), 0.02);
  const double error = trackCircle(tracker, 250);
  std::printf("position error after 5 s: %.3g m\n", error);
  // Starts 0.41 m off the circle; after 5 s the MPC has closed the gap (measured 4.3 mm).
  EXPECT_LT(error, 0.02);
}

TEST(Tracker, ResetRepeatsTheSameCommandsBitForBit) {
  Tracker tracker(shortDefault(2));
  Twist2 first_a, first_b;
  const double err_a = trackCircle(tracker, 50, &first_a);
  tracker.reset();
  const double err_b = trackCircle(tracker, 50, &first_b);
  EXPECT_EQ(err_a, err_b);
  EXPECT_EQ(first_a, first_b);
}

TEST(Tracker, FromIniTextAppliesOverrides) {
  Tracker t = Tracker::fromIni("[controller]\ntype = kanayama\n", {"simulation.period_s=0.05"});
  EXPECT_DOUBLE_EQ(t.period(), 0.05);
  EXPECT_NE(t.name().find("kanayama"), std::string::npos) << t.name();
  test::expectThrowWith<ConfigError>(
      [] { Tracker::fromIni("[mpc]\nhorizon = -3\n", {}, "robot.ini"); }, {"robot.ini", "horizon"});
}

TEST(Tracker, ReproducesTheSimulatedRunsCommands) {
  // The simulator drives a Tracker; a second one fed the recorded inputs gives the same bits.
  const Config c = shortDefault(3);
  const RunOutcome run = runScenario(c);
  std::vector<std::string> warnings;
  const auto reference = buildReference(c, warnings);
  Tracker tracker(c);
  tracker.setPreview(reference.get());
  TrackerInput in;
  for (size_t k = 0; k < run.records.size(); ++k) {
    const StepRecord& r = run.records[k];
    in.t = r.t;
    in.pose = r.measured;
    in.target = r.reference;  // the ideal link delivers the true reference
    const TrackerOutput out = tracker.step(in);
    ASSERT_EQ(out.command, r.command) << "step " << k;
    in.applied = r.applied;
  }
}

TEST(Tracker, DistinctInstancesRunConcurrentlyWithTheSameResults) {
  Tracker sequential(shortDefault(2));
  const double expected = trackCircle(sequential, 50);
  double a = 0.0, b = 0.0;
  Tracker ta(shortDefault(2)), tb(shortDefault(2));
  std::thread first([&] { a = trackCircle(ta, 50); });
  std::thread second([&] { b = trackCircle(tb, 50); });
  first.join();
  second.join();
  EXPECT_EQ(a, expected);
  EXPECT_EQ(b, expected);
}

TEST(GroundTrack, CircularFlightProjectsOntoTheCircleReference) {
  const double r = 0.8, w = 0.1, h = 1.5;
  const CircleReference circle(Pose2(0, 0, 0), r * w, w);
  for (const double t : {0.0, 3.0, 17.0, 40.0}) {
    const double c = std::cos(w * t), s = std::sin(w * t);
    const ReferenceSample g = groundTrack(t, {r * s, r * (1 - c), h}, {r * w * c, r * w * s, 0.0},
                                          {-r * w * w * s, r * w * w * c, 0.0});
    const ReferenceSample e = circle.at(t);
    EXPECT_NEAR(g.x, e.x, 1e-12);
    EXPECT_NEAR(g.y, e.y, 1e-12);
    EXPECT_NEAR(wrapAngle(g.theta - e.theta), 0.0, 1e-12) << t;
    EXPECT_NEAR(g.v, e.v, 1e-12);
    EXPECT_NEAR(g.w, e.w, 1e-12);
    EXPECT_DOUBLE_EQ(g.z, h);
  }
}

TEST(GroundTrack, HoveringKeepsTheGivenHeadingWithoutTurning) {
  const ReferenceSample g = groundTrack(2.0, {1, 2, 3}, {0.001, 0.0, 0.5}, {0, 1, 0}, 0.7);
  EXPECT_DOUBLE_EQ(g.theta, 0.7);
  EXPECT_DOUBLE_EQ(g.w, 0.0);
  EXPECT_NEAR(g.v, 0.001, 1e-15);
}

class TrackerBadInput : public ::testing::Test {
 protected:
  // Two good steps, so that the rejected one follows a state worth protecting.
  void SetUp() override {
    for (int k = 0; k < 2; ++k) ASSERT_TRUE(accepted(tracker_.step(good(k)).status));
  }
  TrackerInput good(int k) const {
    TrackerInput in;
    in.t = k * 0.02;
    in.pose = Pose2(0.4, 0.1, 0.0);
    in.target = circle_.at(in.t);
    return in;
  }
  void expectStop(const TrackerInput& in, TrackerStatus expected) {
    const TrackerOutput out = tracker_.step(in);
    EXPECT_EQ(out.status, expected) << toString(out.status);
    EXPECT_FALSE(accepted(out.status));
    EXPECT_EQ(out.command, Twist2::Zero());
    // The next good step is accepted again, with a finite command.
    const TrackerOutput next = tracker_.step(good(5));
    EXPECT_TRUE(accepted(next.status)) << toString(next.status);
    EXPECT_TRUE(next.command.allFinite());
    EXPECT_GT(next.command.norm(), 0.0);
  }
  Tracker tracker_{shortDefault(1)};
  CircleReference circle_{Pose2(0, 0, 0), 0.08, 0.1};
};

TEST_F(TrackerBadInput, NanPoseStops) {
  TrackerInput in = good(2);
  in.pose(1) = kNaN;
  expectStop(in, TrackerStatus::kInvalidPose);
}

TEST_F(TrackerBadInput, TimeGoingBackwardsStops) {
  expectStop(good(0), TrackerStatus::kInvalidTime);
}

TEST_F(TrackerBadInput, RepeatedTimeStops) { expectStop(good(1), TrackerStatus::kInvalidTime); }

TEST_F(TrackerBadInput, NonFiniteTimeStops) {
  TrackerInput in = good(2);
  in.t = std::numeric_limits<double>::infinity();
  EXPECT_EQ(tracker_.step(in).status, TrackerStatus::kInvalidTime);
}

TEST_F(TrackerBadInput, TargetOlderThanTheLastStops) {
  TrackerInput in = good(2);
  in.target = circle_.at(0.0);  // stamped before the target of step 1
  expectStop(in, TrackerStatus::kStaleTarget);
}

TEST_F(TrackerBadInput, NanTargetStops) {
  TrackerInput in = good(2);
  in.target.v = kNaN;
  expectStop(in, TrackerStatus::kInvalidTarget);
}

TEST_F(TrackerBadInput, NanAppliedCommandStops) {
  TrackerInput in = good(2);
  in.applied = Twist2(kNaN, 0.0);
  expectStop(in, TrackerStatus::kInvalidCommand);
}

TEST(Tracker, ResetOfABorrowedControllerIsADeveloperError) {
  const auto controller = buildController(shortDefault(1));
  TrackerSettings s;
  Tracker t(*controller, s);
  EXPECT_THROW(t.reset(), std::logic_error);
  s.period_s = 0.0;
  EXPECT_THROW(Tracker(*controller, s), std::invalid_argument);
}

}  // namespace
}  // namespace agtrack
