#include "agtrack/metrics/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace agtrack {
namespace {

// Four steps of 0.5 s; the steady-state window starts at t = 1 s (the last two).
std::vector<StepRecord> fourSteps() {
  std::vector<StepRecord> r(4);
  const double e_long[] = {0.3, 0.0, 0.06, 0.0};
  const double e_lat[] = {0.4, 0.1, 0.08, 0.02};
  const double e_head[] = {0.1, -0.2, 0.0, 0.04};
  const Twist2 applied[] = {{1.0, 0.0}, {0.5, 0.5}, {0.5, -0.5}, {0.3, 0.1}};
  for (int k = 0; k < 4; ++k) {
    r[k].t = 0.5 * k;
    r[k].error = Eigen::Vector3d(e_long[k], e_lat[k], e_head[k]);
    r[k].position_error = std::hypot(e_long[k], e_lat[k]);  // 0.5, 0.1, 0.1, 0.02
    r[k].applied = applied[k];
    r[k].saturated = k == 1;
    r[k].diagnostics.solve_time_s = 1e-3 * (4 - k);  // 4, 3, 2, 1 ms
    r[k].diagnostics.iterations = 10 * (k + 1);      // 10, 20, 30, 40
  }
  r[2].diagnostics.fallback_rung = 2;
  r[3].diagnostics.solver_status = 3;
  r[3].diagnostics.slack = Twist2(0.25, 0.0);
  return r;
}

TEST(TrackingMetrics, ErrorsOverTheRunAndTheSteadyStateWindow) {
  const Metrics m = trackingMetrics(fourSteps(), 0.5, 1.0);
  EXPECT_EQ(m.get("steps"), 4);
  EXPECT_EQ(m.get("duration_s"), 2.0);
  EXPECT_EQ(m.get("steady_state_steps"), 2);
  EXPECT_NEAR(m.get("rms_position_error_m"), std::sqrt((0.25 + 0.01 + 0.01 + 4e-4) / 4), 1e-14);
  EXPECT_DOUBLE_EQ(m.get("max_position_error_m"), 0.5);
  EXPECT_NEAR(m.get("rms_position_error_m_ss"), std::sqrt((0.01 + 4e-4) / 2), 1e-14);
  EXPECT_DOUBLE_EQ(m.get("max_position_error_m_ss"), 0.1);
  EXPECT_NEAR(m.get("rms_longitudinal_error_m_ss"), 0.06 / std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(m.get("rms_lateral_error_m_ss"), std::sqrt((0.0064 + 4e-4) / 2), 1e-14);
  EXPECT_NEAR(m.get("rms_heading_error_rad"), std::sqrt((0.01 + 0.04 + 0.0016) / 4), 1e-14);
}

TEST(TrackingMetrics, EffortVariationSaturationAndSpreadOfTheCommand) {
  const Metrics m = trackingMetrics(fourSteps(), 0.5, 1.0);
  // sum |u|^2 T = (1 + 0.5 + 0.5 + 0.1) 0.5; sum |u(k) - u(k-1)|_1 = 1 + 1 + 0.8.
  EXPECT_NEAR(m.get("control_effort"), 1.05, 1e-14);
  EXPECT_NEAR(m.get("control_variation"), 2.8, 1e-14);
  EXPECT_EQ(m.get("saturated_steps"), 1);
  // Steady state: v in {0.5, 0.3} (std 0.1), w in {-0.5, 0.1} (std 0.3).
  EXPECT_NEAR(m.get("std_v_ss"), 0.1, 1e-12);
  EXPECT_NEAR(m.get("std_w_ss"), 0.3, 1e-12);
}

TEST(TrackingMetrics, SolverStatisticsCountStatusesRungsAndSlack) {
  const Metrics m = trackingMetrics(fourSteps(), 0.5, 1.0);
  // Percentiles take the sorted sample at index floor(q n): the upper median of four.
  EXPECT_EQ(m.get("solve_time_median_s"), 3e-3);
  EXPECT_EQ(m.get("solve_time_max_s"), 4e-3);
  EXPECT_EQ(m.get("evaluations_median"), 30);
  EXPECT_EQ(m.get("evaluations_p99"), 40);
  EXPECT_EQ(m.get("solver_not_ok_steps"), 1);
  EXPECT_EQ(m.get("fallback_rung2_steps"), 1);
  EXPECT_EQ(m.get("fallback_rung1_steps"), 0);
  EXPECT_EQ(m.get("fallback_steps"), 1);
  EXPECT_EQ(m.get("slack_active_steps"), 1);
  EXPECT_EQ(m.get("slack_sum"), 0.25);
}

TEST(TrackingMetrics, SteadyStateWindowIncludesAStepWithinRoundingOfItsStart) {
  std::vector<StepRecord> r = fourSteps();
  r[2].t = 1.0 - 1e-12;  // t = k T accumulated in floating point
  EXPECT_EQ(trackingMetrics(r, 0.5, 1.0).get("steady_state_steps"), 2);
}

TEST(TrackingMetrics, EmptySteadyStateWindowGivesNaNNotZero) {
  const Metrics m = trackingMetrics(fourSteps(), 0.5, 10.0);
  EXPECT_EQ(m.get("steady_state_steps"), 0);
  EXPECT_TRUE(std::isnan(m.get("rms_position_error_m_ss")));
  EXPECT_TRUE(std::isnan(m.get("max_position_error_m_ss")));
  EXPECT_NE(m.toJson().find("\"rms_position_error_m_ss\": null"), std::string::npos);
}

TEST(Metrics, GetNamesAMissingMetric) {
  Metrics m;
  m.add("a", 1.0);
  EXPECT_TRUE(m.has("a"));
  EXPECT_FALSE(m.has("b"));
  try {
    m.get("b");
    FAIL() << "nothing thrown";
  } catch (const std::out_of_range& e) {
    EXPECT_STREQ(e.what(), "metric 'b' was not computed for this run");
  }
}

TEST(Metrics, JsonRoundTripsEveryDigit) {
  Metrics m;
  m.add("x", 0.1);
  m.add("y", 1.0 / 3.0);
  EXPECT_EQ(m.toJson(), "{\n  \"x\": 0.10000000000000001,\n  \"y\": 0.33333333333333331\n}\n");
}

}  // namespace
}  // namespace agtrack
