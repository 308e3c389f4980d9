// Closed-loop MPC scenarios on the shipped configs (issue: MPC + hybrid controller).
#include <gtest/gtest.h>

#include <cmath>

#include "agtrack/io/config.hpp"
#include "agtrack/sim/scenario.hpp"

namespace agtrack {
namespace {

int fallbacks(const RunOutcome& run) {
  int n = 0;
  for (const auto& r : run.records) n += r.diagnostics.fallback_rung != 0;
  return n;
}

TEST(MpcScenario, UnicycleMpcWithObserverMeetsTheDefaultTargets) {
  Config c = Config::embeddedDefault();
  ASSERT_EQ(c.getString("controller", "type"), "mpc");
  ASSERT_TRUE(c.getBool("disturbance", "enabled"));
  c.set("metrics.compare_without_compensation=true");
  const RunOutcome run = runScenario(c);
  const double with = run.metrics.get("rms_position_error_m_ss");
  const double without = run.metrics.get("rms_position_error_m_ss_without_compensation");
  std::printf("unicycle MPC + DO: %.4f mm steady-state rms; MPC alone: %.4f mm (ratio %.0f)\n",
              with * 1e3, without * 1e3, without / with);
  EXPECT_LE(with, 2e-3);
  EXPECT_GE(without, 5.0 * with);
  EXPECT_EQ(fallbacks(run), 0) << "the nominal run took a fallback";
  for (const auto& r : run.records) ASSERT_EQ(r.diagnostics.solver_status, 0) << "t = " << r.t;
}

TEST(MpcScenario, PaperPolarFormulationLeavesALateralOffset) {
  // Erratum 3: with the published polar model (target motion ignored, alpha frozen) the target
  // ends up beside the robot, alpha -> -pi/2 and the lateral error stops converging.
  Config c = Config::fromFile(std::string(AGTRACK_SOURCE_DIR) + "/config/paper_circle.ini");
  c.set("disturbance.enabled=false");
  c.set("observer.enabled=false");
  c.set("simulation.duration_s=30");
  c.set("metrics.steady_state_start_s=20");
  const RunOutcome run = runScenario(c);
  const StepRecord& last = run.records.back();
  const double alpha = wrapAngle(
      std::atan2(last.reference.y - last.pose(1), last.reference.x - last.pose(0)) - last.pose(2));
  std::printf("paper polar MPC, no disturbance: e_lat %.1f mm, alpha %.3f rad at t = 30 s\n",
              last.error(1) * 1e3, alpha);
  EXPECT_NEAR(std::abs(alpha), kPi / 2, 0.1);
  EXPECT_GT(std::abs(last.error(1)), 0.02);
  EXPECT_EQ(fallbacks(run), 0);
}

}  // namespace
}  // namespace agtrack
