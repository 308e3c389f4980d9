// The disturbance observer in closed loop with the baseline controller (issue: observer).
#include <gtest/gtest.h>

#include <cmath>

#include "agtrack/io/config.hpp"
#include "agtrack/sim/scenario.hpp"

namespace agtrack {
namespace {

TEST(ObserverScenario, EstimateIsZeroAndDisturbanceRecordedWhenTheObserverIsOff) {
  Config c = Config::embeddedDefault();
  c.set("controller.type=kanayama");
  c.set("observer.enabled=false");
  c.set("simulation.duration_s=2");
  c.set("metrics.steady_state_start_s=1");
  const RunOutcome run = runScenario(c);
  double max_d = 0;
  for (const auto& r : run.records) {
    EXPECT_EQ(r.diagnostics.d_hat, 0.0);
    max_d = std::max(max_d, std::abs(r.disturbance));
  }
  EXPECT_GT(max_d, 0.05);  // measured 0.264
}

TEST(ObserverScenario, PoseNoiseIsSeededAndMeasuredPoseDiffers) {
  Config c = Config::embeddedDefault();
  c.set("controller.type=kanayama");
  c.set("simulation.duration_s=1");
  c.set("metrics.steady_state_start_s=0.5");
  c.set("disturbance.pose_noise_xy_m=0.001");
  const RunOutcome a = runScenario(c), b = runScenario(c);
  ASSERT_EQ(a.records.size(), b.records.size());
  EXPECT_EQ(a.records.back().pose, b.records.back().pose);
  EXPECT_NE(a.records[10].measured, a.records[10].pose);
}

}  // namespace
}  // namespace agtrack

namespace agtrack {
namespace {

TEST(ObserverScenario, RecordsTheObserverInternalsPerStep) {
  Config c = Config::embeddedDefault();
  c.set("simulation.duration_s=4");
  c.set("metrics.steady_state_start_s=2");
  const RunOutcome run = runScenario(c);
  const StepRecord& last = run.records.back();
  EXPECT_EQ(last.diagnostics.harmonics, 6);
  EXPECT_GT(last.diagnostics.gain_norm, 0.0);
  // d_hat is M zeta_hat: the recorded state explains the recorded estimate.
  const Config& cfg = c;
  const DisturbanceOptions d = disturbanceFromConfig(cfg, 0.02);
  double m_zeta = 0.0;
  for (int i = 0; i < 6; ++i) {
    m_zeta += d.blocks[static_cast<size_t>(i)].M(0) * last.diagnostics.zeta_hat[2 * i] +
              d.blocks[static_cast<size_t>(i)].M(1) * last.diagnostics.zeta_hat[2 * i + 1];
  }
  EXPECT_NEAR(m_zeta, last.diagnostics.d_hat, 1e-12);
  EXPECT_GT(last.diagnostics.innovation.head<2>().norm(), 0.0);
}

}  // namespace
}  // namespace agtrack
